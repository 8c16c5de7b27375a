#pragma once
// Hooks through which an RTOS reports what its tasks do (design.md: models never write
// files). The CSV and VCD writers in rtos/trace implement them; with no observer attached the
// RTOS pays one pointer test per event.
#include <cstdint>
#include <string>
#include <vector>

#include "ttethernet/core/time.h"

namespace tte::rtos {

enum class task_event_kind : std::uint8_t {
    release,           // idle -> ready (TT activator or IRQ)
    start,             // ready -> running: the body has just run
    preempt,           // running -> preempted
    resume,            // preempted -> running
    finish,            // running -> idle: outputs published
    deadline_miss,     // the absolute deadline passed with the job unfinished
    release_skipped,   // a release found the previous job still active (overrun)
    abort,             // the job was stopped at its missed deadline (overrun policy)
};
const char* to_string(task_event_kind k);

// The CPU is busy with the kernel, not with a task.
enum class kernel_phase : std::uint8_t { scheduling, context_switch };
const char* to_string(kernel_phase p);

// A task or ISR of one PE, as observers see it (names for labels).
struct task_info {
    std::string pe;
    std::string name;
    std::uint16_t index = 0;   // in the RTOS: tasks first, then ISRs
    bool isr = false;
    ps_t period = 0;           // 0 for ISRs
    ps_t relative_deadline = 0;
};

struct task_event {
    task_event_kind kind = task_event_kind::release;
    ps_t when = 0;             // simulation time
    std::uint32_t job = 0;     // activation number of the task, from 1
    ps_t deadline = -1;        // absolute deadline of the job in simulation time (-1: none)
    ps_t execution = 0;        // execution time of this job (its demand on the CPU)
};

class task_observer {
  public:
    virtual ~task_observer() = default;
    virtual void on_task_event(const task_info& task, const task_event& e) {}
    virtual void on_kernel(const std::string& pe, kernel_phase phase, ps_t begin, ps_t end) {}
};

class task_observer_hub final : public task_observer {
  public:
    void add(task_observer* o) { list_.push_back(o); }
    void on_task_event(const task_info& t, const task_event& e) override {
        for (auto* o : list_) o->on_task_event(t, e);
    }
    void on_kernel(const std::string& pe, kernel_phase p, ps_t b, ps_t e) override {
        for (auto* o : list_) o->on_kernel(pe, p, b, e);
    }

  private:
    std::vector<task_observer*> list_;
};

} // namespace tte::rtos
