#include <gtest/gtest.h>

#include <cmath>

#include "cosim/elab/signal_metrics.h"

namespace tte::cosim {
namespace {

constexpr double pi = 3.14159265358979323846;

std::vector<double> sampled(double dt, double seconds, double (*f)(double)) {
    std::vector<double> x;
    for (std::size_t i = 1; static_cast<double>(i) * dt <= seconds + 1e-9; ++i) x.push_back(f(static_cast<double>(i) * dt));
    return x;
}

// A sine of period 0.5 s: a 2 s centred window holds 4 whole periods, so the average is the
// offset (to within the discrete window's one extra sample) and the amplitude is the sine's.
TEST(signal_metrics, amplitude_of_a_sine_on_a_ramp) {
    const auto x = sampled(0.001, 60, [](double t) { return 20 + 0.1 * t + 0.25 * std::sin(2 * pi * t / 0.5); });
    EXPECT_NEAR(oscillation_amplitude(x, 0.001, 25, 45), 0.25, 0.25 * 0.002);
}

TEST(signal_metrics, a_straight_line_has_no_oscillation) {
    const auto x = sampled(0.001, 60, [](double t) { return 3 + 0.5 * t; });
    EXPECT_NEAR(oscillation_amplitude(x, 0.001, 25, 45), 0.0, 1e-9);
}

// Only the window counts: a burst outside [25, 45] s is ignored.
TEST(signal_metrics, window_limits) {
    const auto x = sampled(0.001, 60, [](double t) { return t > 10 && t < 12 ? 5.0 : 1.0; });
    EXPECT_NEAR(oscillation_amplitude(x, 0.001, 25, 45), 0.0, 1e-12);
    EXPECT_GT(oscillation_amplitude(x, 0.001, 5, 20), 1.0);
}

TEST(signal_metrics, moving_average_by_hand) {
    // dt 1 s, window 2 s: each sample with its two neighbours (two at the ends).
    const std::vector<double> avg = centred_moving_average({1, 2, 6, 3}, 1.0, 2.0);
    ASSERT_EQ(avg.size(), 4u);
    EXPECT_DOUBLE_EQ(avg[0], 1.5);
    EXPECT_DOUBLE_EQ(avg[1], 3.0);
    EXPECT_DOUBLE_EQ(avg[2], 11.0 / 3);
    EXPECT_DOUBLE_EQ(avg[3], 4.5);
}

} // namespace
} // namespace tte::cosim
