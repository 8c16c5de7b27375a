#pragma once
// Fixed-priority preemptive scheduling: the larger task_params::priority runs first. Rate
// monotonic scheduling is this policy with priorities from assign_rate_monotonic().
#include "rtos/kernel/scheduling_policy.h"

namespace tte::rtos {

class fixed_priority_policy final : public scheduling_policy {
  public:
    const char* name() const override { return "fixed_priority"; }
    bool before(const job_view& a, const job_view& b) const override { return a.priority > b.priority; }
};

} // namespace tte::rtos
