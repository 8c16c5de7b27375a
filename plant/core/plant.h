#pragma once
// The physical layer as the rest of ttesim sees it (paper §3.3): a set of named variables
// (inputs the actuators write, outputs the sensors read) and a fixed-step time-stepping
// function. Plain C++: the SystemC wrapper (plant/wrapper/plant_module.h) decides when to
// step; a plant only knows its own time.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tte::plant {

struct plant_variable {
    std::string name;
    std::string unit;   // SI ("m", "m/s", "m/s^2", "s", "1" for dimensionless)
    bool input = false; // true: written by actuators (set); false: computed by the plant
};

class plant {
  public:
    virtual ~plant() = default;

    // Every variable; the index in this vector is the variable's handle for get/set.
    virtual const std::vector<plant_variable>& variables() const = 0;
    // The index of variable `name`, or nullopt.
    std::optional<std::size_t> find(std::string_view name) const;

    // The value of variable `index` after the last completed step (or the initial state).
    // Inputs read back the value last set (after clamping).
    virtual double get(std::size_t index) const = 0;
    // Writes input `index`; it is used by the following steps. Throws std::invalid_argument
    // (naming the variable) for an index out of range, an output, or a non-finite value;
    // each plant documents how it clamps values outside an input's range.
    virtual void set(std::size_t index, double value) = 0;
    // Advances the plant by dt_s > 0 seconds.
    virtual void step(double dt_s) = 0;

    // Seconds simulated so far (sum of the steps).
    double time() const { return time_; }

  protected:
    // For step(): adds dt_s to time() with compensated (Kahan) summation, so that 100 000
    // steps of 1 ms end at 100 s to the last bit instead of drifting by ~1e-12 s.
    void advance_time(double dt_s);
    // For set(): throws std::invalid_argument unless `index` is an input and `value` finite.
    void check_input(std::size_t index, double value) const;

  private:
    double time_ = 0;
    double time_carry_ = 0;
};

} // namespace tte::plant
