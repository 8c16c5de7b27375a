#include <gtest/gtest.h>

#include "cosim/components/acc/upper_controller.h"

namespace tte::components::test {
namespace {

upper_inputs inputs(double v, bool target, double gap = 0, double rel = 0) {
    upper_inputs in;
    in.v_host_mps = v;
    in.target = target;
    in.gap_m = gap;
    in.rel_speed_mps = rel;
    in.set_speed_mps = 22;
    in.time_gap_s = 1.5;
    return in;
}

TEST(UpperController, SpeedControlWithoutTarget) {
    acc_params p;   // speed gain 0.3, limits +2 / -3.5
    upper_controller c(p);
    upper_outputs o = c.step(inputs(20, false));
    EXPECT_NEAR(o.a_des_mps2, 0.3 * 2, 1e-12);
    EXPECT_EQ(o.mode, acc_mode::speed);
    EXPECT_EQ(o.desired_gap_m, 0);
    EXPECT_DOUBLE_EQ(c.step(inputs(10, false)).a_des_mps2, 2.0);     // 3.6 limited to +2
    EXPECT_DOUBLE_EQ(c.step(inputs(40, false)).a_des_mps2, -3.5);    // -5.4 limited
}

TEST(UpperController, SpacingControlBehindASlowerCloseLead) {
    acc_params p;   // standstill 5 m, gap gain 0.2, range-rate gain 1/1.5
    upper_controller c(p);
    // v 20, desired gap 5 + 1.5 * 20 = 35; gap 30, closing at 2 m/s:
    // a_s = 0.2 (30 - 35) + (2/3)(-2) = -2.3333; a_v = 0.3 * 2 = 0.6.
    const upper_outputs o = c.step(inputs(20, true, 30, -2));
    EXPECT_NEAR(o.a_des_mps2, -1 - 4.0 / 3, 1e-12);
    EXPECT_EQ(o.mode, acc_mode::spacing);
    EXPECT_DOUBLE_EQ(o.desired_gap_m, 35);
    EXPECT_EQ(c.mode(), acc_mode::spacing);
}

TEST(UpperController, SpeedControlBehindAFasterOrFarLead) {
    upper_controller c(acc_params{});
    // Far: gap 90, desired 35: a_s = 11 + 0 > a_v = 0.6.
    EXPECT_EQ(c.step(inputs(20, true, 90, 0)).mode, acc_mode::speed);
    // Lead pulling away at the desired gap: a_s = (2/3) 3 = 2 > 0.6.
    upper_outputs o = c.step(inputs(20, true, 35, 3));
    EXPECT_EQ(o.mode, acc_mode::speed);
    EXPECT_NEAR(o.a_des_mps2, 0.6, 1e-12);
    // Above the set speed behind a faster lead: still speed control, slowing down.
    o = c.step(inputs(24, true, 60, 5));
    EXPECT_EQ(o.mode, acc_mode::speed);
    EXPECT_NEAR(o.a_des_mps2, -0.6, 1e-12);
}

TEST(UpperController, ModeSwitchIsContinuous) {
    // Where a_s crosses a_v the output is the same from both sides.
    upper_controller c(acc_params{});
    // v 20: a_v = 0.6; a_s = 0.2 (gap - 35) => equal at gap = 38.
    const double below = c.step(inputs(20, true, 38 - 1e-9, 0)).a_des_mps2;
    const double above = c.step(inputs(20, true, 38 + 1e-9, 0)).a_des_mps2;
    EXPECT_NEAR(below, 0.6, 1e-9);
    EXPECT_NEAR(above, 0.6, 1e-9);
}

TEST(UpperController, ChecksParameters) {
    acc_params p;
    p.time_gap_s = 0;
    p.min_accel_mps2 = 1;
    p.vehicle.torque_map = {{1000, 100}, {900, 120}};
    const auto problems = p.check();
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_NE(problems[0].find("time_gap_s must be > 0 (got 0)"), std::string::npos);
    EXPECT_NE(problems[1].find("min_accel_mps2 must be < 0"), std::string::npos);
    EXPECT_NE(problems[2].find("vehicle.torque_map[1].rpm"), std::string::npos);
    EXPECT_THROW(upper_controller{p}, std::invalid_argument);
    EXPECT_TRUE(acc_params{}.check().empty());
}

} // namespace
} // namespace tte::components::test
