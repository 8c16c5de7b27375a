#pragma once
// Deterministic random numbers: every component derives its own stream from the scenario
// seed and its name (design.md "Determinism"), so adding a component never changes the
// draws of another. xoshiro256** seeded through splitmix64; no std:: distributions, whose
// output is implementation-defined.
#include <cstdint>
#include <string_view>

namespace tte {

class random_stream {
  public:
    random_stream(std::uint64_t seed, std::string_view component);
    std::uint64_t next();
    // Uniform integer in [lo, hi] (lo <= hi).
    std::int64_t uniform(std::int64_t lo, std::int64_t hi);
    // Uniform double in [0, 1).
    double unit();

  private:
    std::uint64_t s_[4];
};

} // namespace tte
