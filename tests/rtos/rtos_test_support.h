#pragma once
// Helpers for the RTOS tests: a recorder of task events, an IRQ stimulus, time literals and
// a readable form of a schedule ("2000000000 T1 start") so that a hand-computed timeline
// compares line by line.
#include <cstdint>
#include <optional>
#include <string_view>
#include <sstream>
#include <string>
#include <vector>

#include <systemc>

#include "rtos/hal/irq_if.h"
#include "rtos/io/plant_variables.h"
#include "rtos/kernel/rtos_params.h"
#include "rtos/kernel/task_observer.h"
#include "ttethernet/core/time.h"

namespace tte::rtos::test {

constexpr ps_t us(std::int64_t v) { return v * ps_per_us; }
constexpr ps_t ms(std::int64_t v) { return v * ps_per_ms; }

// The two-task case of the trace tests: A (priority 2) at 0 and B (priority 1) at 500 us,
// WCET 1 ms each, period 10 ms, S = 20 us, C = 5 us (overhead_test "lower_priority_release...").
// By hand: A runs 25..1045 us; B runs 1070..2070 us; deadlines 10 ms and 10.5 ms.
inline rtos_params a_and_b() {
    rtos_params p;
    p.scheduling_overhead = us(20);
    p.context_switch = us(5);
    p.tasks = {{"A", ms(10), 0, 0, ms(1), 0, execution_model::wcet, 2, {}},
               {"B", ms(10), us(500), 0, ms(1), 0, execution_model::wcet, 1, {}}};
    return p;
}

struct record {
    std::string pe, task;
    task_event_kind kind;
    ps_t when;
    std::uint32_t job;
    ps_t deadline;
    ps_t execution;
};

class task_recorder : public task_observer {
  public:
    struct phase {
        std::string pe;
        kernel_phase kind;
        ps_t begin, end;
    };
    std::vector<record> events;
    std::vector<phase> phases;

    void on_task_event(const task_info& t, const task_event& e) override {
        events.push_back({t.pe, t.name, e.kind, e.when, e.job, e.deadline, e.execution});
    }
    void on_kernel(const std::string& pe, kernel_phase p, ps_t b, ps_t e) override { phases.push_back({pe, p, b, e}); }

    // "when task event" for every event before `until`, optionally of one kind only.
    std::vector<std::string> lines(ps_t until = INT64_MAX) const {
        std::vector<std::string> out;
        for (const record& r : events)
            if (r.when < until) out.push_back(line(r.when, r.task, r.kind));
        return out;
    }
    std::vector<ps_t> times(const std::string& task, task_event_kind k) const {
        std::vector<ps_t> out;
        for (const record& r : events)
            if (r.task == task && r.kind == k) out.push_back(r.when);
        return out;
    }
    std::size_t count(task_event_kind k) const {
        std::size_t n = 0;
        for (const record& r : events) n += r.kind == k;
        return n;
    }

    static std::string line(ps_t when, const std::string& task, task_event_kind k) {
        std::ostringstream s;
        s << when << ' ' << task << ' ' << to_string(k);
        return s.str();
    }
};

// Raises IRQ `line` at the given simulation times (stimulus: a thread reads best here).
class irq_source : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(irq_source);
    sc_core::sc_port<irq_if> irq;
    irq_source(sc_core::sc_module_name name, std::uint32_t line, std::vector<ps_t> at)
        : sc_core::sc_module(name), irq("irq"), line_(line), at_(std::move(at)) {
        SC_THREAD(run);
    }

  private:
    void run() {
        for (ps_t t : at_) {
            if (t > now_ps()) wait(to_sc(t - now_ps()));
            irq->raise(line_);
        }
    }
    std::uint32_t line_;
    std::vector<ps_t> at_;
};

// x reads as the simulation time (in ps, exact in a double up to 2^53 ps = 2.5 h), so a
// value written to y names the instant it was sampled; every write to y is recorded.
class clock_plant : public plant_variables {
  public:
    std::vector<std::pair<ps_t, double>> y_writes;
    std::optional<handle> find(std::string_view n) const override {
        if (n == "x") return 0;
        if (n == "y") return 1;
        return std::nullopt;
    }
    double get(handle h) const override { return h == 0 ? static_cast<double>(now_ps()) : y_; }
    void set(handle h, double v) override {
        if (h == 1) {
            y_ = v;
            y_writes.emplace_back(now_ps(), v);
        }
    }

  private:
    double y_ = 0;
};

} // namespace tte::rtos::test
