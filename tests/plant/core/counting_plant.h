#pragma once
// A plant whose state is known exactly after any sequence of steps: input u; outputs
// n (steps executed), s (sum over the steps of the u each one used) and t (its time).
#include "plant/core/plant.h"

namespace tte::plant::test {

class counting_plant : public plant {
  public:
    enum index : std::size_t { u, n, s, t };
    const std::vector<plant_variable>& variables() const override {
        static const std::vector<plant_variable> vars = {{"u", "1", true}, {"n", "1", false}, {"s", "1", false}, {"t", "s", false}};
        return vars;
    }
    double get(std::size_t i) const override {
        const double v[] = {u_, n_, s_, time()};
        return v[i];
    }
    void set(std::size_t i, double value) override {
        check_input(i, value);
        u_ = value;
    }
    void step(double dt_s) override {
        n_ += 1;
        s_ += u_;
        advance_time(dt_s);
    }

  private:
    double u_ = 0, n_ = 0, s_ = 0;
};

} // namespace tte::plant::test
