#pragma once
// The shared variables of the physical layer as sensors and actuators see them (paper
// §3.1.4: "The interactions between the sensors/actuators and the physical model are simply
// through shared variables"). The plant's SystemC wrapper implements this; a name is
// resolved once, at elaboration, and the hot path uses the handle.
#include <cstdint>
#include <optional>
#include <string_view>

namespace tte::rtos {

class plant_variables {
  public:
    using handle = std::uint32_t;
    virtual ~plant_variables() = default;
    // The handle of variable `name`, or nullopt if the plant has no such variable.
    virtual std::optional<handle> find(std::string_view name) const = 0;
    virtual double get(handle h) const = 0;
    virtual void set(handle h, double value) = 0;
};

} // namespace tte::rtos
