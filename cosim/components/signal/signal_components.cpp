// Generic glue components: useful to wire signals between tasks without writing C++.
#include <algorithm>

#include "cosim/components/builtin.h"

namespace tte::components {
namespace {

// y = gain * u + bias
class gain final : public component {
  public:
    explicit gain(const param_values& p) : k_(p.at("gain")), b_(p.at("bias")) {}
    void step(const double* in, double* out) override { out[0] = k_ * in[0] + b_; }

  private:
    double k_, b_;
};

// y = clamp(u, min, max)
class limit final : public component {
  public:
    explicit limit(const param_values& p) : lo_(p.at("min")), hi_(p.at("max")) {}
    void step(const double* in, double* out) override { out[0] = std::clamp(in[0], lo_, hi_); }

  private:
    double lo_, hi_;
};

} // namespace

std::vector<component_spec> signal_components() {
    using cosim::physical;
    std::vector<component_spec> v;
    v.push_back({"signal.gain", "y = gain * u + bias",
                 {{"gain", physical::dimensionless, 1, "factor"}, {"bias", physical::dimensionless, 0, "offset"}},
                 {"u"}, {"y"}, nullptr,
                 [](const param_values& p) { return std::make_unique<gain>(p); }});
    v.push_back({"signal.limit", "y = u clamped to [min, max]",
                 {{"min", physical::dimensionless, 0, "lower bound"}, {"max", physical::dimensionless, 1, "upper bound"}},
                 {"u"}, {"y"},
                 [](const param_values& p) {
                     std::vector<std::string> e;
                     if (p.at("min") > p.at("max")) e.push_back("min must not exceed max");
                     return e;
                 },
                 [](const param_values& p) { return std::make_unique<limit>(p); }});
    return v;
}

} // namespace tte::components
