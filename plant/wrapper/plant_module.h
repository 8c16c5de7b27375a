#pragma once
// The physical layer in the SystemC kernel (paper §3.3, Fig. 4): a module that owns the
// fixed-step schedule of a plant and shows its variables to sensors and actuators as
// rtos::plant_variables.
//
// Time semantics (deterministic whatever the order of processes within a delta cycle):
// - step k advances the plant from (k-1) dt to k dt and is executed at simulation time k dt;
// - get(h) at time t first executes every step with execution time <= t, then returns the
//   value after the last completed step: a read at exactly k dt sees step k, a read between
//   k dt and (k+1) dt sees step k too;
// - set(h, v) at time t first catches up the same way, then stores v, so it is used from
//   the next step on: a write at exactly k dt affects step k+1 (not step k), as does a
//   write anywhere in (k dt, (k+1) dt);
// - a periodic SC_METHOD (every `sweep`, default 10 steps) catches up too, so the plant
//   advances when nobody reads; finish() catches up to sc_time_stamp() (end of a run, or
//   before looking at the plant after an interrupted one).
// Stepping lazily is exact: a plant's state depends only on its inputs and the step count,
// and every way to observe it (get, set, the observer) catches up first.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include <systemc>

#include "plant/core/plant.h"
#include "rtos/io/plant_variables.h"
#include "ttethernet/core/time.h"

namespace tte::plant {

struct plant_module_params {
    ps_t step = ps_per_ms;          // fixed step of the plant, > 0
    ps_t sweep = 10 * ps_per_ms;    // catch-up period of the SC_METHOD, a multiple of step
};

class plant_module : public sc_core::sc_module, public rtos::plant_variables {
  public:
    SC_HAS_PROCESS(plant_module);
    // Called after every step with the plant's time (k dt, s) and the plant, e.g. to record
    // a CSV line. Runs inside get/set/the sweep, so it must not call back into this module.
    using step_observer = std::function<void(double t_s, const plant& p)>;

    // Bad params are an SC_REPORT_ERROR ("ttesim/plant/module").
    plant_module(sc_core::sc_module_name name, plant& p, const plant_module_params& params = {});

    std::optional<handle> find(std::string_view name) const override;
    // Logically const: catching up executes steps that are already due.
    double get(handle h) const override;
    // A bad handle or value (an output, NaN) is an SC_REPORT_ERROR naming the variable.
    void set(handle h, double value) override;

    void set_observer(step_observer observer) { observer_ = std::move(observer); }
    // Executes every step due at sc_time_stamp().
    void finish();

    std::uint64_t steps_done() const { return done_; }
    ps_t step_period() const { return params_.step; }
    const plant& model() const { return plant_; }

    // Error text if a sensing or actuation period is shorter than the plant step (paper
    // §3.3: two samples within one step would read the same values, two writes within one
    // step would have only the last one take effect); empty if it is fine.
    static std::string check_period(ps_t period, ps_t step);

  private:
    void catch_up() const;
    void sweep();

    plant& plant_;
    plant_module_params params_;
    double step_s_;
    mutable std::uint64_t done_ = 0;
    step_observer observer_;
};

} // namespace tte::plant
