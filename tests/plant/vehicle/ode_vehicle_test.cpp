// The ODE multibody car against closed forms (steady speed, friction-limited stop), against
// the point-mass model (same force laws: the step responses must agree), and for a settled
// start, standstill and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/vehicle/longitudinal_model.h"
#include "plant/vehicle/ode_vehicle.h"
#include "tests/plant/vehicle/expectations.h"

namespace tte::plant::test {
namespace {

constexpr double dt = 1e-3;

TEST(OdeVehicle, SettlesWhereDriveEqualsResistance) {
    const vehicle_params p;
    const double u = 0.3, v_ss = steady_speed(p, u);
    ode_vehicle car(p, 0, 0.85 * v_ss);
    car.set_commands(u, 0);
    for (int k = 0; k < 300 / dt; ++k) car.step(dt);
    EXPECT_NEAR(car.speed(), v_ss, 0.02 * v_ss);
    EXPECT_NEAR(car.speed(), v_ss, 0.005 * v_ss) << "(tighter: 300 s is > 4 speed time constants)";
    // Rolling without slip: the driven wheels turn at v / r.
    EXPECT_NEAR(car.wheel_spin(0) * p.wheel_radius_m, car.speed(), 1e-3);
}

TEST(OdeVehicle, FullBrakeStopIsFrictionLimited) {
    const vehicle_params p;
    const double v0 = kmh(100);
    ode_vehicle car(p, 0, v0);
    car.set_commands(0, 1);
    double x0 = car.position();
    bool reversed = false;
    int k = 0;
    for (; k < 20000 && car.speed() > 1e-3; ++k) {
        car.step(dt);
        // Spin is relative to the chassis, so pitching adds a few 0.01 rad/s; a brake that
        // reversed a wheel would show about -v / r.
        for (int w = 0; w < 4; ++w) reversed |= car.wheel_spin(w) < -0.05;
    }
    ASSERT_LT(k, 20000) << "did not stop";
    const double d = car.position() - x0;
    EXPECT_FALSE(reversed) << "a brake spun a wheel backwards";
    // The check: v0^2 / (2 mu g) within 5 %.
    EXPECT_NEAR(d, v0 * v0 / (2 * p.tyre_road_mu * g), 0.05 * d);

    // Refined: sliding friction mu m g plus rolling resistance and drag, after the brake
    // torque has built up (1 - e^{-t/tau}) to each wheel's grip mu N_i, with the axle loads
    // shifted by the deceleration (N = m g / 4 +- m a h / (2 L)). A wheel whose grip is G
    // and brake force B (1 - e^{-t/tau}) loses the dead time tau - t* (B / G - 1), t* the
    // instant it locks; the car loses the grip-weighted mean of those.
    const double m = p.mass_kg, a = p.tyre_road_mu * g, tau = p.actuator_time_constant_s;
    const double shift = m * a * p.cog_height_m / (2 * p.wheelbase_m);
    const double B = p.max_brake_torque_nm / 4 / p.wheel_radius_m;
    double dead = 0;
    for (double n : {m * g / 4 + shift, m * g / 4 - shift}) {
        const double G = p.tyre_road_mu * n;
        const double t_lock = -tau * std::log(1 - G / B);
        dead += G * (tau - t_lock * (B / G - 1)) / (p.tyre_road_mu * m * g / 2);
    }
    const double f = p.tyre_road_mu * m * g + p.rolling_coefficient * m * g;
    const double expected = stopping_distance(m, f, 0.5 * p.air_density_kgpm3 * p.drag_area_m2, v0) + v0 * dead;
    EXPECT_NEAR(d, expected, 0.015 * expected);

    // Stopped and held: the body rocks back on its springs (the centre of gravity moves a
    // few cm), then nothing creeps with the wheels locked.
    const double x_stop = car.position();
    for (int j = 0; j < 2000; ++j) car.step(dt);
    EXPECT_NEAR(car.position(), x_stop, 0.05);
    const double x_held = car.position();
    for (int j = 0; j < 2000; ++j) car.step(dt);
    EXPECT_NEAR(car.position(), x_held, 1e-4);
    EXPECT_NEAR(car.speed(), 0, 1e-4);
}

TEST(OdeVehicle, AgreesWithThePointMassModelOnAThrottleStep) {
    // Same car, same force laws (map, driveline, drag, rolling, lag, wheel inertia); ODE adds
    // tyre and suspension compliance, load transfer and an unconverged constraint solver.
    // Tolerance 0.05 m/s (0.25 % at 20 m/s): what those may cost on a straight line with
    // no wheel slip beyond the tyres' creep, far below the 2 % of the steady-state checks.
    const vehicle_params p;
    ode_vehicle ode(p, 0, 15);
    longitudinal_model lm(p, 0, 15);
    ode.set_commands(0.6, 0);
    lm.set_commands(0.6, 0);
    double worst = 0;
    for (int k = 1; k <= 20000; ++k) {
        ode.step(dt);
        lm.step(dt);
        worst = std::max(worst, std::abs(ode.speed() - lm.speed()));
        if (k == 5000 || k == 10000 || k == 20000) {
            EXPECT_NEAR(ode.speed(), lm.speed(), 0.05) << "at " << k * dt << " s";
            EXPECT_NEAR(ode.position(), lm.position(), 0.5) << "at " << k * dt << " s";
        }
    }
    EXPECT_GT(lm.speed(), 15 + 10) << "the step is a real acceleration";
    RecordProperty("worst_speed_difference_mps", std::to_string(worst));
}

TEST(OdeVehicle, StartsSettledWithoutTransient) {
    // At 65 km/h with no throttle, the car should coast exactly like the point mass from
    // the first step: springs and tyres start at their static deflection, wheels rolling.
    const vehicle_params p;
    ode_vehicle ode(p, 0, kmh(65));
    longitudinal_model lm(p, 0, kmh(65));
    double worst_a = 0, worst_z = 0;
    for (int k = 0; k < 2000; ++k) {
        ode.step(dt);
        lm.step(dt);
        worst_a = std::max(worst_a, std::abs(ode.acceleration() - lm.acceleration()));
        worst_z = std::max(worst_z, std::abs(ode.chassis_height() - p.cog_height_m));
    }
    EXPECT_LT(worst_a, 0.01);    // m/s^2, against a coasting deceleration of ~0.23
    EXPECT_LT(worst_z, 1e-4);    // m: the chassis does not settle (no drop, no bounce)
    EXPECT_LT(std::abs(ode.pitch()), 1e-3);
    RecordProperty("start_accel_deviation_mps2", std::to_string(worst_a));
    RecordProperty("start_height_deviation_m", std::to_string(worst_z));
}

TEST(OdeVehicle, DeterministicAndIndependentOfOtherVehicles) {
    const vehicle_params p;
    auto drive = [](ode_vehicle& car, int k) { car.set_commands(0.4 + 0.3 * std::sin(k * 1e-3), k > 4000 ? 0.2 : 0); };
    ode_vehicle alone(p, 0, 20);
    for (int k = 0; k < 6000; ++k) {
        drive(alone, k);
        alone.step(dt);
    }
    // The same car stepped in lockstep with another one (ODE's random constraint order is
    // one global generator): bit-identical.
    ode_vehicle a(p, 0, 20), other(p, 50, 30);
    for (int k = 0; k < 6000; ++k) {
        drive(a, k);
        other.set_commands(1, 0);
        a.step(dt);
        other.step(dt);
    }
    EXPECT_EQ(a.position(), alone.position());
    EXPECT_EQ(a.speed(), alone.speed());
}

TEST(OdeVehicle, RejectsBadParametersAndOptions) {
    vehicle_params p;
    p.suspension_stiffness_npm = -1;
    EXPECT_THROW(ode_vehicle(p, 0, 0), std::invalid_argument);
    ode_options o;
    o.iterations = 0;
    EXPECT_THROW(ode_vehicle(vehicle_params{}, 0, 0, o), std::invalid_argument);
    ode_vehicle car(vehicle_params{}, 0, 0);
    EXPECT_THROW(car.step(-1), std::invalid_argument);
}

} // namespace
} // namespace tte::plant::test
