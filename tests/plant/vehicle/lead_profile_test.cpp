#include <gtest/gtest.h>

#include "plant/vehicle/lead_profile.h"

namespace tte::plant::test {
namespace {

TEST(LeadProfile, SpeedIsPiecewiseLinearAndPositionItsExactIntegral) {
    // 10 m/s until 2 s, up to 20 m/s at 4 s, down to 5 m/s at 7 s, then constant; x0 = 100.
    const lead_profile lead({{2, 10}, {4, 20}, {7, 5}}, 100);
    EXPECT_DOUBLE_EQ(lead.speed(0), 10);
    EXPECT_DOUBLE_EQ(lead.speed(3), 15);
    EXPECT_DOUBLE_EQ(lead.speed(5.5), 12.5);
    EXPECT_DOUBLE_EQ(lead.speed(100), 5);
    // Areas by hand: 0..2: 20; 2..4: 30; 4..7: 37.5; then 5 m/s.
    EXPECT_DOUBLE_EQ(lead.position(0), 100);
    EXPECT_DOUBLE_EQ(lead.position(1), 110);
    EXPECT_DOUBLE_EQ(lead.position(2), 120);
    EXPECT_DOUBLE_EQ(lead.position(3), 120 + 10 + 2.5);        // 10 t + 5/2 t^2 at t = 1
    EXPECT_DOUBLE_EQ(lead.position(4), 150);
    EXPECT_DOUBLE_EQ(lead.position(5), 150 + 20 - 2.5);        // 20 t - 5/2 t^2 at t = 1
    EXPECT_DOUBLE_EQ(lead.position(7), 187.5);
    EXPECT_DOUBLE_EQ(lead.position(17), 237.5);
    EXPECT_DOUBLE_EQ(lead.acceleration(3), 5);
    EXPECT_DOUBLE_EQ(lead.acceleration(6), -5);
    EXPECT_DOUBLE_EQ(lead.acceleration(8), 0);
}

TEST(LeadProfile, OneBreakpointIsConstantSpeed) {
    const lead_profile lead({{0, 16}}, 130);
    EXPECT_DOUBLE_EQ(lead.position(45), 130 + 16 * 45);
}

TEST(LeadProfile, ChecksBreakpoints) {
    EXPECT_EQ(lead_profile::check({}).size(), 1u);
    const auto problems = lead_profile::check({{0, 10}, {5, -1}, {5, 3}, {-1, 2}});
    ASSERT_EQ(problems.size(), 4u);
    EXPECT_NE(problems[0].find("point 1"), std::string::npos);
    EXPECT_NE(problems[0].find("speed must be >= 0"), std::string::npos);
    EXPECT_NE(problems[1].find("point 2"), std::string::npos);
    EXPECT_NE(problems[1].find("greater than the previous"), std::string::npos);
    EXPECT_NE(problems[2].find("point 3"), std::string::npos);   // negative time
    EXPECT_NE(problems[3].find("point 3"), std::string::npos);   // and not increasing
    EXPECT_THROW(lead_profile({{1, 2}, {1, 3}}, 0), std::invalid_argument);
}

} // namespace
} // namespace tte::plant::test
