#pragma once
// The physical layer of a scenario (issue 5): the plant model of `plant:` (plant/), its
// fixed-step SystemC wrapper, and the driver's settings, all shown to sensors and actuators
// as one rtos::plant_variables. Records the signals of `traces.signals` at every plant step
// and computes the control-performance figures of the run summary.
#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cosim/scenario/scenario.h"
#include "plant/vehicle/vehicle_pair.h"
#include "plant/wrapper/plant_module.h"
#include "rtos/io/plant_variables.h"
#include "rtos/kernel/shared_memory.h"

namespace tte::cosim {

class node_set;

// Builds the plant parameters of a scenario (plant: section, defaults filled in).
plant::vehicle_pair_params vehicle_pair_params_of(const plant_config& c);

class physical_layer final : public rtos::plant_variables {
  public:
    // Throws std::invalid_argument naming the problem when the model rejects its parameters.
    explicit physical_layer(const plant_config& c);
    ~physical_layer() override;

    // rtos::plant_variables: the model's variables, then driver_set_speed and driver_time_gap.
    std::optional<handle> find(std::string_view name) const override;
    double get(handle h) const override;
    void set(handle h, double value) override;

    // Record `signals` ("plant.<var>" or "<node>.<var>") at every step into `csv` (may be
    // null: kept in memory only for the metrics). Call before the simulation starts.
    void record(const std::vector<std::string>& signals, node_set& nodes, std::ostream* csv);
    // Executes the steps still due at the current time (end of the run).
    void finish() { module_->finish(); }

    struct metrics {
        double oscillation_kmh = 0;    // half p2p of v_host - 2 s centred average in the window
        double final_gap_error_m = 0;  // gap - (standstill + time_gap * v_host) at the end
        double min_gap_m = 0;
        double max_v_host_kmh = 0;
        double final_v_host_kmh = 0;
        bool collision = false;
        std::uint64_t steps = 0;
    };
    metrics compute_metrics() const;
    const plant_config& config() const { return config_; }
    const plant::vehicle_pair& model() const { return *model_; }
    // Sampled series (one value per completed step) of the recorded signals, by name.
    const std::vector<std::string>& signal_names() const { return names_; }
    const std::vector<std::vector<double>>& series() const { return series_; }
    const std::vector<double>& v_host() const { return v_host_; }
    const std::vector<double>& gap() const { return gap_; }
    double step_seconds() const;

  private:
    void on_step(double t, const plant::plant& p);

    plant_config config_;
    std::unique_ptr<plant::vehicle_pair> model_;
    std::unique_ptr<plant::plant_module> module_;
    handle driver_base_ = 0;   // first handle past the model's variables

    struct source {
        const rtos::shared_memory* memory = nullptr;   // null: a plant variable
        std::size_t index = 0;                          // plant variable or var_id
    };
    std::vector<std::string> names_;
    std::vector<source> sources_;
    std::vector<std::vector<double>> series_;
    std::vector<double> v_host_, gap_;
    std::ostream* csv_ = nullptr;
};

} // namespace tte::cosim
