#include "cosim/elab/simulation.h"

#include "cosim/elab/sync_monitor.h"
#include "ttethernet/core/calendar.h"
#include "traces/plot/svg_plot.h"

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
            if (!s.faults.empty()) {
                const network_top* top = top_.get();
                drops_->set_fault_lookup([top](port_id at, const frame& f, drop_reason why, ps_t when) {
                    return top->fault_of(at, f, why, when);
                });
            }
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
                                                                    port, top_->longest_frame_time(static_cast<std::uint16_t>(d), port),
                                                                    s.traces.snaplen,
                                                                    traces::pcap_capture::buffer_bytes_for(s.traces.pcap.size())));
            top_->attach(pcaps_.back().get(), static_cast<std::uint16_t>(d));
        }
        if (top_->nodes().size() > 0 && s.traces.tasks && options_.reports) {
            const std::string path = options_.out_dir + "/tasks.csv";
            tasks_file_.open(path, std::ios::binary);
            if (!tasks_file_) throw std::runtime_error("cannot create '" + path + "'");
            tasks_csv_ = std::make_unique<rtos::task_trace_csv>(tasks_file_);
            top_->nodes().attach(tasks_csv_.get());
            // GTKWave view of the task states (sc_trace: must be set up before sc_start).
            vcd_ = sc_core::sc_create_vcd_trace_file((options_.out_dir + "/tasks").c_str());
            if (!vcd_) throw std::runtime_error("cannot create '" + options_.out_dir + "/tasks.vcd'");
            for (std::size_t i = 0; i < top_->nodes().size(); ++i) {
                vcd_tracers_.push_back(std::make_unique<rtos::task_trace_vcd>(vcd_, top_->nodes().pe(i)));
                top_->nodes().attach(vcd_tracers_.back().get());
            }
            // Paper Fig. 13: by default the first two periods of the slowest task.
            ps_t from = s.traces.timing_from, to = s.traces.timing_to;
            if (to == 0) {
                ps_t longest = 0;
                for (const node_config& n : s.nodes)
                    for (const node_task_config& t : n.tasks) longest = std::max(longest, t.period);
                to = std::min<ps_t>(2 * longest, s.duration);
            }
            timing_ = std::make_unique<rtos::timing_diagram>(from, to);
            top_->nodes().attach(timing_.get());
        }
    }
    if (physical_layer* plant = top_->plant()) {
        // Default: every plant variable.
        std::vector<std::string> signals = s.traces.signals;
        if (signals.empty())
            for (const auto& v : plant->model().variables()) signals.push_back("plant." + v.name);
        std::ostream* csv = nullptr;
        if (!options_.out_dir.empty()) {
            const std::string path = options_.out_dir + "/signals.csv";
            signals_file_.open(path, std::ios::binary);
            if (!signals_file_) throw std::runtime_error("cannot create '" + path + "'");
            csv = &signals_file_;
        }
        plant->record(signals, top_->nodes(), csv);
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
    } else if (!s.faults.empty() && options_.reports && !options_.out_dir.empty() && s.traces.sync) {
        // Without synchronisation sync.csv holds only the faults' start and end markers.
        sync_trace_ = std::make_unique<traces::sync_trace>(options_.out_dir + "/sync.csv", top_->names());
    }
    if (sync_trace_) {
        traces::sync_trace* trace = sync_trace_.get();
        top_->on_fault_marker([trace](ps_t when, const std::string& target, bool start, const std::string& what) {
            trace->fault_marker(when, target, start, what);
        });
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
    const calendar* cal0 = calendar::find();
    const std::uint64_t fired0 = cal0 ? cal0->fired() : 0, ahead0 = cal0 ? cal0->served_ahead() : 0;
    constexpr double progress_after_s = 2.0;
    bool shown_progress = false;
    while (t < duration && !stop_requested) {
        const ps_t step = std::min(slice, duration - t);
        if (calendar* cal = calendar::find()) cal->run_ahead_until(options_.run_ahead ? t + step : -1);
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
    if (const calendar* cal = calendar::find()) {
        r.calendar_events = cal->fired() - fired0;
        r.events_ahead = cal->served_ahead() - ahead0;
    }
    r.frame_hops = top_->frame_hops();
    if (physical_layer* plant = top_->plant()) plant->finish();
    for (auto& p : pcaps_) p->close();
    if (drops_) drops_->close();
    if (signals_file_.is_open()) {
        signals_file_.close();
        if (!signals_file_) throw std::runtime_error("cannot write '" + options_.out_dir + "/signals.csv'");
    }
    if (sync_trace_) sync_trace_->close();
    if (tasks_file_.is_open()) {
        tasks_file_.close();
        if (!tasks_file_) throw std::runtime_error("cannot write '" + options_.out_dir + "/tasks.csv'");
    }
    if (vcd_) {
        sc_core::sc_close_vcd_trace_file(vcd_);
        vcd_ = nullptr;
        rtos::blank_vcd_date(options_.out_dir + "/tasks.vcd");
    }
    if (timing_) {
        const std::string path = options_.out_dir + "/timing.svg";
        std::ofstream svg(path, std::ios::binary);
        svg << timing_->svg("Task timing, " + scenario_.name);
        if (!svg) throw std::runtime_error("cannot write '" + path + "'");
    }
    write_reports(r);
    write_plant_outputs(r);
    return r;
}

void simulation::print_summary(const run_report& r, std::ostream& out) const {
    out << "scenario " << scenario_.name << " (" << scenario_.file << "), seed " << scenario_.seed << "\n";
    out << "simulated " << seconds(r.simulated) << (r.interrupted ? " (interrupted)" : "") << " in " << std::fixed
        << std::setprecision(2) << r.wall_seconds << " s wall, " << r.cpu_seconds << " s CPU";
    if (r.wall_seconds > 0) {
        // Three significant digits below 10, so that a large network's 0.038 does not print as 0.0.
        const double rate = static_cast<double>(r.simulated) / ps_per_s / r.wall_seconds;
        const int decimals = rate >= 10 ? 1 : rate >= 1 ? 2 : rate >= 0.1 ? 3 : 4;
        out << " (" << std::setprecision(decimals) << rate << " simulated s per wall s)";
    }
    out << "\n";
    out << "kernel: " << r.delta_cycles << " delta cycles, " << r.activations << " process activations, "
        << r.calendar_events << " calendar events (" << r.events_ahead << " ahead of the kernel)";
    if (r.simulated > 0) {
        const double sim_s = static_cast<double>(r.simulated) / ps_per_s;
        out << "; " << std::setprecision(0) << static_cast<double>(r.activations) / sim_s << " activations and "
            << static_cast<double>(r.frame_hops) / sim_s << " frame-hops per simulated s";
    }
    out << "\n";
    if (stats_) stats_->print_summary(out);
    if (sync_trace_) sync_trace_->print_summary(out);
    // The drifts the seed drew (or the scenario fixed), as they are at the end of the run.
    out << "Clock drift at the end (ppm):";
    for (const tte_device* d : top_->devices()) {
        const double ppm = static_cast<double>(d->clock().drift_ppb()) / 1000.0;
        out << " " << top_->names().devices[d->index()].name << " " << std::showpos << std::setprecision(3) << ppm
            << std::noshowpos;
    }
    out << "\n";
    for (std::size_t i = 0; i < top_->nodes().size(); ++i) {
        rtos::rtos& pe = top_->nodes().pe(i);
        const auto& c = pe.stats();
        out << "PE " << top_->nodes().name(i) << ": " << c.completions << " jobs done, " << c.deadline_misses
            << " deadline misses, " << c.preemptions << " preemptions, " << c.irqs << " IRQs, "
            << top_->nodes().bus_transactions(i) << " bus transactions\n";
    }
    if (const physical_layer* plant = top_->plant()) {
        const auto m = plant->compute_metrics();
        const plant_config& c = plant->config();
        out << std::setprecision(3) << "plant " << c.model << " (" << c.vehicle << "), " << m.steps << " steps of "
            << seconds(c.step) << ": host top speed " << std::setprecision(2) << m.max_v_host_kmh << " km/h, final "
            << m.final_v_host_kmh << " km/h; minimum gap " << m.min_gap_m << " m"
            << (m.collision ? " -- COLLISION" : "") << "\n";
        out << "  oscillation amplitude " << std::setprecision(3) << m.oscillation_kmh << " km/h (v_host - 2 s centred mean, "
            << std::defaultfloat << c.metric_from << "-" << c.metric_to << " s); final gap error " << std::fixed
            << std::setprecision(2) << m.final_gap_error_m << " m (gap - (" << std::defaultfloat << c.standstill
            << " m + " << c.time_gap << " s x v_host))\n";
    }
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

namespace tte::cosim {

// plant.json (the figures of the summary, for scripts and `ttesim compare`) and the plots of
// paper Fig. 10: velocities and gap over the run.
void simulation::write_plant_outputs(const run_report& r) const {
    const physical_layer* plant = top_->plant();
    if (options_.out_dir.empty() || !plant) return;
    const auto m = plant->compute_metrics();
    std::uint64_t misses = 0;
    for (std::size_t i = 0; i < top_->nodes().size(); ++i) misses += top_->nodes().pe(i).stats().deadline_misses;
    {
        const std::string path = options_.out_dir + "/plant.json";
        std::ofstream j(path, std::ios::binary);
        j << std::setprecision(9) << "{\n  \"model\": \"" << plant->config().model << "\",\n  \"vehicle\": \""
          << plant->config().vehicle << "\",\n  \"steps\": " << m.steps << ",\n  \"simulated_s\": "
          << static_cast<double>(r.simulated) / ps_per_s << ",\n  \"oscillation_kmh\": " << m.oscillation_kmh
          << ",\n  \"final_gap_error_m\": " << m.final_gap_error_m << ",\n  \"min_gap_m\": " << m.min_gap_m
          << ",\n  \"max_v_host_kmh\": " << m.max_v_host_kmh << ",\n  \"final_v_host_kmh\": " << m.final_v_host_kmh
          << ",\n  \"collision\": " << (m.collision ? 1 : 0) << ",\n  \"deadline_misses\": " << misses
          << ",\n  \"interrupted\": " << (r.interrupted ? "true" : "false") << "\n}\n";
        if (!j) throw std::runtime_error("cannot write '" + path + "'");
    }
    const double dt = plant->step_seconds();
    std::vector<double> t(plant->v_host().size());
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i + 1) * dt;
    auto series_of = [&](const std::string& name, double scale) {
        plot::series s = plot::make_series(name, t);
        for (std::size_t k = 0; k < plant->signal_names().size(); ++k)
            if (plant->signal_names()[k] == name)
                for (const double v : plant->series()[k]) s.y.push_back(v * scale);
        if (s.y.size() != s.x.size()) s.y.clear(), s.x.clear();
        return s;
    };
    plot::chart v;
    v.title = "Velocities, " + scenario_.name;
    v.x = plot::make_axis("time [s]");
    v.y = plot::make_axis("speed [km/h]");
    plot::series host = plot::make_series("host", t);
    for (const double x : plant->v_host()) host.y.push_back(3.6 * x);
    v.series.push_back(host);
    if (auto lead = series_of("plant.v_lead", 3.6); !lead.y.empty()) {
        lead.label = "lead";
        lead.dashed = true;
        v.series.push_back(lead);
    }
    v.markers.push_back({plot::marker::horizontal, 3.6 * plant->config().set_speed, "set speed"});
    plot::write_svg(v, options_.out_dir + "/velocity.svg");
    plot::chart g;
    g.title = "Gap to the lead, " + scenario_.name;
    g.x = plot::make_axis("time [s]");
    g.y = plot::make_axis("gap [m]", 0.0);
    plot::series gap = plot::make_series("gap", t, plant->gap());
    g.series.push_back(gap);
    plot::series policy = plot::make_series("time-gap policy", t);
    policy.dashed = true;
    for (const double x : plant->v_host()) policy.y.push_back(plant->config().standstill + plant->config().time_gap * x);
    g.series.push_back(policy);
    plot::write_svg(g, options_.out_dir + "/gap.svg");
}

} // namespace tte::cosim
