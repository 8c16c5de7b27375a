#include "cosim/elab/simulation.h"

#include "cosim/elab/sync_monitor.h"

#include <csignal>
#include <ctime>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace tte::cosim {
namespace {

volatile std::sig_atomic_t stop_requested = 0;

double cpu_now() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string seconds(ps_t t) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(3) << static_cast<double>(t) / ps_per_s << " s";
    return o.str();
}

} // namespace

void simulation::request_stop() { stop_requested = 1; }

simulation::simulation(const scenario& s, const run_options& options) : scenario_(s), options_(options) {
    top_ = std::make_unique<network_top>("net", s);
    if (s.traces.stats && options_.reports) {
        stats_ = std::make_unique<traces::latency_stats>(top_->names());
        top_->attach(stats_.get());
    }
    if (!options_.out_dir.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(options_.out_dir, ec);
        if (ec) throw std::runtime_error("cannot create output directory '" + options_.out_dir + "': " + ec.message());
        if (options_.reports) {
            drops_ = std::make_unique<traces::drop_log>(options_.out_dir + "/drops.csv", top_->names());
            top_->attach(drops_.get());
        }
        for (const std::string& point : s.traces.pcap) {
            // "device" or "device.peer" (validated by the loader).
            const auto dot = point.find('.');
            const std::string dev = point.substr(0, dot);
            const int d = s.device_index(dev);
            std::optional<std::uint16_t> port;
            if (dot != std::string::npos) {
                const std::string peer = point.substr(dot + 1);
                const auto& ports = top_->names().devices[static_cast<std::size_t>(d)].ports;
                for (std::size_t p = 0; p < ports.size(); ++p)
                    if (ports[p].peer == peer) port = static_cast<std::uint16_t>(p);
            }
            pcaps_.push_back(std::make_unique<traces::pcap_capture>(options_.out_dir + "/" + point + ".pcap",
                                                                    top_->names(), static_cast<std::uint16_t>(d),
                                                                    port, top_->longest_frame_time(),
                                                                    s.traces.snaplen));
            top_->attach(pcaps_.back().get(), static_cast<std::uint16_t>(d));
        }
        if (top_->nodes().size() > 0 && options_.reports) {
            const std::string path = options_.out_dir + "/tasks.csv";
            tasks_file_.open(path, std::ios::binary);
            if (!tasks_file_) throw std::runtime_error("cannot create '" + path + "'");
            tasks_csv_ = std::make_unique<rtos::task_trace_csv>(tasks_file_);
            top_->nodes().attach(tasks_csv_.get());
        }
    }
    if (s.network.sync.enabled && options_.reports) {
        const bool file = !options_.out_dir.empty() && s.traces.sync;
        sync_trace_ = std::make_unique<traces::sync_trace>(file ? options_.out_dir + "/sync.csv" : "", top_->names());
        top_->attach(sync_trace_.get());
        // Eight samples per integration cycle: clocks drift apart between corrections, and a
        // single sample at a fixed phase could always fall just after one.
        sync_monitor_ = std::make_unique<sync_monitor>("sync_monitor", top_->devices(), top_->sync().cluster_cycle(),
                                                       std::max<ps_t>(top_->sync().int_cycle_duration / 8, 1),
                                                       *sync_trace_);
    }
}

simulation::~simulation() = default;

run_report simulation::run(std::ostream& log) {
    run_report r;
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = cpu_now();
    // Slices: often enough for a live progress line and a prompt stop, rare enough to cost nothing.
    const ps_t duration = scenario_.duration;
    ps_t slice = duration / 200;
    slice = std::max<ps_t>(std::min<ps_t>(slice, ps_per_s), ps_per_ms);
    ps_t t = 0;
    const std::uint64_t delta0 = sc_core::sc_delta_count();
    constexpr double progress_after_s = 2.0;
    bool shown_progress = false;
    while (t < duration && !stop_requested) {
        const ps_t step = std::min(slice, duration - t);
        sc_core::sc_start(to_sc(step));
        t += step;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        // Only runs that take a while get a progress line; short ones stay quiet.
        if (options_.progress && wall >= progress_after_s) {
            shown_progress = true;
            log << "\r[" << std::setw(3) << static_cast<int>(100.0 * static_cast<double>(t) / static_cast<double>(duration))
                << "%] " << seconds(t) << " of " << seconds(duration) << " simulated, " << std::fixed
                << std::setprecision(1) << wall << " s wall   " << std::flush;
        }
    }
    if (shown_progress) log << "\n";
    r.simulated = t;
    r.interrupted = t < duration;
    r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.cpu_seconds = cpu_now() - cpu0;
    r.activations = top_->activations();
    r.delta_cycles = sc_core::sc_delta_count() - delta0;
    r.frame_hops = top_->frame_hops();
    for (auto& p : pcaps_) p->close();
    if (drops_) drops_->close();
    if (sync_trace_) sync_trace_->close();
    if (tasks_file_.is_open()) {
        tasks_file_.close();
        if (!tasks_file_) throw std::runtime_error("cannot write '" + options_.out_dir + "/tasks.csv'");
    }
    write_reports(r);
    return r;
}

void simulation::print_summary(const run_report& r, std::ostream& out) const {
    out << "scenario " << scenario_.name << " (" << scenario_.file << "), seed " << scenario_.seed << "\n";
    out << "simulated " << seconds(r.simulated) << (r.interrupted ? " (interrupted)" : "") << " in " << std::fixed
        << std::setprecision(2) << r.wall_seconds << " s wall, " << r.cpu_seconds << " s CPU";
    if (r.wall_seconds > 0)
        out << " (" << std::setprecision(1) << static_cast<double>(r.simulated) / ps_per_s / r.wall_seconds
            << " simulated s per wall s)";
    out << "\n";
    out << "kernel: " << r.delta_cycles << " delta cycles, " << r.activations << " process activations";
    if (r.simulated > 0) {
        const double sim_s = static_cast<double>(r.simulated) / ps_per_s;
        out << "; " << std::setprecision(0) << static_cast<double>(r.activations) / sim_s << " activations and "
            << static_cast<double>(r.frame_hops) / sim_s << " frame-hops per simulated s";
    }
    out << "\n";
    if (stats_) stats_->print_summary(out);
    if (sync_trace_) sync_trace_->print_summary(out);
    if (!options_.out_dir.empty()) out << "outputs in " << options_.out_dir << "\n";
}

void simulation::write_reports(const run_report& r) const {
    if (options_.out_dir.empty() || !stats_ || !options_.reports) return;
    stats_->write_csv(options_.out_dir + "/latency.csv");
    stats_->write_json(options_.out_dir + "/summary.json");
    std::ofstream run(options_.out_dir + "/run.txt");
    print_summary(r, run);
    if (!run) throw std::runtime_error("cannot write '" + options_.out_dir + "/run.txt'");
}

} // namespace tte::cosim
