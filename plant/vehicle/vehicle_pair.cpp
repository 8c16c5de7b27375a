#include "plant/vehicle/vehicle_pair.h"

#include <algorithm>
#include <cmath>

#include "plant/vehicle/longitudinal_model.h"

namespace tte::plant {

const char* to_string(host_model m) { return m == host_model::ode ? "ode" : "longitudinal"; }

std::vector<std::string> vehicle_pair_params::check() const {
    std::vector<std::string> out;
    for (const auto& s : host.check()) out.push_back("host." + s);
    if (!std::isfinite(host_x0_m)) out.push_back("host_x0_m must be finite");
    if (!(std::isfinite(host_v0_mps) && host_v0_mps >= 0)) out.push_back("host_v0_mps must be >= 0");
    for (const auto& s : lead_profile::check(lead_speeds)) out.push_back(s);
    if (!std::isfinite(lead_x0_m)) out.push_back("lead_x0_m must be finite");
    if (!(std::isfinite(lead_length_m) && lead_length_m > 0)) out.push_back("lead_length_m must be > 0");
    if (!(std::isfinite(radar.range_m) && radar.range_m > 0)) out.push_back("radar.range_m must be > 0");
    if (model == host_model::ode) {
        if (ode.iterations < 1) out.push_back("ode.iterations must be >= 1");
        if (ode.substeps < 1) out.push_back("ode.substeps must be >= 1");
        if (!(ode.over_relaxation > 0 && ode.over_relaxation < 2)) out.push_back("ode.over_relaxation must be in (0, 2)");
    }
    if (out.empty() && lead_x0_m - host_x0_m - 0.5 * (host.length_m + lead_length_m) < 0)
        out.push_back("the cars overlap at the start (lead_x0_m too close to host_x0_m)");
    return out;
}

vehicle_pair_params paper_acc_scenario(host_model model) {
    vehicle_pair_params p;
    p.model = model;
    p.host_x0_m = 0;
    p.host_v0_mps = 65 / 3.6;
    p.lead_x0_m = 130;
    p.lead_speeds = {{0, 60 / 3.6}, {45, 60 / 3.6}, {55, 90 / 3.6}, {75, 90 / 3.6}, {85, 50 / 3.6}};
    p.radar.range_m = 100;
    return p;
}

namespace {
std::unique_ptr<host_vehicle> make_host(const vehicle_pair_params& p) {
    require_valid(p.check(), "vehicle_pair");
    if (p.model == host_model::ode) return std::make_unique<ode_vehicle>(p.host, p.host_x0_m, p.host_v0_mps, p.ode);
    return std::make_unique<longitudinal_model>(p.host, p.host_x0_m, p.host_v0_mps);
}
} // namespace

vehicle_pair::vehicle_pair(const vehicle_pair_params& p)
    : p_(p), host_(make_host(p)), lead_(p.lead_speeds, p.lead_x0_m) {
    update_outputs();
}

const std::vector<plant_variable>& vehicle_pair::variables() const {
    static const std::vector<plant_variable> vars = {
        {"throttle", "1", true},     {"brake", "1", true},        {"t", "s", false},
        {"x_host", "m", false},      {"v_host", "m/s", false},    {"a_host", "m/s^2", false},
        {"x_lead", "m", false},      {"v_lead", "m/s", false},    {"gap", "m", false},
        {"radar_target", "1", false}, {"radar_gap", "m", false},  {"radar_rel_speed", "m/s", false},
    };
    return vars;
}

double vehicle_pair::get(std::size_t i) const {
    if (i >= count) throw std::invalid_argument("vehicle_pair: no variable with index " + std::to_string(i));
    return values_[i];
}

void vehicle_pair::set(std::size_t i, double value) {
    check_input(i, value);
    values_[i] = std::clamp(value, 0.0, 1.0);
    host_->set_commands(values_[throttle], values_[brake]);
}

void vehicle_pair::step(double dt) {
    host_->step(dt);
    advance_time(dt);
    update_outputs();
}

void vehicle_pair::update_outputs() {
    const double now = time();
    values_[t] = now;
    values_[x_host] = host_->position();
    values_[v_host] = host_->speed();
    values_[a_host] = host_->acceleration();
    values_[x_lead] = lead_.position(now);
    values_[v_lead] = lead_.speed(now);
    values_[gap] = values_[x_lead] - values_[x_host] - 0.5 * (p_.host.length_m + p_.lead_length_m);
    const radar_reading r = measure(p_.radar, values_[gap], values_[v_lead], values_[v_host]);
    values_[radar_target] = r.target ? 1 : 0;
    values_[radar_gap] = r.gap_m;
    values_[radar_rel_speed] = r.rel_speed_mps;
}

} // namespace tte::plant
