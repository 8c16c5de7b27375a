// The ACC software of paper Figs. 8/9 as catalogue components: the instrument cluster's
// sensing and display tasks, the upper- and lower-level controllers, and both levels in one
// (`acc.ideal`, for the reference run without platform or network delay).
#include <algorithm>

#include "cosim/components/acc/lower_controller.h"
#include "cosim/components/acc/upper_controller.h"
#include "cosim/components/builtin.h"

namespace tte::components {
namespace {

using cosim::physical;

// Scenario parameters of the upper level (defaults: acc_params).
std::vector<param_spec> upper_params() {
    const acc_params d;
    return {
        {"speed_gain", physical::dimensionless, d.speed_gain, "speed control: a = speed_gain (v_set - v), 1/s"},
        {"gap_gain", physical::dimensionless, d.gap_gain, "spacing control: gain on the gap error, 1/s^2"},
        {"range_rate_gain", physical::dimensionless, d.range_rate_gain, "spacing control: gain on v_lead - v_host, 1/s"},
        {"standstill", physical::distance, d.standstill_gap_m, "desired gap = standstill + time_gap v_host"},
        {"max_accel", physical::acceleration, d.max_accel_mps2, "upper acceleration limit"},
        {"min_accel", physical::acceleration, d.min_accel_mps2, "lower acceleration limit (negative)"},
    };
}
// Scenario parameters of the lower level.
std::vector<param_spec> lower_params() {
    const acc_params d;
    return {
        {"mass", physical::mass, d.vehicle.mass_kg, "nominal vehicle mass"},
        {"wheel_radius", physical::distance, d.vehicle.wheel_radius_m, "nominal wheel radius"},
        {"gear_ratio", physical::dimensionless, d.vehicle.gear_ratio, "nominal engine-to-wheel ratio"},
        {"driveline_efficiency", physical::fraction, d.vehicle.driveline_efficiency, "nominal driveline efficiency"},
        {"brake_gain", physical::dimensionless, d.brake_gain_per_n, "brake command per newton wanted at the road"},
        {"hysteresis", physical::acceleration, d.hysteresis_mps2, "throttle/brake switching band"},
        {"accel_feedback_gain", physical::dimensionless, d.accel_feedback_gain, "correction on measured accel"},
    };
}

acc_params to_params(const param_values& v) {
    acc_params p;
    auto get = [&v](const char* k, double& field) {
        if (auto it = v.find(k); it != v.end()) field = it->second;
    };
    get("speed_gain", p.speed_gain);
    get("gap_gain", p.gap_gain);
    get("range_rate_gain", p.range_rate_gain);
    get("standstill", p.standstill_gap_m);
    get("max_accel", p.max_accel_mps2);
    get("min_accel", p.min_accel_mps2);
    get("mass", p.vehicle.mass_kg);
    get("wheel_radius", p.vehicle.wheel_radius_m);
    get("gear_ratio", p.vehicle.gear_ratio);
    get("driveline_efficiency", p.vehicle.driveline_efficiency);
    get("brake_gain", p.brake_gain_per_n);
    get("hysteresis", p.hysteresis_mps2);
    get("accel_feedback_gain", p.accel_feedback_gain);
    return p;
}

std::vector<std::string> check_params(const param_values& v) { return to_params(v).check(); }

// inputs: v_host radar_target radar_gap radar_rel_speed set_speed time_gap; outputs: a_des mode
class upper final : public component {
  public:
    explicit upper(const param_values& v) : c_(to_params(v)) {}
    void step(const double* in, double* out) override {
        upper_inputs u;
        u.v_host_mps = in[0];
        u.target = in[1] > 0.5;
        u.gap_m = in[2];
        u.rel_speed_mps = in[3];
        u.set_speed_mps = in[4];
        u.time_gap_s = in[5] > 0 ? in[5] : 1.5;   // before the first driver message: the default
        const upper_outputs o = c_.step(u);
        out[0] = o.a_des_mps2;
        out[1] = o.mode == acc_mode::spacing ? 1 : 0;
    }

  private:
    upper_controller c_;
};

// inputs: a_des v_host a_host (measured; used when accel_feedback_gain > 0);
// outputs: throttle_cmd brake_cmd
class lower final : public component {
  public:
    explicit lower(const param_values& v) : c_(to_params(v)) {}
    void step(const double* in, double* out) override {
        const lower_outputs o = c_.step({in[0], in[1], in[2]});
        out[0] = o.throttle;
        out[1] = o.brake;
    }

