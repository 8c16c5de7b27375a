#pragma once
// Earliest deadline first: the job with the earlier absolute deadline runs first. Deadlines
// are compared in the PE's local time, the time base the schedule table is written in.
#include "rtos/kernel/scheduling_policy.h"

namespace tte::rtos {

class edf_policy final : public scheduling_policy {
  public:
    const char* name() const override { return "edf"; }
    bool before(const job_view& a, const job_view& b) const override { return a.deadline < b.deadline; }
};

} // namespace tte::rtos
