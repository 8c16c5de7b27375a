#pragma once
// Configuration of one abstract RTOS (one processing element), as a plain struct.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rtos/kernel/scheduling_policy.h"
#include "rtos/kernel/task_params.h"

namespace tte::rtos {

enum class scheduler_kind : std::uint8_t {
    fixed_priority,   // task_params::priority as given
    rate_monotonic,   // fixed priority, priorities assigned by period (assign_rate_monotonic)
    edf,              // earliest absolute deadline first
};
const char* to_string(scheduler_kind k);

// What happens when a job misses its deadline (it is reported either way).
enum class overrun_policy : std::uint8_t {
    skip_release,        // the late job runs on; a release that finds it active is skipped
    abort_at_deadline,   // the late job is stopped at its deadline, its outputs discarded
};
const char* to_string(overrun_policy p);

struct rtos_params {
    scheduler_kind scheduler = scheduler_kind::fixed_priority;
    // A custom policy instead of `scheduler` (optional; the RTOS shares ownership).
    std::shared_ptr<const scheduling_policy> policy;
    // Timing of the kernel (paper §3.1.1): every scheduler invocation (a release, an IRQ, a
    // finished or aborted job) occupies the CPU for scheduling_overhead; dispatching a job
    // other than the one that held the CPU costs context_switch on top. A skipped release and
    // a deadline miss without abort invoke no scheduler. Simulation-time ps.
    ps_t scheduling_overhead = 0;
    ps_t context_switch = 0;
    overrun_policy overrun = overrun_policy::skip_release;
    std::uint64_t seed = 1;   // execution-time draws: stream (seed, "<pe>/<task>")
    std::vector<task_params> tasks;
    std::vector<isr_params> isrs;
};

// Sum of wcet / period over the TT tasks (ISRs are sporadic and not included), for the
// scenario check "utilisation exceeds 1 on a PE". Approximate (double): for checks only.
double utilisation(const rtos_params& p);

// Every problem with `p`, one message per problem ("tasks[1] (ctl): wcet must be > 0");
// empty when it is valid. The RTOS reports the first as an SC_REPORT_ERROR.
std::vector<std::string> validate(const rtos_params& p);

} // namespace tte::rtos
