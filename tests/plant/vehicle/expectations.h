#pragma once
// Closed-form expectations for the vehicle tests, written from the parameter definitions
// (vehicle_params.h) without using the library's force functions.
#include <cmath>
#include <functional>

#include "plant/vehicle/vehicle_params.h"

namespace tte::plant::test {

inline constexpr double g = 9.81;
inline constexpr double pi = 3.14159265358979323846;
inline double kmh(double v) { return v / 3.6; }

// Full-throttle torque: linear between map points, flat outside, none above max rpm.
inline double map_torque(const vehicle_params& p, double rpm) {
    if (rpm > p.max_engine_rpm) return 0;
    const auto& m = p.torque_map;
    if (rpm <= m.front().rpm) return m.front().torque_nm;
    for (std::size_t i = 1; i < m.size(); ++i)
        if (rpm <= m[i].rpm)
            return m[i - 1].torque_nm + (m[i].torque_nm - m[i - 1].torque_nm) * (rpm - m[i - 1].rpm) / (m[i].rpm - m[i - 1].rpm);
    return m.back().torque_nm;
}

// Drive - drag - rolling resistance at speed v and throttle u, N.
inline double surplus_force(const vehicle_params& p, double v, double u) {
    const double rpm = v / p.wheel_radius_m * p.gear_ratio * 60 / (2 * pi);
    const double drive = u * map_torque(p, rpm) * p.gear_ratio * p.driveline_efficiency / p.wheel_radius_m;
    return drive - 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * v * v - p.rolling_coefficient * p.mass_kg * g;
}

// The root of f on [lo, hi] (f(lo) > 0 > f(hi)) by bisection.
inline double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// Speed where drive = drag + rolling at throttle u.
inline double steady_speed(const vehicle_params& p, double u) {
    return bisect([&](double v) { return surplus_force(p, v, u); }, 0.1, 100);
}

// Distance to stop from v0 under a constant retarding force F plus drag k v^2 (mass m):
// m v dv/dx = -(F + k v^2)  =>  x = m / (2k) ln(1 + k v0^2 / F).
inline double stopping_distance(double m, double F, double k, double v0) {
    return k > 0 ? m / (2 * k) * std::log(1 + k * v0 * v0 / F) : m * v0 * v0 / (2 * F);
}

} // namespace tte::plant::test
