#pragma once
// The execution time of each job of a task: its WCET, or a draw in [BCET, WCET] from the
// task's own deterministic stream (design.md "Determinism": seed and component name), so
// adding a task never changes the draws of another.
#include <cstdint>
#include <string_view>

#include "rtos/kernel/task_params.h"
#include "ttethernet/core/random.h"

namespace tte::rtos {

class execution_time {
  public:
    execution_time(execution_model model, ps_t bcet, ps_t wcet, std::uint64_t seed, std::string_view stream)
        : model_(model), bcet_(bcet), wcet_(wcet), rng_(seed, stream) {}
    ps_t draw() { return model_ == execution_model::uniform ? rng_.uniform(bcet_, wcet_) : wcet_; }

  private:
    execution_model model_;
    ps_t bcet_, wcet_;
    random_stream rng_;
};

} // namespace tte::rtos
