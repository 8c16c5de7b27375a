#include "plant/vehicle/longitudinal_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tte::plant {

longitudinal_model::longitudinal_model(const vehicle_params& p, double x0_m, double v0_mps)
    : p_(p), m_eff_(effective_mass(p)) {
    auto problems = p.check();
    if (!std::isfinite(x0_m)) problems.push_back("initial position must be finite");
    if (!(std::isfinite(v0_mps) && v0_mps >= 0)) problems.push_back("initial speed must be >= 0");
    require_valid(problems, "longitudinal_model");
    state_ << x0_m, v0_mps, 0, 0;
}

void longitudinal_model::set_commands(double throttle, double brake) {
    throttle_cmd_ = std::clamp(throttle, 0.0, 1.0);
    brake_cmd_ = std::clamp(brake, 0.0, 1.0);
}

double longitudinal_model::net_force(double v, double ut, double ub) const {
    const double grip = p_.tyre_road_mu * p_.mass_kg * gravity_mps2;
    const double tyre = std::clamp(drive_force(p_, v, ut) - brake_force(p_, ub), -grip, grip);
    return tyre - drag_force(p_, v) - rolling_force(p_);
}

// Integration. The actuator lags are linear and decoupled from the motion, so they are
// advanced exactly (u(s) = c + (u0 - c) e^{-s/tau}; this stays correct for any tau, also
// tau << dt). Position and speed use classic RK4 with the actuators evaluated exactly at
// the stage times: the right-hand side is smooth except at the torque map's breakpoints
// and the grip limit (a kink costs one step a first-order local error), and the fastest
// dynamics left are the speed's own (m / (rho CdA v) ~ 100 s), so the global error at
// dt = 1 ms is far below 1e-9 m/s, i.e. the model is "exact" at the plant step, at the
// cost of four force evaluations (~0.1 us).
void longitudinal_model::step(double dt) {
    if (!(dt > 0)) throw std::invalid_argument("longitudinal_model: step must be > 0");
    const double tau = p_.actuator_time_constant_s;
    const double ut0 = state_[2], ub0 = state_[3];
    auto actuator = [&](double u0, double c, double s) { return tau > 0 ? c + (u0 - c) * std::exp(-s / tau) : c; };
    auto ut = [&](double s) { return actuator(ut0, throttle_cmd_, s); };
    auto ub = [&](double s) { return actuator(ub0, brake_cmd_, s); };

    const double x0 = state_[0], v0 = state_[1];
    // At rest brake and rolling resistance are reactions (up to their full value): the car
    // moves off only if the drive overcomes them. The actuators move monotonically within
    // a step, so the largest push is at one end of it.
    if (v0 <= 0) {
        const double grip = p_.tyre_road_mu * p_.mass_kg * gravity_mps2;
        auto push = [&](double s) {
            return std::min(drive_force(p_, 0, ut(s)), grip) - brake_force(p_, ub(s)) - rolling_force(p_);
        };
        if (std::max(push(0), push(dt)) <= 0) {
            state_ << x0, 0, ut(dt), ub(dt);
            accel_ = 0;
            return;
        }
    }
    auto accel = [&](double v, double s) { return net_force(std::max(v, 0.0), ut(s), ub(s)) / m_eff_; };
    const double h = dt;
    const double k1x = v0, k1v = accel(v0, 0);
    const double k2x = v0 + 0.5 * h * k1v, k2v = accel(k2x, 0.5 * h);
    const double k3x = v0 + 0.5 * h * k2v, k3v = accel(k3x, 0.5 * h);
    const double k4x = v0 + h * k3v, k4v = accel(k4x, h);
    double x1 = x0 + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    double v1 = v0 + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (v1 < 0) {
        // Stopped within the step: the speed reached zero at about t* = dt v0 / (v0 - v1)
        // (deceleration nearly constant over one step), having covered v0 t* / 2.
        x1 = x0 + 0.5 * v0 * (dt * v0 / (v0 - v1));
        v1 = 0;
    }
    state_ << x1, v1, ut(dt), ub(dt);
    accel_ = (v1 - v0) / dt;
}

} // namespace tte::plant
