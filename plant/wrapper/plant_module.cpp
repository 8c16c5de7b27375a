#include "plant/wrapper/plant_module.h"

#include <stdexcept>

namespace tte::plant {

namespace {
constexpr const char* msg_type = "ttesim/plant/module";
}

plant_module::plant_module(sc_core::sc_module_name name, plant& p, const plant_module_params& params)
    : sc_core::sc_module(name), plant_(p), params_(params), step_s_(static_cast<double>(params.step) * 1e-12) {
    if (params_.step <= 0) {
        SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": step must be > 0").c_str());
        params_.step = ps_per_ms;
        step_s_ = 1e-3;
    }
    if (params_.sweep <= 0 || params_.sweep % params_.step != 0) {
        SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": sweep must be a positive multiple of step").c_str());
        params_.sweep = params_.step;
    }
    SC_METHOD(sweep);   // runs at initialisation, then every sweep (next_trigger)
}

void plant_module::sweep() {
    catch_up();
    next_trigger(to_sc(params_.sweep));
}

void plant_module::catch_up() const {
    const std::uint64_t due = static_cast<std::uint64_t>(now_ps() / params_.step);
    while (done_ < due) {
        plant_.step(step_s_);
        ++done_;
        if (observer_) observer_(static_cast<double>(done_ * static_cast<std::uint64_t>(params_.step)) * 1e-12, plant_);
    }
}

void plant_module::finish() { catch_up(); }

std::optional<rtos::plant_variables::handle> plant_module::find(std::string_view name) const {
    const auto i = plant_.find(name);
    if (!i) return std::nullopt;
    return static_cast<handle>(*i);
}

double plant_module::get(handle h) const {
    catch_up();
    if (h >= plant_.variables().size()) {
        SC_REPORT_ERROR(msg_type, (std::string(name()) + ": no variable with handle " + std::to_string(h)).c_str());
        return 0;
    }
    return plant_.get(h);
}

void plant_module::set(handle h, double value) {
    catch_up();
    try {
        plant_.set(h, value);
    } catch (const std::invalid_argument& e) {
        SC_REPORT_ERROR(msg_type, (std::string(name()) + ": " + e.what()).c_str());
    }
}

std::string plant_module::check_period(ps_t period, ps_t step) {
    if (step <= 0) return "plant step must be > 0";
    if (period < step)
        return "period " + std::to_string(period) + " ps is shorter than the plant step " + std::to_string(step) +
               " ps: two accesses within one step would see the same plant state";
    return {};
}

} // namespace tte::plant
