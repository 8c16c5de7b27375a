#include "cosim/components/acc/acc_params.h"

#include <cmath>
#include <sstream>

namespace tte::components {

namespace {
struct problems {
    std::vector<std::string> list;
    void add(const std::string& name, const char* rule, double v) {
        std::ostringstream s;
        s << name << " " << rule << " (got " << v << ")";
        list.push_back(s.str());
    }
    void positive(const std::string& name, double v) {
        if (!(std::isfinite(v) && v > 0)) add(name, "must be > 0", v);
    }
    void non_negative(const std::string& name, double v) {
        if (!(std::isfinite(v) && v >= 0)) add(name, "must be >= 0", v);
    }
};
} // namespace

std::vector<std::string> acc_params::check() const {
    problems p;
    p.positive("set_speed_mps", set_speed_mps);
    p.positive("time_gap_s", time_gap_s);
    p.non_negative("standstill_gap_m", standstill_gap_m);
    p.positive("speed_gain", speed_gain);
    p.positive("gap_gain", gap_gain);
    p.non_negative("range_rate_gain", range_rate_gain);
    p.positive("max_accel_mps2", max_accel_mps2);
    if (!(std::isfinite(min_accel_mps2) && min_accel_mps2 < 0)) p.add("min_accel_mps2", "must be < 0", min_accel_mps2);
    const nominal_vehicle& v = vehicle;
    p.positive("vehicle.mass_kg", v.mass_kg);
    p.non_negative("vehicle.rotating_mass_kg", v.rotating_mass_kg);
    p.positive("vehicle.wheel_radius_m", v.wheel_radius_m);
    p.positive("vehicle.gear_ratio", v.gear_ratio);
    if (!(std::isfinite(v.driveline_efficiency) && v.driveline_efficiency > 0 && v.driveline_efficiency <= 1))
        p.add("vehicle.driveline_efficiency", "must be in (0, 1]", v.driveline_efficiency);
    if (v.torque_map.empty()) p.list.push_back("vehicle.torque_map must have at least one point");
    for (std::size_t i = 0; i < v.torque_map.size(); ++i) {
        const std::string at = "vehicle.torque_map[" + std::to_string(i) + "]";
        p.non_negative(at + ".rpm", v.torque_map[i].rpm);
        p.positive(at + ".torque_nm", v.torque_map[i].torque_nm);   // the inverse divides by it
        if (i > 0 && !(v.torque_map[i].rpm > v.torque_map[i - 1].rpm))
            p.add(at + ".rpm", "must be greater than the previous point's rpm", v.torque_map[i].rpm);
    }
    p.non_negative("vehicle.drag_area_m2", v.drag_area_m2);
    p.non_negative("vehicle.air_density_kgpm3", v.air_density_kgpm3);
    p.non_negative("vehicle.rolling_coefficient", v.rolling_coefficient);
    p.positive("brake_gain_per_n", brake_gain_per_n);
    p.non_negative("hysteresis_mps2", hysteresis_mps2);
    p.non_negative("accel_feedback_gain", accel_feedback_gain);
    return p.list;
}

} // namespace tte::components
