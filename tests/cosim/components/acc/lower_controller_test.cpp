#include <gtest/gtest.h>

#include <cmath>

#include "cosim/components/acc/lower_controller.h"

namespace tte::components::test {
namespace {

constexpr double pi = 3.14159265358979323846;

// The default nominal car by hand: m_eff 1540 kg; drag 0.5 * 1.2 * 0.66 v^2; rolling
// 0.012 * 1500 * 9.81 = 176.58 N; r 0.31, ratio 4, efficiency 0.9.
double resistance(double v) { return 0.396 * v * v + 176.58; }
double full_force(double v) {
    const double rpm = v / 0.31 * 4 * 60 / (2 * pi);   // 20 m/s: 2464.4 rpm
    const double torque = 190 + (rpm - 2000) / 1000 * 20;  // between the 2000 and 3000 rpm points
    return torque * 4 * 0.9 / 0.31;
}

TEST(LowerController, ThrottleFromTheInverseModel) {
    lower_controller c(acc_params{});
    const lower_outputs o = c.step({0.5, 20, 0});
    const double force = 1540 * 0.5 + resistance(20);
    EXPECT_NEAR(o.force_n, force, 1e-9);
    EXPECT_NEAR(o.throttle, force / full_force(20), 1e-12);
    EXPECT_EQ(o.brake, 0);
    EXPECT_EQ(o.active, pedal::throttle);
    EXPECT_NEAR(c.full_throttle_force(20), full_force(20), 1e-9);
    EXPECT_DOUBLE_EQ(c.step({5, 20, 0}).throttle, 1);   // beyond the engine: saturated
}

TEST(LowerController, BrakeThroughTheBrakeGain) {
    lower_controller c(acc_params{});
    const lower_outputs o = c.step({-3, 20, 0});
    const double force = 1540 * -3 + resistance(20);
    EXPECT_EQ(o.active, pedal::brake);
    EXPECT_EQ(o.throttle, 0);
    EXPECT_NEAR(o.brake, -force * 0.31 / 8000, 1e-12);
}

TEST(LowerController, SwitchesPedalsWithHysteresis) {
    acc_params p;   // band 0.1 m/s^2 * 1540 kg = 154 N around zero force
    lower_controller c(p);
    const double v = 20, coast = -resistance(v) / 1540;   // a_des giving zero force
    auto a_for = [&](double force) { return coast + force / 1540; };
    lower_outputs o = c.step({a_for(-100), v, 0});    // inside the band: still throttle mode, coasting
    EXPECT_EQ(o.active, pedal::throttle);
    EXPECT_EQ(o.throttle, 0);
    EXPECT_EQ(o.brake, 0);
    o = c.step({a_for(-200), v, 0});                  // beyond: brake
    EXPECT_EQ(o.active, pedal::brake);
    EXPECT_NEAR(o.brake, 200 * 0.31 / 8000, 1e-9);
    o = c.step({a_for(100), v, 0});                   // inside the band: brake released, no throttle yet
    EXPECT_EQ(o.active, pedal::brake);
    EXPECT_EQ(o.throttle, 0);
    EXPECT_EQ(o.brake, 0);
    o = c.step({a_for(200), v, 0});                   // beyond: throttle
    EXPECT_EQ(o.active, pedal::throttle);
    EXPECT_NEAR(o.throttle, 200 / full_force(v), 1e-9);
}

TEST(LowerController, OptionalAccelerationFeedback) {
    acc_params p;
    p.accel_feedback_gain = 1;
    lower_controller c(p);
    // a_cmd = 0.5 + 1 (0.5 - 0.3) = 0.7.
    EXPECT_NEAR(c.step({0.5, 20, 0.3}).force_n, 1540 * 0.7 + resistance(20), 1e-9);
}

TEST(LowerController, NoRollingResistanceAtRest) {
    lower_controller c(acc_params{});
    EXPECT_NEAR(c.step({0.2, 0, 0}).force_n, 1540 * 0.2, 1e-9);
}

} // namespace
} // namespace tte::components::test
