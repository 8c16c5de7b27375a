#pragma once
// A scheduling algorithm of the abstract RTOS (paper §3.1.1, "Scheduling": rate monotonic,
// earliest deadline first, or others), as an ordering of the ready jobs of TT tasks.
//
// The kernel owns everything else: ISRs outrank all tasks; the running job keeps the CPU
// unless a ready job is strictly before it (no preemption between equals); equal jobs are
// taken in release order, then by task index. A policy is therefore only `before`, a strict
// weak order, and must be a pure function of the two views (deterministic, no state).
#include <cstdint>

#include "ttethernet/core/time.h"

namespace tte::rtos {

// What a policy may look at of a job.
struct job_view {
    std::uint16_t task = 0;
    int priority = 0;         // task_params::priority (larger is more urgent)
    ps_t release = 0;         // simulation time of the release
    ps_t deadline = 0;        // absolute deadline, in the PE's local time
    ps_t period = 0;          // local-clock ps
};

class scheduling_policy {
  public:
    virtual ~scheduling_policy() = default;
    virtual const char* name() const = 0;
    // True if `a` must run before `b`.
    virtual bool before(const job_view& a, const job_view& b) const = 0;
};

} // namespace tte::rtos
