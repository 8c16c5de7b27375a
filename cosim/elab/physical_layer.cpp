#include "cosim/elab/physical_layer.h"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "cosim/elab/nodes.h"
#include "cosim/elab/signal_metrics.h"

namespace tte::cosim {
namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double rpm_per_radps = 60.0 / (2.0 * pi);

} // namespace

plant::vehicle_pair_params vehicle_pair_params_of(const plant_config& c) {
    plant::vehicle_pair_params p;
    p.model = c.vehicle == "longitudinal" ? plant::host_model::longitudinal : plant::host_model::ode;
    plant::vehicle_params& v = p.host;
    // Scenario keys (cosim/scenario/plant_reader.cpp) -> fields; values are SI already.
    const std::pair<const char*, double*> fields[] = {
        {"mass", &v.mass_kg},
        {"length", &v.length_m},
        {"wheel_radius", &v.wheel_radius_m},
        {"gear_ratio", &v.gear_ratio},
        {"driveline_efficiency", &v.driveline_efficiency},
        {"max_brake_torque", &v.max_brake_torque_nm},
        {"friction", &v.tyre_road_mu},
        {"drag_area", &v.drag_area_m2},
        {"air_density", &v.air_density_kgpm3},
        {"rolling_resistance", &v.rolling_coefficient},
        {"actuator_lag", &v.actuator_time_constant_s},
        {"wheelbase", &v.wheelbase_m},
        {"track", &v.track_m},
        {"cog_height", &v.cog_height_m},
        {"suspension_stiffness", &v.suspension_stiffness_npm},
        {"suspension_damping", &v.suspension_damping_nspm},
    };
    for (const auto& [key, field] : fields)
        if (auto it = c.vehicle_params.find(key); it != c.vehicle_params.end()) *field = it->second;
    if (auto it = c.vehicle_params.find("max_engine_speed"); it != c.vehicle_params.end())
        v.max_engine_rpm = it->second * rpm_per_radps;
    if (!c.torque_map.empty()) {
        v.torque_map.clear();
        for (const auto& [w, q] : c.torque_map) v.torque_map.push_back({w * rpm_per_radps, q});
    }
    p.host_x0_m = c.host_position;
    p.host_v0_mps = c.host_speed;
    p.lead_x0_m = c.lead_position;
    p.lead_length_m = v.length_m;
    p.lead_speeds.clear();
    for (const speed_point& s : c.lead_profile) p.lead_speeds.push_back({s.t, s.v});
    p.radar.range_m = c.radar_range;
    return p;
}

physical_layer::physical_layer(const plant_config& c) : config_(c) {
    model_ = std::make_unique<plant::vehicle_pair>(vehicle_pair_params_of(c));
    plant::plant_module_params mp;
    mp.step = c.step;
    mp.sweep = c.step;   // every step on time: recorded node signals are sampled at k * step
    module_ = std::make_unique<plant::plant_module>("plant", *model_, mp);
    driver_base_ = static_cast<handle>(model_->variables().size());
    module_->set_observer([this](double t, const plant::plant& p) { on_step(t, p); });
}

physical_layer::~physical_layer() = default;

std::optional<rtos::plant_variables::handle> physical_layer::find(std::string_view name) const {
    if (name == "driver_set_speed") return driver_base_;
    if (name == "driver_time_gap") return driver_base_ + 1;
    return module_->find(name);
}

double physical_layer::get(handle h) const {
    if (h == driver_base_) return config_.set_speed;
    if (h == driver_base_ + 1) return config_.time_gap;
    return module_->get(h);
}

void physical_layer::set(handle h, double value) {
    if (h >= driver_base_) throw std::invalid_argument("the driver's settings are not plant inputs");
    module_->set(h, value);
}

double physical_layer::step_seconds() const { return static_cast<double>(config_.step) / ps_per_s; }

void physical_layer::record(const std::vector<std::string>& signals, node_set& nodes, std::ostream* csv) {
    names_.clear();
    sources_.clear();
    for (const std::string& s : signals) {
        const std::size_t dot = s.find('.');
        const std::string owner = s.substr(0, dot), var = s.substr(dot + 1);
        source src;
        if (owner == "plant") {
            const auto h = model_->find(var);
            if (!h) throw std::invalid_argument("traces.signals: the plant has no variable '" + var + "'");
            src.index = *h;
        } else {
            rtos::rtos* pe = nodes.find(owner);
            if (!pe) throw std::invalid_argument("traces.signals: no node '" + owner + "'");
            const auto id = pe->memory().find(var);
            if (!id)
                throw std::invalid_argument("traces.signals: node '" + owner + "' has no signal '" + var +
                                            "' (no task, sensor or message writes it)");
            src.memory = &pe->memory();
            src.index = *id;
        }
        names_.push_back(s);
        sources_.push_back(src);
    }
    series_.assign(names_.size(), {});
    csv_ = csv;
    if (csv_) {
        *csv_ << "time_s";
        for (const std::string& n : names_) *csv_ << "," << n;
        *csv_ << "\n";
        *csv_ << std::setprecision(9);
    }
}

void physical_layer::on_step(double t, const plant::plant& p) {
    v_host_.push_back(p.get(plant::vehicle_pair::v_host));
    gap_.push_back(p.get(plant::vehicle_pair::gap));
    for (std::size_t i = 0; i < sources_.size(); ++i) {
        const source& s = sources_[i];
        series_[i].push_back(s.memory ? s.memory->get(static_cast<rtos::var_id>(s.index)) : p.get(s.index));
    }
    if (csv_) {
        *csv_ << std::fixed << std::setprecision(3) << t << std::defaultfloat << std::setprecision(9);
        for (std::size_t i = 0; i < sources_.size(); ++i) *csv_ << "," << series_[i].back();
        *csv_ << "\n";
    }
}

physical_layer::metrics physical_layer::compute_metrics() const {
    metrics m;
    m.steps = v_host_.size();
    if (v_host_.empty()) return m;
    const double dt = step_seconds();
    m.oscillation_kmh = 3.6 * oscillation_amplitude(v_host_, dt, config_.metric_from, config_.metric_to);
    m.min_gap_m = gap_.front();
    m.max_v_host_kmh = 0;
    for (std::size_t i = 0; i < v_host_.size(); ++i) {
        m.min_gap_m = std::min(m.min_gap_m, gap_[i]);
        m.max_v_host_kmh = std::max(m.max_v_host_kmh, 3.6 * v_host_[i]);
    }
    m.collision = m.min_gap_m <= 0;
    m.final_v_host_kmh = 3.6 * v_host_.back();
    m.final_gap_error_m = gap_.back() - (config_.standstill + config_.time_gap * v_host_.back());
    return m;
}

} // namespace tte::cosim
