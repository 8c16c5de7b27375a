#pragma once
// Rate-monotonic priority assignment (Liu & Layland): the shorter the period, the higher the
// priority. Ties go to the shorter relative deadline, then to the task listed first, so the
// priorities are distinct and the result does not depend on anything but the list.
#include <vector>

#include "rtos/kernel/task_params.h"

namespace tte::rtos {

// Overwrites every task's priority with n - rank (the most urgent task gets n).
void assign_rate_monotonic(std::vector<task_params>& tasks);

} // namespace tte::rtos
