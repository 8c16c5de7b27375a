#include "plant/vehicle/vehicle_params.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace tte::plant {

namespace {
constexpr double pi = 3.14159265358979323846;

// Collects "name must be ... (got v)" messages.
class problems {
  public:
    void positive(const char* name, double v) {
        if (!(std::isfinite(v) && v > 0)) add(name, "must be > 0", v);
    }
    void non_negative(const char* name, double v) {
        if (!(std::isfinite(v) && v >= 0)) add(name, "must be >= 0", v);
    }
    void add(const std::string& name, const char* rule, double v) {
        std::ostringstream s;
        s << name << " " << rule << " (got " << v << ")";
        list.push_back(s.str());
    }
    std::vector<std::string> list;
};
} // namespace

std::vector<std::string> vehicle_params::check() const {
    problems p;
    p.positive("mass_kg", mass_kg);
    p.positive("length_m", length_m);
    p.positive("wheel_radius_m", wheel_radius_m);
    p.positive("wheel_mass_kg", wheel_mass_kg);
    p.positive("wheel_inertia_kgm2", wheel_inertia_kgm2);
    if (std::isfinite(mass_kg) && mass_kg > 0 && std::isfinite(wheel_mass_kg) && wheel_mass_kg > 0 &&
        4 * wheel_mass_kg >= mass_kg)
        p.add("wheel_mass_kg", "must be < mass_kg / 4", wheel_mass_kg);
    if (torque_map.empty()) p.list.push_back("torque_map must have at least one point");
    for (std::size_t i = 0; i < torque_map.size(); ++i) {
        const std::string at = "torque_map[" + std::to_string(i) + "]";
        p.non_negative((at + ".rpm").c_str(), torque_map[i].rpm);
        p.non_negative((at + ".torque_nm").c_str(), torque_map[i].torque_nm);
        if (i > 0 && !(torque_map[i].rpm > torque_map[i - 1].rpm))
            p.add(at + ".rpm", "must be greater than the previous point's rpm", torque_map[i].rpm);
    }
    p.positive("max_engine_rpm", max_engine_rpm);
    if (!torque_map.empty() && std::isfinite(max_engine_rpm) && max_engine_rpm < torque_map.front().rpm)
        p.add("max_engine_rpm", "must be >= the first torque_map rpm", max_engine_rpm);
    p.positive("gear_ratio", gear_ratio);
    if (!(std::isfinite(driveline_efficiency) && driveline_efficiency > 0 && driveline_efficiency <= 1))
        p.add("driveline_efficiency", "must be in (0, 1]", driveline_efficiency);
    p.positive("max_brake_torque_nm", max_brake_torque_nm);
    p.positive("tyre_road_mu", tyre_road_mu);
    p.non_negative("drag_area_m2", drag_area_m2);
    p.non_negative("air_density_kgpm3", air_density_kgpm3);
    p.non_negative("rolling_coefficient", rolling_coefficient);
    p.non_negative("actuator_time_constant_s", actuator_time_constant_s);
    p.positive("wheelbase_m", wheelbase_m);
    p.positive("track_m", track_m);
    p.positive("cog_height_m", cog_height_m);
    p.positive("suspension_stiffness_npm", suspension_stiffness_npm);
    p.non_negative("suspension_damping_nspm", suspension_damping_nspm);
    p.positive("tyre_stiffness_npm", tyre_stiffness_npm);
    p.non_negative("tyre_damping_nspm", tyre_damping_nspm);
    return p.list;
}

double full_throttle_torque(const vehicle_params& p, double rpm) {
    const auto& m = p.torque_map;
    if (rpm > p.max_engine_rpm) return 0;
    if (rpm <= m.front().rpm) return m.front().torque_nm;
    for (std::size_t i = 1; i < m.size(); ++i) {
        if (rpm <= m[i].rpm) {
            const double f = (rpm - m[i - 1].rpm) / (m[i].rpm - m[i - 1].rpm);
            return m[i - 1].torque_nm + f * (m[i].torque_nm - m[i - 1].torque_nm);
        }
    }
    return m.back().torque_nm;
}

double engine_rpm(const vehicle_params& p, double wheel_radps) { return wheel_radps * p.gear_ratio * 60 / (2 * pi); }

double drive_force(const vehicle_params& p, double v_mps, double throttle) {
    const double rpm = engine_rpm(p, v_mps / p.wheel_radius_m);
    return throttle * full_throttle_torque(p, rpm) * p.gear_ratio * p.driveline_efficiency / p.wheel_radius_m;
}

double drag_force(const vehicle_params& p, double v_mps) {
    return 0.5 * p.air_density_kgpm3 * p.drag_area_m2 * v_mps * v_mps;
}

double rolling_force(const vehicle_params& p) { return p.rolling_coefficient * p.mass_kg * gravity_mps2; }

double brake_force(const vehicle_params& p, double brake) { return brake * p.max_brake_torque_nm / p.wheel_radius_m; }

double effective_mass(const vehicle_params& p) {
    return p.mass_kg + 4 * p.wheel_inertia_kgm2 / (p.wheel_radius_m * p.wheel_radius_m);
}

void require_valid(const std::vector<std::string>& problems, const std::string& what) {
    if (problems.empty()) return;
    std::string msg = what + ":";
    for (const auto& p : problems) msg += "\n  " + p;
    throw std::invalid_argument(msg);
}

} // namespace tte::plant
