#pragma once
// The ACC in a plain closed loop with the vehicle plant, without SystemC: the controller
// samples the plant every `period`, computes at once, and its commands reach the plant
// `delay` later (a stand-in for the network and platform), held until the next ones
// (zero-order hold). The plant steps at 1 ms with the wrapper's semantics (plant_module.h):
// a sample at k dt sees step k; a command written at time w is used from step
// floor(w / dt) + 1 on. Times are integer microseconds, so the schedule is exact.
#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "cosim/components/acc/lower_controller.h"
#include "cosim/components/acc/upper_controller.h"
#include "plant/vehicle/vehicle_pair.h"

namespace tte::components::test {

struct loop_config {
    std::int64_t period_us = 10000;
    std::int64_t delay_us = 0;
    acc_params acc;
    plant::host_model model = plant::host_model::ode;
    double duration_s = 100;
};

struct loop_trace {
    // One entry per plant step (1 ms), after the step: t = (k + 1) ms.
    std::vector<double> t, v_host, v_lead, gap, desired_gap;
    std::vector<int> target, spacing_mode, braking;
};

inline loop_trace run_loop(const loop_config& c) {
    constexpr std::int64_t dt_us = 1000;
    plant::vehicle_pair car(plant::paper_acc_scenario(c.model));
    upper_controller upper(c.acc);
    lower_controller lower(c.acc);
    struct command {
        std::int64_t at_us;
        double throttle, brake;
    };
    std::deque<command> in_flight;
    loop_trace tr;
    double desired_gap = 0;
    int mode = 0, braking = 0;
    const auto steps = static_cast<std::int64_t>(std::llround(c.duration_s * 1e6 / dt_us));
    for (std::int64_t k = 0; k < steps; ++k) {
        const std::int64_t now = k * dt_us;   // step k done (the initial state for k = 0)
        if (now % c.period_us == 0) {
            upper_inputs ui;
            ui.v_host_mps = car.get(plant::vehicle_pair::v_host);
            ui.target = car.get(plant::vehicle_pair::radar_target) != 0;
            ui.gap_m = car.get(plant::vehicle_pair::radar_gap);
            ui.rel_speed_mps = car.get(plant::vehicle_pair::radar_rel_speed);
            ui.set_speed_mps = c.acc.set_speed_mps;
            ui.time_gap_s = c.acc.time_gap_s;
            const upper_outputs uo = upper.step(ui);
            const lower_outputs lo =
                lower.step({uo.a_des_mps2, ui.v_host_mps, car.get(plant::vehicle_pair::a_host)});
            in_flight.push_back({now + c.delay_us, lo.throttle, lo.brake});
            desired_gap = uo.desired_gap_m;
            mode = uo.mode == acc_mode::spacing;
            braking = lo.active == pedal::brake;
        }
        // Writes up to the end of this step's interval reach step k + 1.
        while (!in_flight.empty() && in_flight.front().at_us / dt_us <= k) {
            car.set(plant::vehicle_pair::throttle, in_flight.front().throttle);
            car.set(plant::vehicle_pair::brake, in_flight.front().brake);
            in_flight.pop_front();
        }
        car.step(dt_us * 1e-6);
        tr.t.push_back(car.get(plant::vehicle_pair::t));
        tr.v_host.push_back(car.get(plant::vehicle_pair::v_host));
        tr.v_lead.push_back(car.get(plant::vehicle_pair::v_lead));
        tr.gap.push_back(car.get(plant::vehicle_pair::gap));
        tr.desired_gap.push_back(desired_gap);
        tr.target.push_back(static_cast<int>(car.get(plant::vehicle_pair::radar_target)));
        tr.spacing_mode.push_back(mode);
        tr.braking.push_back(braking);
    }
    return tr;
}

// Index of the trace entry at time t (entries are 1 ms apart, the first at 1 ms).
inline std::size_t at(double t_s) { return static_cast<std::size_t>(std::llround(t_s * 1000)) - 1; }

// Half peak-to-peak, km/h, over [from, to] of v_host minus its centred moving average
// over `window` seconds: the oscillation about the slow trend (paper Fig. 11/12/14).
inline double oscillation_kmh(const loop_trace& tr, double from_s, double to_s, double window_s = 2) {
    const std::size_t half = static_cast<std::size_t>(std::llround(window_s * 1000 / 2));
    std::vector<double> prefix(tr.v_host.size() + 1, 0);
    for (std::size_t i = 0; i < tr.v_host.size(); ++i) prefix[i + 1] = prefix[i] + tr.v_host[i];
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = at(from_s); i <= at(to_s); ++i) {
        const double mean = (prefix[i + half + 1] - prefix[i - half]) / static_cast<double>(2 * half + 1);
        const double d = tr.v_host[i] - mean;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return (hi - lo) / 2 * 3.6;
}

} // namespace tte::components::test
