#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plant/vehicle/vehicle_params.h"
#include "tests/plant/vehicle/expectations.h"

namespace tte::plant::test {
namespace {

bool mentions(const std::vector<std::string>& problems, const std::string& what) {
    for (const auto& p : problems)
        if (p.find(what) != std::string::npos) return true;
    return false;
}

TEST(VehicleParams, DefaultsAreValid) { EXPECT_TRUE(vehicle_params{}.check().empty()); }

TEST(VehicleParams, CheckNamesEveryBadValue) {
    vehicle_params p;
    p.mass_kg = -1500;
    p.wheel_radius_m = 0;
    p.torque_map = {{1000, 150}, {3000, 200}, {2000, 210}};
    p.driveline_efficiency = 1.2;
    p.drag_area_m2 = std::numeric_limits<double>::quiet_NaN();
    p.actuator_time_constant_s = -0.1;
    p.tyre_road_mu = 0;
    const auto problems = p.check();
    EXPECT_EQ(problems.size(), 7u);
    EXPECT_TRUE(mentions(problems, "mass_kg must be > 0 (got -1500)"));
    EXPECT_TRUE(mentions(problems, "wheel_radius_m"));
    EXPECT_TRUE(mentions(problems, "torque_map[2].rpm must be greater than the previous"));
    EXPECT_TRUE(mentions(problems, "driveline_efficiency must be in (0, 1]"));
    EXPECT_TRUE(mentions(problems, "drag_area_m2 must be >= 0 (got nan)"));
    EXPECT_TRUE(mentions(problems, "actuator_time_constant_s"));
    EXPECT_TRUE(mentions(problems, "tyre_road_mu"));
}

TEST(VehicleParams, EmptyTorqueMapAndHeavyWheels) {
    vehicle_params p;
    p.torque_map.clear();
    p.wheel_mass_kg = 400;
    const auto problems = p.check();
    EXPECT_TRUE(mentions(problems, "torque_map must have at least one point"));
    EXPECT_TRUE(mentions(problems, "wheel_mass_kg must be < mass_kg / 4"));
}

TEST(VehicleParams, TorqueMapInterpolatesLinearlyAndCutsOff) {
    vehicle_params p;   // {1000,150} {2000,190} {3000,210} {4000,215} {5000,200} {6000,175}, cut-off 6500
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 500), 150);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 1000), 150);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 1500), 170);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 2750), 205);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 5600), 185);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 6400), 175);
    EXPECT_DOUBLE_EQ(full_throttle_torque(p, 6501), 0);
}

TEST(VehicleParams, DriveForceAtTheRoad) {
    vehicle_params p;
    // 20 m/s: wheel 20 / 0.31 rad/s, engine x4 => 2464.4 rpm, torque 190 + 0.4644 * 20.
    const double rpm = 20 / 0.31 * 4 * 60 / (2 * pi);
    const double torque = 190 + (rpm - 2000) / 1000 * 20;
    EXPECT_NEAR(drive_force(p, 20, 0.5), 0.5 * torque * 4 * 0.9 / 0.31, 1e-9);
    EXPECT_NEAR(drag_force(p, 20), 0.5 * 1.2 * 0.66 * 400, 1e-9);
    EXPECT_NEAR(rolling_force(p), 0.012 * 1500 * 9.81, 1e-9);
    EXPECT_NEAR(effective_mass(p), 1500 + 4 * 0.9 / (0.31 * 0.31), 1e-9);
}

} // namespace
} // namespace tte::plant::test
