#pragma once
// Configuration of the tasks and interrupt service routines of one PE, as plain structs
// (filled by the scenario loader or by a test; the RTOS looks nothing up at run time).
//
// A task body is the software layer (paper §3.2: the role of the generated C code): a plain
// callable that runs in zero simulation time when the job starts; the job then consumes its
// execution time and its outputs are published when it finishes (job_context).
#include <cstdint>
#include <functional>
#include <string>

#include "ttethernet/core/time.h"

namespace tte::rtos {

class job_context;
using task_body = std::function<void(job_context&)>;

// How long a job executes: always its WCET, or a time drawn uniformly in [BCET, WCET] from
// the task's own deterministic stream (seed, "<pe>/<task>").
enum class execution_model : std::uint8_t { wcet, uniform };
const char* to_string(execution_model m);

// A time-triggered task. It is released at offset + k * period of the PE's local clock (its
// entry in the off-line schedule table).
struct task_params {
    std::string name;
    ps_t period = 0;     // local-clock ps, > 0
    ps_t offset = 0;     // release offset in the period, 0 <= offset
    ps_t deadline = 0;   // relative to the release, local-clock ps; 0 means the period
    ps_t wcet = 0;       // simulation-time ps, > 0
    ps_t bcet = 0;       // with execution_model::uniform: 0 < bcet <= wcet
    execution_model execution = execution_model::wcet;
    int priority = 0;    // fixed-priority scheduling: larger is more urgent (unused by EDF)
    task_body body;      // may be empty (a pure load)

    ps_t relative_deadline() const { return deadline > 0 ? deadline : period; }
};

// An interrupt service routine, released by an IRQ line. Every ISR outranks every task,
// whatever the task policy; among ISRs the larger priority wins. The line is latched: an IRQ
// that arrives while its ISR is already pending or running is kept (once) and releases the
// ISR again when it finishes; further ones are counted as lost.
struct isr_params {
    std::string name;
    std::uint32_t irq = 0;
    ps_t wcet = 0;       // simulation-time ps, > 0
    int priority = 0;
    task_body body;
};

} // namespace tte::rtos
