#include "cosim/components/acc/lower_controller.h"

#include <algorithm>
#include <stdexcept>

namespace tte::components {

const char* to_string(pedal p) { return p == pedal::throttle ? "throttle" : "brake"; }

namespace {
constexpr double g = 9.81;
constexpr double pi = 3.14159265358979323846;

double map_torque(const std::vector<engine_point>& m, double rpm) {
    if (rpm <= m.front().rpm) return m.front().torque_nm;
    for (std::size_t i = 1; i < m.size(); ++i)
        if (rpm <= m[i].rpm)
            return m[i - 1].torque_nm + (m[i].torque_nm - m[i - 1].torque_nm) * (rpm - m[i - 1].rpm) / (m[i].rpm - m[i - 1].rpm);
    return m.back().torque_nm;
}
} // namespace

lower_controller::lower_controller(const acc_params& p) : p_(p) {
    const auto problems = p.check();
    if (!problems.empty()) {
        std::string msg = "lower_controller:";
        for (const auto& s : problems) msg += "\n  " + s;
        throw std::invalid_argument(msg);
    }
}

double lower_controller::full_throttle_force(double v) const {
    const nominal_vehicle& n = p_.vehicle;
    const double rpm = std::max(v, 0.0) / n.wheel_radius_m * n.gear_ratio * 60 / (2 * pi);
    return map_torque(n.torque_map, rpm) * n.gear_ratio * n.driveline_efficiency / n.wheel_radius_m;
}

double lower_controller::resistance(double v) const {
    const nominal_vehicle& n = p_.vehicle;
    return 0.5 * n.air_density_kgpm3 * n.drag_area_m2 * v * v + (v > 0 ? n.rolling_coefficient * n.mass_kg * g : 0);
}

lower_outputs lower_controller::step(const lower_inputs& in) {
    const nominal_vehicle& n = p_.vehicle;
    const double m_eff = n.mass_kg + n.rotating_mass_kg;
    const double a_cmd = in.a_des_mps2 + p_.accel_feedback_gain * (in.a_des_mps2 - in.a_measured_mps2);
    lower_outputs out;
    out.force_n = m_eff * a_cmd + resistance(in.v_host_mps);
    const double band = p_.hysteresis_mps2 * m_eff;
    if (active_ == pedal::throttle && out.force_n < -band) active_ = pedal::brake;
    else if (active_ == pedal::brake && out.force_n > band) active_ = pedal::throttle;
    out.active = active_;
    if (active_ == pedal::throttle) out.throttle = std::clamp(out.force_n / full_throttle_force(in.v_host_mps), 0.0, 1.0);
    else out.brake = std::clamp(-out.force_n * p_.brake_gain_per_n, 0.0, 1.0);
    return out;
}

} // namespace tte::components
