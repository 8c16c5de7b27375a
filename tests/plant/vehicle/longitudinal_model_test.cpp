// The point-mass model against closed forms: steady speed at constant throttle (drive =
// drag + rolling, solved by bisection), stopping distances (brake-limited and
// friction-limited, with the actuator lag), the actuator lag itself, standstill.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/vehicle/longitudinal_model.h"
#include "tests/plant/vehicle/expectations.h"

namespace tte::plant::test {
namespace {

constexpr double dt = 1e-3;

// Runs until the car stops (or max_s); returns the distance covered.
double stop_distance(host_vehicle& car, double max_s = 60) {
    const double x0 = car.position();
    for (int k = 0; k < max_s / dt && car.speed() > 0; ++k) car.step(dt);
    EXPECT_EQ(car.speed(), 0) << "did not stop";
    return car.position() - x0;
}

TEST(LongitudinalModel, SettlesWhereDriveEqualsResistance) {
    const vehicle_params p;
    for (double u : {0.2, 0.35}) {
        const double v_ss = steady_speed(p, u);
        for (double start : {0.85, 1.15}) {
            longitudinal_model car(p, 0, start * v_ss);
            car.set_commands(u, 0);
            for (int k = 0; k < 300 / dt; ++k) car.step(dt);
            EXPECT_NEAR(car.speed(), v_ss, 0.02 * v_ss) << "throttle " << u << " from " << start << " v_ss";
            EXPECT_NEAR(car.speed(), v_ss, 0.005 * v_ss) << "(tighter: 300 s is > 4 speed time constants)";
        }
    }
}

TEST(LongitudinalModel, BrakeLimitedStopFromItsBrakeForce) {
    vehicle_params p;
    const double v0 = kmh(100), b = 0.3;
    longitudinal_model car(p, 0, v0);
    car.set_commands(0, b);
    const double d = stop_distance(car);
    // Brake force b T / r (below the grip limit mu m g), on the wheels' effective mass.
    const double m_eff = p.mass_kg + 4 * p.wheel_inertia_kgm2 / (p.wheel_radius_m * p.wheel_radius_m);
    const double f_brake = b * p.max_brake_torque_nm / p.wheel_radius_m;
    ASSERT_LT(f_brake, p.tyre_road_mu * p.mass_kg * g);
    const double f_roll = p.rolling_coefficient * p.mass_kg * g;
    const double k = 0.5 * p.air_density_kgpm3 * p.drag_area_m2;
    const double a = (f_brake + f_roll) / m_eff, tau = p.actuator_time_constant_s;
    // The brake builds up as 1 - e^{-t/tau}: a dead time tau, less a tau^2 / 2.
    const double expected = stopping_distance(m_eff, f_brake + f_roll, k, v0) + v0 * tau - a * tau * tau / 2;
    EXPECT_NEAR(d, expected, 0.01 * expected);
    // The coarse check: v0^2 / (2 a_brake) within 5 %.
    EXPECT_NEAR(d, v0 * v0 / (2 * f_brake / m_eff), 0.05 * d);
}

TEST(LongitudinalModel, FullBrakeIsFrictionLimited) {
    vehicle_params p;
    p.actuator_time_constant_s = 0;   // no lag: the pure friction-limited distance
    const double v0 = kmh(100);
    longitudinal_model car(p, 0, v0);
    car.set_commands(0, 1);
    const double d = stop_distance(car);
    const double m_eff = p.mass_kg + 4 * p.wheel_inertia_kgm2 / (p.wheel_radius_m * p.wheel_radius_m);
    const double f = p.tyre_road_mu * p.mass_kg * g + p.rolling_coefficient * p.mass_kg * g;
    const double k = 0.5 * p.air_density_kgpm3 * p.drag_area_m2;
    EXPECT_NEAR(d, stopping_distance(m_eff, f, k, v0), 0.001 * d);
    EXPECT_NEAR(d, v0 * v0 / (2 * p.tyre_road_mu * g), 0.05 * d);
}

TEST(LongitudinalModel, ActuatorsFollowAFirstOrderLag) {
    const vehicle_params p;   // tau 0.1 s
    longitudinal_model car(p, 0, 10);
    car.set_commands(0.8, 0);
    for (int k = 0; k < 100; ++k) car.step(dt);   // one time constant
    EXPECT_NEAR(car.throttle_actuator(), 0.8 * (1 - std::exp(-1.0)), 1e-12);
    car.set_commands(0, 0.5);
    for (int k = 0; k < 200; ++k) car.step(dt);
    EXPECT_NEAR(car.throttle_actuator(), 0.8 * (1 - std::exp(-1.0)) * std::exp(-2.0), 1e-12);
    EXPECT_NEAR(car.brake_actuator(), 0.5 * (1 - std::exp(-2.0)), 1e-12);
    car.set_commands(7, -3);   // clamped
    for (int k = 0; k < 2000; ++k) car.step(dt);
    EXPECT_NEAR(car.throttle_actuator(), 1, 1e-6);
    EXPECT_NEAR(car.brake_actuator(), 0, 1e-6);
}

TEST(LongitudinalModel, ConstantForceMotionIsExact) {
    // No drag, no rolling, a flat torque map, no lag: constant acceleration F / m_eff, so
    // x and v after 10 s are known exactly (RK4 integrates a constant exactly).
    vehicle_params p;
    p.drag_area_m2 = 0;
    p.rolling_coefficient = 0;
    p.torque_map = {{0, 100}};
    p.actuator_time_constant_s = 0;
    longitudinal_model car(p, 5, 2);
    car.set_commands(0.5, 0);
    for (int k = 0; k < 10000; ++k) car.step(dt);
    const double a = 0.5 * 100 * p.gear_ratio * p.driveline_efficiency / p.wheel_radius_m /
                     (p.mass_kg + 4 * p.wheel_inertia_kgm2 / (p.wheel_radius_m * p.wheel_radius_m));
    EXPECT_NEAR(car.speed(), 2 + a * 10, 1e-9);
    EXPECT_NEAR(car.position(), 5 + 2 * 10 + a * 50, 1e-7);
    EXPECT_NEAR(car.acceleration(), a, 1e-9);
}

TEST(LongitudinalModel, NeverRollsBackwards) {
    vehicle_params p;
    longitudinal_model car(p, 0, 1);
    car.set_commands(0, 0);   // rolling resistance alone stops it
    for (int k = 0; k < 20000; ++k) {
        car.step(dt);
        ASSERT_GE(car.speed(), 0);
    }
    EXPECT_EQ(car.speed(), 0);
    const double x = car.position();
    // Rolling resistance and brake hold the car; a small throttle does not overcome the brake.
    car.set_commands(0.05, 0.2);
    for (int k = 0; k < 2000; ++k) car.step(dt);
    EXPECT_EQ(car.position(), x);
    EXPECT_EQ(car.acceleration(), 0);
    // Throttle alone moves it off.
    car.set_commands(0.3, 0);
    for (int k = 0; k < 2000; ++k) car.step(dt);
    EXPECT_GT(car.speed(), 0.2);
}

TEST(LongitudinalModel, RejectsBadParameters) {
    vehicle_params p;
    p.mass_kg = -1;
    EXPECT_THROW(longitudinal_model(p, 0, 0), std::invalid_argument);
    EXPECT_THROW(longitudinal_model(vehicle_params{}, 0, -1), std::invalid_argument);
    longitudinal_model car(vehicle_params{}, 0, 0);
    EXPECT_THROW(car.step(0), std::invalid_argument);
}

} // namespace
} // namespace tte::plant::test
