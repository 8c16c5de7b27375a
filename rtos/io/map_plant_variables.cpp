#include "rtos/io/map_plant_variables.h"

namespace tte::rtos {

plant_variables::handle map_plant_variables::define(std::string_view name, double value) {
    if (auto it = index_.find(name); it != index_.end()) {
        values_[it->second] = value;
        return it->second;
    }
    const auto h = static_cast<handle>(values_.size());
    values_.push_back(value);
    index_.emplace(std::string(name), h);
    return h;
}

std::optional<plant_variables::handle> map_plant_variables::find(std::string_view name) const {
    if (auto it = index_.find(name); it != index_.end()) return it->second;
    return std::nullopt;
}

} // namespace tte::rtos
