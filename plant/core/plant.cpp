#include "plant/core/plant.h"

#include <cmath>
#include <stdexcept>

namespace tte::plant {

std::optional<std::size_t> plant::find(std::string_view name) const {
    const auto& vars = variables();
    for (std::size_t i = 0; i < vars.size(); ++i)
        if (vars[i].name == name) return i;
    return std::nullopt;
}

void plant::advance_time(double dt_s) {
    const double y = dt_s - time_carry_;
    const double t = time_ + y;
    time_carry_ = (t - time_) - y;
    time_ = t;
}

void plant::check_input(std::size_t index, double value) const {
    const auto& vars = variables();
    if (index >= vars.size())
        throw std::invalid_argument("plant: no variable with index " + std::to_string(index));
    if (!vars[index].input) throw std::invalid_argument("plant: " + vars[index].name + " is an output, not an input");
    if (!std::isfinite(value))
        throw std::invalid_argument("plant: " + vars[index].name + ": value must be finite");
}

} // namespace tte::plant
