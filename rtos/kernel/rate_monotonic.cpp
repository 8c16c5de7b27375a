#include "rtos/kernel/rate_monotonic.h"

#include <algorithm>
#include <numeric>

namespace tte::rtos {

void assign_rate_monotonic(std::vector<task_params>& tasks) {
    std::vector<std::size_t> order(tasks.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const task_params& x = tasks[a];
        const task_params& y = tasks[b];
        if (x.period != y.period) return x.period < y.period;
        return x.relative_deadline() < y.relative_deadline();
    });
    const int n = static_cast<int>(tasks.size());
    for (int rank = 0; rank < n; ++rank) tasks[order[static_cast<std::size_t>(rank)]].priority = n - rank;
}

} // namespace tte::rtos
