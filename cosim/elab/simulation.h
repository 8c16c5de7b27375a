#pragma once
// One run of a scenario: elaborate the network, attach the requested observers, advance
// the kernel in slices (progress line, clean stop on request), then close every trace and
// write the reports. Used by `ttesim run` and by end-to-end tests.
#include <cstdint>
#include <fstream>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "cosim/elab/network_top.h"
#include "cosim/scenario/scenario.h"
#include "rtos/trace/task_trace_csv.h"
#include "rtos/trace/task_trace_vcd.h"
#include "rtos/trace/timing_diagram.h"
#include "traces/drop_log.h"
#include "traces/latency_stats.h"
#include "traces/pcap_writer.h"
#include "traces/sync_trace.h"

namespace tte::cosim {

struct run_options {
    std::string out_dir;     // empty: write no files
    bool progress = false;   // progress line on stderr while running
    // false: attach nothing but the scenario's pcap captures — no latency statistics, drop
    // log, synchronisation trace and monitor, task trace or reports — so that a benchmark
    // measures the model alone (frame-hops and activations are counted regardless).
    bool reports = true;
    // The network calendar may serve events no SystemC process can observe ahead of the
    // kernel (ttethernet/core/calendar.h); false: every event at the kernel's time. The
    // outputs are the same either way (tests/e2e/determinism_test.cpp).
    bool run_ahead = true;
};

struct run_report {
    ps_t simulated = 0;           // simulated time reached
    bool interrupted = false;     // stopped early by request_stop()
    double wall_seconds = 0;
    double cpu_seconds = 0;
    std::uint64_t activations = 0;   // process activations of the network model
    std::uint64_t delta_cycles = 0;  // kernel delta cycles
    std::uint64_t calendar_events = 0;   // network calendar entries served (ttethernet/core/calendar.h)
    std::uint64_t events_ahead = 0;      // of those, served ahead of the kernel
    std::uint64_t frame_hops = 0;    // frame transmissions (one frame over one link)
};

class simulation {
  public:
    // Elaborates; throws std::runtime_error when an output file cannot be created.
    simulation(const scenario& s, const run_options& options);
    ~simulation();

    run_report run(std::ostream& log);
    void print_summary(const run_report& r, std::ostream& out) const;

    network_top& top() { return *top_; }
    const traces::latency_stats* stats() const { return stats_.get(); }
    const traces::sync_trace* sync() const { return sync_trace_.get(); }

    // Async-signal-safe: asks a running simulation to stop at the end of its current slice.
    static void request_stop();

  private:
    void write_reports(const run_report& r) const;
    void write_plant_outputs(const run_report& r) const;

    const scenario& scenario_;
    run_options options_;
    std::unique_ptr<network_top> top_;
    std::unique_ptr<traces::latency_stats> stats_;
    std::vector<std::unique_ptr<traces::pcap_capture>> pcaps_;
    std::unique_ptr<traces::drop_log> drops_;
    std::unique_ptr<traces::sync_trace> sync_trace_;
    std::unique_ptr<sc_core::sc_module> sync_monitor_;
    std::ofstream tasks_file_;                          // tasks.csv (nodes with --out)
    std::unique_ptr<rtos::task_trace_csv> tasks_csv_;
    sc_core::sc_trace_file* vcd_ = nullptr;             // tasks.vcd
    std::vector<std::unique_ptr<rtos::task_trace_vcd>> vcd_tracers_;
    std::unique_ptr<rtos::timing_diagram> timing_;      // timing.svg
    std::ofstream signals_file_;                        // signals.csv (plant scenarios)
};

} // namespace tte::cosim
