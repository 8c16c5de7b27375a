#include "cosim/scenario/plant_reader.h"

#include <cmath>
#include <sstream>

namespace tte::cosim::detail {
namespace {

std::optional<double> read_physical(diagnostics& d, const located& at, physical kind, bool positive = false,
                                    bool allow_negative = false) {
    const auto text = read_scalar(d, at, describe(kind));
    if (!text) return std::nullopt;
    const auto r = parse_physical(*text, kind);
    if (!r) {
        d.error(at, r.error);
        return std::nullopt;
    }
    if (positive && *r <= 0) {
        d.error(at, "must be greater than 0, got '" + *text + "'");
        return std::nullopt;
    }
    if (!allow_negative && *r < 0) {
        d.error(at, "must not be negative, got '" + *text + "'");
        return std::nullopt;
    }
    return *r;
}

// [[t, v], ...]: times strictly increasing from 0, speeds >= 0.
void read_profile(diagnostics& d, const located& at, plant_config& p) {
    const auto items = read_list(d, at, "a list of [time, speed] points, e.g. [[0 s, 60 km/h], [50 s, 90 km/h]]");
    if (!items) return;
    if (items->empty()) {
        d.error(at, "the speed profile needs at least one [time, speed] point");
        return;
    }
    std::vector<speed_point> points;
    bool ok = true;
    for (const located& item : *items) {
        const auto pair = read_list(d, item, "a [time, speed] pair");
        if (!pair) {
            ok = false;
            continue;
        }
        if (pair->size() != 2) {
            d.error(item, "expected a [time, speed] pair, got " + std::to_string(pair->size()) + " values");
            ok = false;
            continue;
        }
        const auto t = read_physical(d, (*pair)[0], physical::duration);
        const auto v = read_physical(d, (*pair)[1], physical::speed);
        if (!t || !v) {
            ok = false;
            continue;
        }
        if (!points.empty() && *t <= points.back().t) {
            std::ostringstream prev;
            prev << points.back().t;
            d.error((*pair)[0], "profile times must increase strictly (previous point at " + prev.str() + " s)");
            ok = false;
            continue;
        }
        points.push_back({*t, *v});
    }
    if (ok && points.front().t != 0) {
        d.error((*items)[0], "the speed profile must start at 0 s (the lead's speed at the start)");
        ok = false;
    }
    if (ok) p.lead_profile = std::move(points);
}

void read_torque_map(diagnostics& d, const located& at, plant_config& p) {
    const auto items = read_list(d, at, "a list of [engine speed, torque] points, e.g. [[1000 rpm, 200 Nm], ...]");
    if (!items) return;
    std::vector<std::pair<double, double>> map;
    bool ok = true;
    for (const located& item : *items) {
        const auto pair = read_list(d, item, "an [engine speed, torque] pair");
        if (!pair || pair->size() != 2) {
            if (pair) d.error(item, "expected an [engine speed, torque] pair, got " + std::to_string(pair->size()) + " values");
            ok = false;
            continue;
        }
        const auto w = read_physical(d, (*pair)[0], physical::angular_speed);
        const auto q = read_physical(d, (*pair)[1], physical::torque);
        if (!w || !q) {
            ok = false;
            continue;
        }
        if (!map.empty() && *w <= map.back().first) {
            d.error((*pair)[0], "torque-map speeds must increase strictly");
            ok = false;
            continue;
        }
        map.emplace_back(*w, *q);
    }
    if (ok && map.size() < 2) {
        d.error(at, "the torque map needs at least two points");
        ok = false;
    }
    if (ok) p.torque_map = std::move(map);
}

void read_host(diagnostics& d, const located& at, plant_config& p) {
    std::vector<const char*> allowed{"speed", "position", "torque_map"};
    for (const vehicle_param_key& k : vehicle_param_keys()) allowed.push_back(k.name);
    const map_view m(d, at, allowed, "a map of host-vehicle settings, e.g. { speed: 65 km/h, mass: 1500 kg }");
    if (!m.valid()) return;
    if (auto v = m.get("speed"))
        if (auto x = read_physical(d, *v, physical::speed)) p.host_speed = *x;
    if (auto v = m.get("position"))
        if (auto x = read_physical(d, *v, physical::distance, false, true)) p.host_position = *x;
    if (auto v = m.get("torque_map")) read_torque_map(d, *v, p);
    for (const vehicle_param_key& k : vehicle_param_keys())
        if (auto v = m.get(k.name))
            if (auto x = read_physical(d, *v, k.kind, k.positive)) p.vehicle_params[k.name] = *x;
    if (auto it = p.vehicle_params.find("driveline_efficiency"); it != p.vehicle_params.end() && it->second > 1)
        d.error(*m.get("driveline_efficiency"), "an efficiency cannot exceed 100 %");
}

} // namespace

const std::vector<vehicle_param_key>& vehicle_param_keys() {
    static const std::vector<vehicle_param_key> keys{
        {"mass", physical::mass, true},
        {"length", physical::distance, true},
        {"wheel_radius", physical::distance, true},
        {"gear_ratio", physical::dimensionless, true},
        {"driveline_efficiency", physical::fraction, true},
        {"max_engine_speed", physical::angular_speed, true},
        {"max_brake_torque", physical::torque, true},
        {"friction", physical::dimensionless, true},
        {"drag_area", physical::area, false},
        {"air_density", physical::density, false},
        {"rolling_resistance", physical::dimensionless, false},
        {"actuator_lag", physical::duration, false},
        {"wheelbase", physical::distance, true},
        {"track", physical::distance, true},
        {"cog_height", physical::distance, true},
        {"suspension_stiffness", physical::stiffness, true},
        {"suspension_damping", physical::damping, true},
    };
    return keys;
}

plant_signature signature_of(const plant_config&) {
    // vehicle_pair (the only model so far): see plant/README.md.
    return {{"t", "x_host", "v_host", "a_host", "x_lead", "v_lead", "gap", "radar_target", "radar_gap",
             "radar_rel_speed", "driver_set_speed", "driver_time_gap"},
            {"throttle", "brake"}};
}

void read_plant(diagnostics& d, const located& at, plant_config& p) {
    const map_view m(d, at, {"model", "vehicle", "step", "host", "lead", "radar", "driver", "metrics"},
                     "a plant map, e.g. { model: vehicle_pair, step: 1 ms, host: {...}, lead: {...} }");
    if (!m.valid()) return;
    p.present = true;
    p.pos = at.pos;
    if (auto v = m.get("model"))
        if (auto x = read_choice(d, *v, {"vehicle_pair"})) p.model = "vehicle_pair";
    if (auto v = m.get("vehicle"))
        if (auto x = read_choice(d, *v, {"ode", "longitudinal"})) p.vehicle = *x == 0 ? "ode" : "longitudinal";
    if (auto v = m.get("step"))
        if (auto x = read_time_at_least(d, *v, scenario_limits::min_period,
                                        "the shortest period of a scenario (a million activations per simulated second)"))
            p.step = *x;
    if (auto v = m.get("host")) read_host(d, *v, p);
    if (auto v = m.get("lead")) {
        const map_view lm(d, *v, {"position", "profile"}, "a map { position: 130 m, profile: [[0 s, 60 km/h], ...] }");
        if (lm.valid()) {
            if (auto x = lm.get("position"))
                if (auto y = read_physical(d, *x, physical::distance, false, true)) p.lead_position = *y;
            if (auto x = lm.get("profile")) read_profile(d, *x, p);
        }
    }
    if (auto v = m.get("radar")) {
        const map_view rm(d, *v, {"range"}, "a map { range: 100 m }");
        if (rm.valid())
            if (auto x = rm.get("range"))
                if (auto y = read_physical(d, *x, physical::distance, true)) p.radar_range = *y;
    }
    if (auto v = m.get("driver")) {
        const map_view dm(d, *v, {"set_speed", "time_gap"}, "a map { set_speed: 80 km/h, time_gap: 1.5 s }");
        if (dm.valid()) {
            if (auto x = dm.get("set_speed"))
                if (auto y = read_physical(d, *x, physical::speed, true)) p.set_speed = *y;
            if (auto x = dm.get("time_gap"))
                if (auto y = read_physical(d, *x, physical::duration, true)) p.time_gap = *y;
        }
    }
    if (auto v = m.get("metrics")) {
        const map_view mm(d, *v, {"window", "standstill"}, "a map { window: [25 s, 45 s], standstill: 5 m }");
        if (mm.valid()) {
            if (auto x = mm.get("window")) {
                const auto w = read_list(d, *x, "a [from, to] pair of times");
                if (w && w->size() != 2) d.error(*x, "expected a [from, to] pair of times");
                else if (w) {
                    const auto a = read_physical(d, (*w)[0], physical::duration);
                    const auto b = read_physical(d, (*w)[1], physical::duration);
                    if (a && b && *b <= *a) d.error((*w)[1], "the window must end after it starts");
                    else if (a && b) {
                        p.metric_from = *a;
                        p.metric_to = *b;
                    }
                }
            }
            if (auto x = mm.get("standstill"))
                if (auto y = read_physical(d, *x, physical::distance)) p.standstill = *y;
        }
    }
}

} // namespace tte::cosim::detail
