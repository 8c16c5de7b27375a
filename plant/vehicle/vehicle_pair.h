#pragma once
// The ACC plant of paper §5.2: the host car (ode_vehicle or longitudinal_model) following
// a lead car that drives a speed profile, with the host's forward radar.
//
// Variables (index = the enum below; units SI):
//   inputs   throttle [0,1], brake [0,1]      values outside are clamped, NaN rejected
//   outputs  t s, x_host m, v_host m/s, a_host m/s^2 (mean over the last step),
//            x_lead m, v_lead m/s, gap m (lead rear bumper - host front bumper),
//            radar_target 1/0, radar_gap m, radar_rel_speed m/s (v_lead - v_host);
//            radar_gap and radar_rel_speed are 0 when radar_target is 0.
// Positions are the cars' centres: gap = x_lead - x_host - (host length + lead length) / 2.
#include <memory>
#include <string>
#include <vector>

#include "plant/core/plant.h"
#include "plant/vehicle/host_vehicle.h"
#include "plant/vehicle/lead_profile.h"
#include "plant/vehicle/ode_vehicle.h"
#include "plant/vehicle/radar.h"
#include "plant/vehicle/vehicle_params.h"

namespace tte::plant {

enum class host_model { ode, longitudinal };
const char* to_string(host_model m);

struct vehicle_pair_params {
    host_model model = host_model::ode;
    vehicle_params host;
    ode_options ode;
    double host_x0_m = 0;
    double host_v0_mps = 65 / 3.6;
    std::vector<speed_breakpoint> lead_speeds = {{0, 60 / 3.6}};
    double lead_x0_m = 130;
    double lead_length_m = 4.5;
    radar_params radar;

    // Every bad value (host parameters, initial state, lead profile, radar), one message each.
    std::vector<std::string> check() const;
};

// Paper §5.2: lead at 130 m and 60 km/h, host at 0 m and 65 km/h, radar 100 m; the lead
// holds 60 km/h until 45 s, speeds up to 90 km/h by 55 s, holds, slows to 50 km/h from
// 75 s to 85 s and holds.
vehicle_pair_params paper_acc_scenario(host_model model = host_model::ode);

class vehicle_pair : public plant {
  public:
    enum index : std::size_t {
        throttle, brake, t, x_host, v_host, a_host, x_lead, v_lead, gap,
        radar_target, radar_gap, radar_rel_speed, count
    };

    // Throws std::invalid_argument listing every problem of p.check().
    explicit vehicle_pair(const vehicle_pair_params& p);

    const std::vector<plant_variable>& variables() const override;
    double get(std::size_t i) const override;
    // throttle and brake are clamped to [0, 1].
    void set(std::size_t i, double value) override;
    void step(double dt_s) override;

    const host_vehicle& host() const { return *host_; }
    const lead_profile& lead() const { return lead_; }

  private:
    void update_outputs();

    vehicle_pair_params p_;
    std::unique_ptr<host_vehicle> host_;
    lead_profile lead_;
    double values_[count] = {};
};

} // namespace tte::plant
