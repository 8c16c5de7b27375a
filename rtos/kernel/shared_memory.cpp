#include "rtos/kernel/shared_memory.h"

namespace tte::rtos {

var_id shared_memory::declare(std::string_view name, double initial) {
    if (auto it = index_.find(name); it != index_.end()) return it->second;
    const auto id = static_cast<var_id>(values_.size());
    values_.push_back({initial, -1, 0});
    names_.emplace_back(name);
    index_.emplace(std::string(name), id);
    return id;
}

std::optional<var_id> shared_memory::find(std::string_view name) const {
    if (auto it = index_.find(name); it != index_.end()) return it->second;
    return std::nullopt;
}

} // namespace tte::rtos
