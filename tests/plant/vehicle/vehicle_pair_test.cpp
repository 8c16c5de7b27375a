// The ACC plant: variable names (the integrator depends on them), the radar, gap geometry,
// input clamping and rejection, and both host models behind the same interface.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plant/vehicle/radar.h"
#include "plant/vehicle/vehicle_pair.h"
#include "tests/plant/vehicle/expectations.h"

namespace tte::plant::test {
namespace {

TEST(Radar, RangeEdge) {
    const radar_params r;   // 100 m
    const radar_reading in = measure(r, 99.99, 20, 25);
    EXPECT_TRUE(in.target);
    EXPECT_DOUBLE_EQ(in.gap_m, 99.99);
    EXPECT_DOUBLE_EQ(in.rel_speed_mps, -5);
    const radar_reading out = measure(r, 100.01, 20, 25);
    EXPECT_FALSE(out.target);
    EXPECT_EQ(out.gap_m, 0);
    EXPECT_EQ(out.rel_speed_mps, 0);
    EXPECT_TRUE(measure(r, 100, 1, 1).target);
    EXPECT_EQ(measure(r, -0.5, 1, 2).gap_m, 0);   // overlapping cars: gap 0, still a target
}

TEST(VehiclePair, VariablesHaveTheAgreedNamesAndUnits) {
    vehicle_pair pair(paper_acc_scenario(host_model::longitudinal));
    const char* names[] = {"throttle", "brake", "t", "x_host", "v_host", "a_host", "x_lead", "v_lead",
                           "gap", "radar_target", "radar_gap", "radar_rel_speed"};
    ASSERT_EQ(pair.variables().size(), std::size(names));
    for (std::size_t i = 0; i < std::size(names); ++i) {
        ASSERT_EQ(pair.find(names[i]), i) << names[i];
        EXPECT_EQ(pair.variables()[i].input, i < 2) << names[i];
    }
    EXPECT_EQ(pair.variables()[vehicle_pair::v_host].unit, "m/s");
    EXPECT_EQ(pair.variables()[vehicle_pair::a_host].unit, "m/s^2");
    EXPECT_FALSE(pair.find("speed"));
}

TEST(VehiclePair, InitialStateOfThePaperScenario) {
    for (host_model m : {host_model::longitudinal, host_model::ode}) {
        vehicle_pair pair(paper_acc_scenario(m));
        EXPECT_EQ(pair.get(vehicle_pair::t), 0);
        EXPECT_DOUBLE_EQ(pair.get(vehicle_pair::v_host), kmh(65));
        EXPECT_DOUBLE_EQ(pair.get(vehicle_pair::x_lead), 130);
        EXPECT_DOUBLE_EQ(pair.get(vehicle_pair::gap), 130 - 4.5);   // centres 130 m apart, 4.5 m cars
        EXPECT_EQ(pair.get(vehicle_pair::radar_target), 0);         // 125.5 m: beyond the 100 m range
        EXPECT_EQ(pair.get(vehicle_pair::radar_gap), 0);
    }
}

TEST(VehiclePair, LeadAndRadarFollowTime) {
    vehicle_pair_params p = paper_acc_scenario(host_model::longitudinal);
    p.host_v0_mps = 0;   // the host stays put (no throttle): the gap is the lead's travel
    p.lead_speeds = {{0, 10}};
    p.lead_x0_m = 80;
    vehicle_pair pair(p);
    // gap = 80 + 10 t - 4.5: reaches 100 m at t = 2.45 s.
    for (int k = 0; k < 2440; ++k) pair.step(1e-3);
    EXPECT_NEAR(pair.get(vehicle_pair::t), 2.44, 1e-12);
    EXPECT_NEAR(pair.get(vehicle_pair::gap), 80 + 24.4 - 4.5, 1e-9);
    EXPECT_EQ(pair.get(vehicle_pair::radar_target), 1);
    EXPECT_NEAR(pair.get(vehicle_pair::radar_gap), 99.9, 1e-9);
    EXPECT_DOUBLE_EQ(pair.get(vehicle_pair::radar_rel_speed), 10);
    for (int k = 0; k < 20; ++k) pair.step(1e-3);
    EXPECT_EQ(pair.get(vehicle_pair::radar_target), 0);
    EXPECT_EQ(pair.get(vehicle_pair::radar_rel_speed), 0);
}

TEST(VehiclePair, TimeIsExactAfterManySteps) {
    vehicle_pair pair(paper_acc_scenario(host_model::longitudinal));
    for (int k = 0; k < 100000; ++k) pair.step(1e-3);
    EXPECT_DOUBLE_EQ(pair.get(vehicle_pair::t), 100.0);
    // The lead's position at exactly 100 s: 130 + areas (60 km/h for 45 s, ramp to 90 by 55,
    // 90 until 75, ramp to 50 by 85, 50 until 100).
    const double v60 = kmh(60), v90 = kmh(90), v50 = kmh(50);
    const double x = 130 + v60 * 45 + (v60 + v90) / 2 * 10 + v90 * 20 + (v90 + v50) / 2 * 10 + v50 * 15;
    EXPECT_NEAR(pair.get(vehicle_pair::x_lead), x, 1e-9);
}

TEST(VehiclePair, InputsAreClampedOutputsAndNaNRejected) {
    vehicle_pair pair(paper_acc_scenario(host_model::longitudinal));
    pair.set(vehicle_pair::throttle, 1.7);
    EXPECT_EQ(pair.get(vehicle_pair::throttle), 1);
    pair.set(vehicle_pair::brake, -0.2);
    EXPECT_EQ(pair.get(vehicle_pair::brake), 0);
    EXPECT_THROW(pair.set(vehicle_pair::v_host, 3), std::invalid_argument);
    EXPECT_THROW(pair.set(vehicle_pair::throttle, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
    EXPECT_THROW(pair.set(99, 0), std::invalid_argument);
}

TEST(VehiclePair, ChecksItsParameters) {
    vehicle_pair_params p;
    p.host.mass_kg = 0;
    p.lead_speeds = {};
    p.radar.range_m = -1;
    const auto problems = p.check();
    ASSERT_EQ(problems.size(), 3u);
    EXPECT_NE(problems[0].find("host.mass_kg"), std::string::npos);
    EXPECT_THROW(vehicle_pair{p}, std::invalid_argument);
    vehicle_pair_params overlap;
    overlap.lead_x0_m = 3;
    EXPECT_EQ(overlap.check().size(), 1u);
}

TEST(VehiclePair, BothHostModelsRespondToThrottle) {
    for (host_model m : {host_model::longitudinal, host_model::ode}) {
        vehicle_pair pair(paper_acc_scenario(m));
        pair.set(vehicle_pair::throttle, 0.6);
        for (int k = 0; k < 3000; ++k) pair.step(1e-3);
        EXPECT_GT(pair.get(vehicle_pair::v_host), kmh(65) + 1.5) << to_string(m);
        EXPECT_GT(pair.get(vehicle_pair::a_host), 0.5) << to_string(m);
        EXPECT_NEAR(pair.get(vehicle_pair::x_host), pair.host().position(), 0) << to_string(m);
    }
}

} // namespace
} // namespace tte::plant::test