  private:
    lower_controller c_;
};

// inputs: v_host radar_target radar_gap radar_rel_speed driver_set_speed driver_time_gap a_host;
// outputs: throttle_cmd brake_cmd a_des mode
class ideal final : public component {
  public:
    explicit ideal(const param_values& v) : up_(v), low_(v) {}
    void step(const double* in, double* out) override {
        double a[2];
        up_.step(in, a);
        const double l[3] = {a[0], in[0], in[6]};
        low_.step(l, out);
        out[2] = a[0];
        out[3] = a[1];
    }

  private:
    upper up_;
    lower low_;
};

// The instrument cluster's input side: the driver's settings, kept within what the ACC accepts.
// inputs: driver_set_speed driver_time_gap; outputs: set_speed time_gap
class cluster_sens final : public component {
  public:
    explicit cluster_sens(const param_values& v)
        : vmin_(v.at("min_set_speed")), vmax_(v.at("max_set_speed")), gmin_(v.at("min_time_gap")),
          gmax_(v.at("max_time_gap")) {}
    void step(const double* in, double* out) override {
        out[0] = std::clamp(in[0], vmin_, vmax_);
        out[1] = std::clamp(in[1], gmin_, gmax_);
    }

  private:
    double vmin_, vmax_, gmin_, gmax_;
};

// The instrument cluster's display: speed in km/h, the ACC mode and the active pedal.
// inputs: v_host mode throttle_cmd brake_cmd; outputs: display_speed display_mode display_pedal
class cluster_act final : public component {
  public:
    void step(const double* in, double* out) override {
        out[0] = 3.6 * in[0];
        out[1] = in[1];
        out[2] = in[3] > 0 ? -1 : (in[2] > 0 ? 1 : 0);   // -1 brake, 1 throttle, 0 coasting
    }
};

} // namespace

std::vector<component_spec> acc_components() {
    std::vector<component_spec> v;
    v.push_back({"acc.upper",
                 "ACC upper level: desired acceleration from speed or constant time-gap spacing control",
                 upper_params(),
                 {"v_host", "radar_target", "radar_gap", "radar_rel_speed", "set_speed", "time_gap"},
                 {"a_des", "mode"},
                 check_params,
                 [](const param_values& p) { return std::make_unique<upper>(p); }});
    v.push_back({"acc.lower", "ACC lower level: throttle or brake from the inverse vehicle model, with hysteresis",
                 lower_params(),
                 {"a_des", "v_host", "a_host"},
                 {"throttle_cmd", "brake_cmd"},
                 check_params,
                 [](const param_values& p) { return std::make_unique<lower>(p); }});
    std::vector<param_spec> both = upper_params();
    for (auto& p : lower_params()) both.push_back(std::move(p));
    v.push_back({"acc.ideal", "both ACC levels in one task, on the driver's settings directly", both,
                 {"v_host", "radar_target", "radar_gap", "radar_rel_speed", "driver_set_speed", "driver_time_gap",
                  "a_host"},
                 {"throttle_cmd", "brake_cmd", "a_des", "mode"},
                 check_params,
                 [](const param_values& p) { return std::make_unique<ideal>(p); }});
    v.push_back({"acc.cluster_sens", "instrument cluster input: the driver's set speed and time gap, within limits",
                 {{"min_set_speed", physical::speed, 30 / 3.6, "lowest set speed accepted"},
                  {"max_set_speed", physical::speed, 180 / 3.6, "highest set speed accepted"},
                  {"min_time_gap", physical::duration, 0.8, "shortest time gap (ISO 15622)"},
                  {"max_time_gap", physical::duration, 2.5, "longest time gap"}},
                 {"driver_set_speed", "driver_time_gap"},
                 {"set_speed", "time_gap"},
                 [](const param_values& p) {
                     std::vector<std::string> e;
                     if (p.at("min_set_speed") > p.at("max_set_speed")) e.push_back("min_set_speed exceeds max_set_speed");
                     if (p.at("min_time_gap") <= 0 || p.at("min_time_gap") > p.at("max_time_gap"))
                         e.push_back("need 0 < min_time_gap <= max_time_gap");
                     return e;
                 },
                 [](const param_values& p) { return std::make_unique<cluster_sens>(p); }});
    v.push_back({"acc.cluster_act", "instrument cluster display: speed in km/h, ACC mode, active pedal", {},
                 {"v_host", "mode", "throttle_cmd", "brake_cmd"},
                 {"display_speed", "display_mode", "display_pedal"},
                 nullptr,
                 [](const param_values&) { return std::make_unique<cluster_act>(); }});
    return v;
}

} // namespace tte::components
