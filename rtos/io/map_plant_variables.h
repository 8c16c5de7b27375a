#pragma once
// plant_variables as a plain table of named doubles: for tests, and for a plant that is
// only a set of values (a "virtual" plant stepping nothing).
#include <map>
#include <string>
#include <vector>

#include "rtos/io/plant_variables.h"

namespace tte::rtos {

class map_plant_variables : public plant_variables {
  public:
    // Adds `name` (or resets its value) and returns its handle.
    handle define(std::string_view name, double value = 0);
    std::optional<handle> find(std::string_view name) const override;
    double get(handle h) const override { return values_[h]; }
    void set(handle h, double value) override { values_[h] = value; }
    double get(std::string_view name) const { return values_[*find(name)]; }

  private:
    std::vector<double> values_;
    std::map<std::string, handle, std::less<>> index_;
};

} // namespace tte::rtos
