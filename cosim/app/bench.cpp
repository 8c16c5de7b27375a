// ttesim bench: see bench.h and the "Performance and cost model" section of README.md.
#include "cosim/app/bench.h"

#include <malloc.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <boost/program_options.hpp>

#include "cosim/app/command_line.h"
#include "cosim/bench/kernel_reference.h"
#include "cosim/bench/scale_network.h"
#include "cosim/elab/simulation.h"
#include "cosim/scenario/loader.h"
#include "cosim/scenario/units.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace tte::app {
namespace {


// ------------------------------------------------------------------------------ the cases

// One benchmark case. `scenario` is a path relative to the source tree, or "scale:N" for
// the generated cascaded star of N end systems (cosim/bench/scale_network.h). Adding a case
// is one line in `all_cases` below.
struct bench_case {
    std::string name;
    std::string scenario;
    ps_t duration = 0;          // simulated time of a full run (0: the file's own)
    ps_t quick_duration = 0;    // with --quick (0: the file's own)
    std::vector<std::string> sets;   // --set key=value overrides
    std::string about;
};

constexpr ps_t ms = ps_per_ms;
constexpr ps_t s = ps_per_s;

// star.yaml with real AS6802 synchronisation: its three end systems SMs, the switch the CM,
// drifting clocks (sync_medium's 5..50 ppm) and a 1 ms integration cycle with a precision
// of 1 us. The TT windows of star.yaml are explicit and 20 us wide, so they stay as they are.
const std::vector<std::string> star_sync_sets = {
    "network.devices.node1.sync=SM",   "network.devices.node2.sync=SM",
    "network.devices.node3.sync=SM",   "network.devices.switch1.sync=CM",
    "network.integration_cycle=1 ms",  "network.clock={min_ppm: 5 ppm, max_ppm: 50 ppm}",
    "network.sync={precision: 1 us}",
};

const std::vector<bench_case> all_cases = {
    {"star", "topologies/star.yaml", 10 * s, 1 * s, {}, "CoRE4INET small_network With_Crosstraffic, as in the file (no sync)"},
    {"star_sync", "topologies/star.yaml", 10 * s, 1 * s, star_sync_sets, "star.yaml with AS6802 sync: 3 SMs, 1 CM, 1 ms cycle"},
    {"sync_medium", "topologies/sync_medium.yaml", 10 * s, 1 * s, {}, "CoRE4INET StandardIntegrity_medium: 6 SMs, 1 SC, 2 CMs"},
    {"acc_10ms", "topologies/acc_10ms.yaml", 100 * s, 2 * s, {}, "ACC on the HIL set-up (RT target not synchronised), ODE plant"},
    {"acc_5ms", "topologies/acc_5ms.yaml", 100 * s, 2 * s, {}, "ACC, 1 Gbit/s, 5 ms period, all synchronised, ODE plant"},
    {"scale_16", "scale:16", 1 * s, 100 * ms, {}, "cascaded star, 16 end systems, 1 leaf + core"},
    {"scale_128", "scale:128", 1 * s, 50 * ms, {}, "cascaded star, 128 end systems, 8 leaves + core"},
    {"scale_1024", "scale:1024", 1 * s, 10 * ms, {}, "cascaded star, 1024 end systems, 64 leaves + core"},
    // The ACC case study (issue 7) adds, e.g.:
    // {"acc_10ms", "topologies/acc_10ms.yaml", 100 * s, 10 * s, {}, "ACC, 10 ms control period, ODE plant"},
    // and its targets in all_targets(): on_case("acc_10ms", trace_mode::off, "acc_10ms: CPU s", cpu_s, false, 1.0).
};

enum class trace_mode { off, pcap };
const char* to_string(trace_mode m) { return m == trace_mode::off ? "off" : "pcap"; }

// ---------------------------------------------------------------------------- the results

// With --repeat, a case whose first run took longer than this is not run again: its run is
// long enough to average the machine's interference out, and a full bench stays short.
constexpr double repeat_wall_limit_s = 20;
// Without --repeat, a case with a run (any of its first ones) shorter than this runs
// short_run_repeats times instead: a run of a few tens of milliseconds moves by a good
// fraction with the machine's interference, and the fastest of three samples is then a poor
// figure (star.yaml's 10 s, about 25 ms, put its pcap ratio at 1.65 and 2.27 in two full
// benches an hour apart; a disturbed first run of 0.124 s, then 0.080 s, left a later bench
// with three samples and a ratio of 3.79 when the rule looked at the first run only).
constexpr double short_run_wall_s = 0.1;
constexpr int short_run_repeats = 10;

struct run_result {
    std::string case_name;
    trace_mode mode = trace_mode::off;
    bool ok = false;
    std::string error;
    double simulated_s = 0;
    double wall_s = 0, cpu_s = 0;               // the run: sc_start slices and closing the traces
    double setup_wall_s = 0, setup_cpu_s = 0;   // loading and elaboration
    double child_cpu_s = 0;                     // whole child (wait4)
    long peak_rss_kib = 0;                      // whole child (wait4)
    long rss_loaded_kib = 0, rss_elaborated_kib = 0, rss_end_kib = 0;   // RSS after each phase
    long load_peak_rss_kib = 0;                 // peak while loading (yaml-cpp tree), before the reset
    bool peak_reset = false;                    // peak_rss_kib excludes loading
    std::uint64_t delta_cycles = 0, activations = 0, frame_hops = 0, pcap_bytes = 0;
    std::uint64_t calendar_events = 0, events_ahead = 0;   // the network calendar's
    std::uint64_t end_systems = 0, devices = 0;
    // The reference measured just before this run (events per CPU second): how fast the
    // machine was at that moment (its speed drifts by up to 2x within minutes).
    double reference_before = 0;
    // Every run of this case and mode (--repeat); the fields above are the fastest one's.
    std::vector<double> cpu_samples, wall_samples, reference_before_samples;

    double sim_per_wall() const { return wall_s > 0 ? simulated_s / wall_s : 0; }
    double hops_per_cpu_s() const { return cpu_s > 0 ? static_cast<double>(frame_hops) / cpu_s : 0; }
    double cpu_ns_per_hop() const { return frame_hops > 0 ? cpu_s * 1e9 / static_cast<double>(frame_hops) : 0; }
};

struct bench_results {
    bool quick = false;
    std::uint64_t reference_notifications = 0;
    double reference_cpu_s = 0, reference_wall_s = 0;   // the fastest of the reference runs
    std::vector<double> reference_cpu_samples;   // the runs at the start
    std::uint64_t first_reference_notifications = 0;   // each of them
    std::size_t reference_runs = 0;              // those and the one before every case run
    int repeat = 1;
    bool repeat_given = false;   // --repeat: exactly that many runs of every case
    long baseline_rss_kib = 0;   // a forked child that does nothing: what every child starts with
    std::vector<run_result> runs;

    // The default number of runs, so a case with a short run gets short_run_repeats.
    bool extends_short_runs() const { return !repeat_given && repeat > 1; }
    double reference_rate() const {
        return reference_cpu_s > 0 ? static_cast<double>(reference_notifications) / reference_cpu_s : 0;
    }
    // Against the fastest reference of the whole bench, the machine least disturbed: a run
    // that was slowed down by other load can only look worse, never better.
    double ratio(const run_result& r) const { return reference_rate() > 0 ? r.hops_per_cpu_s() / reference_rate() : 0; }
    // Peak RSS above the empty child, per end system (traces-off runs hold no trace buffers).
    double bytes_per_es(const run_result& r) const {
        if (r.end_systems == 0) return 0;
        return static_cast<double>(std::max(0L, r.peak_rss_kib - baseline_rss_kib)) * 1024.0 /
               static_cast<double>(r.end_systems);
    }
    const run_result* find(const std::string& c, trace_mode m) const {
        for (const auto& r : runs)
            if (r.case_name == c && r.mode == m && r.ok) return &r;
        return nullptr;
    }
};

// --------------------------------------------------------------------------- the targets

// A target of issue 7: a value computed from the results, compared with a limit. A value
// of nullopt means a case it needs did not run (e.g. --case selected others).
struct target {
    std::string text;
    std::function<std::optional<double>(const bench_results&)> value;
    bool at_least = true;
    double limit = 0;
};

using metric = std::function<double(const bench_results&, const run_result&)>;

target on_case(const std::string& c, trace_mode m, const std::string& text, metric f, bool at_least, double limit) {
    return {text, [=](const bench_results& b) -> std::optional<double> {
                const run_result* r = b.find(c, m);
                if (!r) return std::nullopt;
                return f(b, *r);
            },
            at_least, limit};
}

// pcap on every port costs at most `limit` times the traces-off wall time.
target pcap_cost(const std::string& c, double limit) {
    return {c + ": pcap on every port / traces off, wall time",
            [=](const bench_results& b) -> std::optional<double> {
                const run_result* off = b.find(c, trace_mode::off);
                const run_result* pcap = b.find(c, trace_mode::pcap);
                if (!off || !pcap || off->wall_s <= 0) return std::nullopt;
                return pcap->wall_s / off->wall_s;
            },
            false, limit};
}

std::vector<target> all_targets() {
    const metric sim_per_wall = [](const bench_results&, const run_result& r) { return r.sim_per_wall(); };
    const metric ratio = [](const bench_results& b, const run_result& r) { return b.ratio(r); };
    const metric bytes_per_es = [](const bench_results& b, const run_result& r) { return b.bytes_per_es(r); };
    const metric cpu_s = [](const bench_results&, const run_result& r) { return r.cpu_s; };
    std::vector<target> t = {
        on_case("star_sync", trace_mode::off, "star_sync, traces off: simulated s per wall s", sim_per_wall, true, 60),
        on_case("star_sync", trace_mode::pcap, "star_sync, pcap on every port: simulated s per wall s", sim_per_wall, true,
                30),
    };
    for (const char* c : {"scale_16", "scale_128", "scale_1024"})
        t.push_back(on_case(c, trace_mode::off, std::string(c) + ", traces off: frame-hops/s over the reference rate",
                            ratio, true, 1.0 / 8));
    t.push_back({"scale_1024 / scale_16, traces off: CPU per frame-hop",
                 [](const bench_results& b) -> std::optional<double> {
                     const run_result* big = b.find("scale_1024", trace_mode::off);
                     const run_result* small = b.find("scale_16", trace_mode::off);
                     if (!big || !small || small->cpu_ns_per_hop() <= 0) return std::nullopt;
                     return big->cpu_ns_per_hop() / small->cpu_ns_per_hop();
                 },
                 false, 1.3});
    t.push_back(on_case("scale_1024", trace_mode::off, "scale_1024, traces off: peak RSS bytes per end system",
                        bytes_per_es, false, 64 * 1024));
    // Paper: about 102 s and 194 s of CPU for 100 s of ACC at 10 ms and 5 ms; the targets are 100x that.
    t.push_back(on_case("acc_10ms", trace_mode::off, "acc_10ms, 100 s, traces off: CPU s", cpu_s, false, 1.0));
    t.push_back(on_case("acc_5ms", trace_mode::off, "acc_5ms, 100 s, traces off: CPU s", cpu_s, false, 2.0));
    for (const auto& c : all_cases) t.push_back(pcap_cost(c.name, 2.0));
    return t;
}

// ------------------------------------------------------------------------ child processes

double cpu_seconds_self() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

// Resident set size now, KiB (/proc/self/statm), to see what loading and elaboration keep.
long rss_now_kib() {
    long pages = 0, resident = 0;
    if (std::FILE* f = std::fopen("/proc/self/statm", "r")) {
        if (std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
        std::fclose(f);
    }
    return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Peak RSS so far, KiB (VmHWM of /proc/self/status).
long peak_rss_now_kib() {
    long kib = 0;
    if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
        char line[256];
        while (std::fgets(line, sizeof line, f))
            if (std::sscanf(line, "VmHWM: %ld kB", &kib) == 1) break;
        std::fclose(f);
    }
    return kib;
}

// Resets the peak RSS to the current RSS (Linux >= 4.0), so that wait4's ru_maxrss tells
// the peak of what follows. False if the kernel refuses.
bool reset_peak_rss() {
    std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
    if (!f) return false;
    const bool ok = std::fputs("5", f) >= 0;
    return std::fclose(f) == 0 && ok;
}

double wall_now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct child_outcome {
    int status = -1;                            // exit code, or -signal
    std::map<std::string, std::string> values;  // "key value" lines the child wrote
    double cpu_s = 0;
    long max_rss_kib = 0;
};

// Runs `body` in a forked child; body writes "key value" lines to the pipe fd and returns
// the child's exit code. The parent never elaborates, so every child starts clean.
child_outcome run_in_child(const std::function<int(std::FILE*)>& body) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
    if (pid == 0) {
        close(fds[0]);
        int rc = exit_failure;
        std::FILE* out = fdopen(fds[1], "w");
        try {
            rc = out ? body(out) : exit_failure;
        } catch (const std::exception& e) {
            std::fprintf(stderr, "ttesim bench: %s\n", e.what());
            rc = exit_failure;
        }
        if (out) std::fclose(out);
        std::fflush(nullptr);
        _exit(rc);   // no destructors: the kernel and the model die with the process
    }
    close(fds[1]);
    child_outcome c;
    std::string text;
    char buf[4096];
    for (;;) {
        const ssize_t n = read(fds[0], buf, sizeof buf);
        if (n > 0) {
            text.append(buf, static_cast<std::size_t>(n));
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        break;
    }
    close(fds[0]);
    int status = 0;
    rusage u{};
    while (wait4(pid, &status, 0, &u) < 0 && errno == EINTR) {
    }
    c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
    c.cpu_s = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
              static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
    c.max_rss_kib = u.ru_maxrss;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        const auto sp = line.find(' ');
        if (sp != std::string::npos) c.values[line.substr(0, sp)] = line.substr(sp + 1);
    }
    return c;
}

double number(const child_outcome& c, const std::string& key) {
    const auto it = c.values.find(key);
    return it == c.values.end() ? 0 : std::stod(it->second);
}
std::uint64_t count(const child_outcome& c, const std::string& key) {
    const auto it = c.values.find(key);
    return it == c.values.end() ? 0 : std::stoull(it->second);
}

// The child of one run: load, elaborate, simulate, report.
// A reference run's rate (events per CPU second); the bench's reference becomes it when it
// is the fastest so far.
double take_reference(bench_results& b, const child_outcome& ref) {
    const double cpu = number(ref, "cpu_s");
    const std::uint64_t n = count(ref, "notifications");
    const double rate = cpu > 0 ? static_cast<double>(n) / cpu : 0;
    ++b.reference_runs;
    if (rate > b.reference_rate()) {
        b.reference_notifications = n;
        b.reference_cpu_s = cpu;
        b.reference_wall_s = number(ref, "wall_s");
    }
    return rate;
}

int run_case_child(std::FILE* out, const std::string& file, ps_t duration, const std::vector<std::string>& sets,
                   trace_mode mode, const std::string& pcap_dir) {
    const double wall0 = wall_now(), cpu0 = cpu_seconds_self();
    cosim::load_options lo;
    if (duration > 0) lo.overrides.push_back({"duration", std::to_string(duration) + " ps"});
    for (const auto& kv : sets) {
        const auto eq = kv.find('=');
        lo.overrides.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
    }
    cosim::load_result loaded = cosim::load_scenario_file(file, lo);
    if (!loaded.ok()) {
        for (const auto& d : loaded.errors) std::fprintf(stderr, "%s\n", d.to_string().c_str());
        return exit_bad_input;
    }
    cosim::scenario sc = std::move(*loaded.value);
    loaded = {};
    // The loader's YAML tree is gone; give its memory back and measure the simulation's own
    // peak (elaboration and run) from here on. The loader's peak is reported apart.
    const long load_peak = peak_rss_now_kib();
    malloc_trim(0);
    const bool peak_reset = reset_peak_rss();
    const long rss_loaded = rss_now_kib();
    sc.traces.pcap.clear();
    if (mode == trace_mode::pcap)
        for (const auto& d : sc.network.devices) sc.traces.pcap.push_back(d.name);   // every port of every device
    cosim::run_options ro;
    ro.reports = false;
    ro.out_dir = mode == trace_mode::pcap ? pcap_dir : "";
    cosim::simulation sim(sc, ro);
    const long rss_elaborated = rss_now_kib();
    const double wall1 = wall_now(), cpu1 = cpu_seconds_self();
    std::ostream quiet(nullptr);
    const cosim::run_report rep = sim.run(quiet);
    const double wall2 = wall_now(), cpu2 = cpu_seconds_self();
    std::fprintf(out, "rss_loaded_kib %ld\nrss_elaborated_kib %ld\nrss_end_kib %ld\nload_peak_rss_kib %ld\npeak_reset %d\n",
                 rss_loaded, rss_elaborated, rss_now_kib(), load_peak, peak_reset ? 1 : 0);
    std::uint64_t end_systems = 0;
    for (const auto& d : sc.network.devices) end_systems += d.kind == cosim::device_kind::end_system;
    std::fprintf(out, "simulated_s %.12g\nwall_s %.9g\ncpu_s %.9g\nsetup_wall_s %.9g\nsetup_cpu_s %.9g\n",
                 static_cast<double>(rep.simulated) / ps_per_s, wall2 - wall1, cpu2 - cpu1, wall1 - wall0, cpu1 - cpu0);
    std::fprintf(out, "calendar_events %llu\nevents_ahead %llu\n", static_cast<unsigned long long>(rep.calendar_events),
                 static_cast<unsigned long long>(rep.events_ahead));
    std::fprintf(out, "delta_cycles %llu\nactivations %llu\nframe_hops %llu\nend_systems %llu\ndevices %llu\n",
                 static_cast<unsigned long long>(rep.delta_cycles), static_cast<unsigned long long>(rep.activations),
                 static_cast<unsigned long long>(rep.frame_hops), static_cast<unsigned long long>(end_systems),
                 static_cast<unsigned long long>(sc.network.devices.size()));
    return rep.interrupted ? exit_failure : exit_ok;
}

std::uint64_t directory_bytes(const std::string& dir) {
    std::uint64_t n = 0;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(dir, ec))
        if (e.is_regular_file(ec)) n += e.file_size(ec);
    return n;
}

// ------------------------------------------------------------------------------ reporting

std::string fixed(double v, int decimals) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(decimals) << v;
    return o.str();
}

// Three significant digits, with k/M/G suffixes for large counts.
std::string compact(double v) {
    const char* suffix = "";
    for (const char* s : {"k", "M", "G"}) {
        if (std::fabs(v) < 1000) break;
        v /= 1000;
        suffix = s;
    }
    const int decimals = std::fabs(v) >= 100 ? 0 : std::fabs(v) >= 10 ? 1 : 2;
    return fixed(v, decimals) + suffix;
}

void print_table(const bench_results& b, std::ostream& out) {
    out << "Reference: bare SystemC kernel, timed notifications of one sc_event from an SC_METHOD: "
        << compact(static_cast<double>(b.reference_notifications)) << " in " << fixed(b.reference_cpu_s, 3)
        << " s CPU = " << compact(b.reference_rate()) << " events per CPU second (" << fixed(b.reference_wall_s, 3)
        << " s wall)";
    if (b.reference_runs > 1) out << ", the fastest of " << b.reference_runs << " runs";
    out << "\n";
    out << "Baseline peak RSS of a forked child: " << b.baseline_rss_kib << " KiB (subtracted for bytes/ES)\n\n";
    const std::vector<std::string> head = {"case",        "traces",     "sim s",      "wall s",      "CPU s",
                                           "sim s/wall s", "delta cycles", "activations", "cal. events", "frame-hops",
                                           "hops/CPU s",  "x ref",      "ref before",      "ns/hop",     "peak RSS MiB", "bytes/ES"};
    std::vector<std::vector<std::string>> rows;
    for (const auto& r : b.runs) {
        if (!r.ok) {
            rows.push_back({r.case_name, to_string(r.mode), "FAILED: " + r.error});
            continue;
        }
        rows.push_back({r.case_name, to_string(r.mode), fixed(r.simulated_s, 3), fixed(r.wall_s, 3), fixed(r.cpu_s, 3),
                        fixed(r.sim_per_wall(), 1), compact(static_cast<double>(r.delta_cycles)),
                        compact(static_cast<double>(r.activations)), compact(static_cast<double>(r.calendar_events)),
                        compact(static_cast<double>(r.frame_hops)),
                        compact(r.hops_per_cpu_s()), fixed(b.ratio(r), 3), compact(r.reference_before),
                        fixed(r.cpu_ns_per_hop(), 0),
                        fixed(static_cast<double>(r.peak_rss_kib) / 1024, 1),
                        r.end_systems ? compact(b.bytes_per_es(r)) : "-"});
    }
    std::vector<std::size_t> w(head.size(), 0);
    for (std::size_t i = 0; i < head.size(); ++i) w[i] = head[i].size();
    for (const auto& row : rows)
        if (row.size() == head.size())
            for (std::size_t i = 0; i < row.size(); ++i) w[i] = std::max(w[i], row[i].size());
    const auto line = [&](const std::vector<std::string>& row) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out << "  ";
            if (i < 2 || row.size() != head.size()) out << std::left << std::setw(static_cast<int>(w[i])) << row[i];
            else out << std::right << std::setw(static_cast<int>(w[i])) << row[i];
        }
        out << std::right << "\n";
    };
    line(head);
    for (const auto& row : rows) line(row);
    out << "\nwall/CPU: the simulation run (sc_start and closing the traces), not loading and elaboration;\n"
           "peak RSS: elaboration and run (the loader's peak, its YAML tree freed and trimmed first, is in\n"
           "bench.json as load_peak_rss_kib); bytes/ES: peak RSS above the baseline, per end system;\n"
           "hops/CPU s and x ref: frame-hops per CPU second, and that over the reference rate above (the\n"
           "fastest of all reference runs); ref before: the reference rate measured just before that run,\n"
           "how fast the machine was then; pcap: one capture of every port of every device (the\n"
           "scenario's snap length).\n";
    if (b.repeat > 1)
        out << "Each row: the fastest (CPU) of " << b.repeat << " runs of the case (one when the first run took over "
            << fixed(repeat_wall_limit_s, 0) << " s wall"
            << (b.extends_short_runs() ? ", " + std::to_string(short_run_repeats) + " when one took under " +
                                             fixed(short_run_wall_s, 1) + " s"
                                       : std::string())
            << ");\nthe other machines' load varies the time of a run: every sample is in bench.json.\n";
}

struct target_outcome {
    std::string text;
    std::optional<double> value;
    bool at_least = true;
    double limit = 0;
    bool met() const { return value && (at_least ? *value >= limit : *value <= limit); }
};

std::vector<target_outcome> check_targets(const bench_results& b) {
    std::vector<target_outcome> out;
    for (const target& t : all_targets()) out.push_back({t.text, t.value(b), t.at_least, t.limit});
    return out;
}

void print_targets(const std::vector<target_outcome>& ts, bool quick, std::ostream& out) {
    out << "\nTargets (issue 7)" << (quick ? ", indicative only with --quick" : "") << ":\n";
    int met = 0, missed = 0;
    for (const auto& t : ts) {
        if (!t.value) continue;
        const bool ok = t.met();
        (ok ? met : missed)++;
        out << "  " << (ok ? "met    " : "MISSED ") << t.text << ": " << compact(*t.value) << " ("
            << (t.at_least ? ">= " : "<= ") << compact(t.limit) << ")\n";
    }
    out << "  " << met << " met, " << missed << " missed";
    const auto skipped = std::count_if(ts.begin(), ts.end(), [](const target_outcome& t) { return !t.value; });
    if (skipped) out << ", " << skipped << " not evaluated (their cases did not run)";
    out << "\n";
}

std::string json_string(const std::string& s) {
    std::string q = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') q += '\\';
        if (static_cast<unsigned char>(c) < 0x20) continue;
        q += c;
    }
    return q + "\"";
}

std::string json_number(double v) {
    if (!std::isfinite(v)) return "null";
    std::ostringstream o;
    o << std::setprecision(10) << v;
    return o.str();
}

void write_json(const bench_results& b, const std::vector<target_outcome>& ts, const std::string& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path);
    const auto samples = [](const std::vector<double>& v) {
        std::string t = "[";
        for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + json_number(v[i]);
        return t + "]";
    };
    out << "{\n  \"quick\": " << (b.quick ? "true" : "false") << ",\n  \"repeat\": " << b.repeat
        << ",\n  \"repeat_given\": " << (b.repeat_given ? "true" : "false")
        << ",\n  \"short_run_repeats\": " << (b.extends_short_runs() ? short_run_repeats : 0)
        << ",\n  \"short_run_wall_s\": " << json_number(short_run_wall_s) << ",\n";
    out << "  \"reference\": {\"notifications\": " << b.reference_notifications
        << ", \"cpu_s\": " << json_number(b.reference_cpu_s) << ", \"wall_s\": " << json_number(b.reference_wall_s)
        << ", \"events_per_cpu_s\": " << json_number(b.reference_rate())
        << ", \"runs\": " << b.reference_runs << ", \"first_runs_notifications\": " << b.first_reference_notifications
        << ", \"first_runs_cpu_s\": " << samples(b.reference_cpu_samples) << "},\n";
    out << "  \"baseline_rss_kib\": " << b.baseline_rss_kib << ",\n  \"runs\": [";
    const char* sep = "\n";
    for (const auto& r : b.runs) {
        out << sep << "    {\"case\": " << json_string(r.case_name) << ", \"traces\": " << json_string(to_string(r.mode))
            << ", \"ok\": " << (r.ok ? "true" : "false");
        if (!r.ok) out << ", \"error\": " << json_string(r.error);
        out << ", \"simulated_s\": " << json_number(r.simulated_s) << ", \"wall_s\": " << json_number(r.wall_s)
            << ", \"cpu_s\": " << json_number(r.cpu_s) << ", \"setup_wall_s\": " << json_number(r.setup_wall_s)
            << ", \"setup_cpu_s\": " << json_number(r.setup_cpu_s) << ", \"child_cpu_s\": " << json_number(r.child_cpu_s)
            << ", \"simulated_s_per_wall_s\": " << json_number(r.sim_per_wall()) << ", \"delta_cycles\": " << r.delta_cycles
            << ", \"activations\": " << r.activations << ", \"calendar_events\": " << r.calendar_events
            << ", \"events_ahead_of_kernel\": " << r.events_ahead << ", \"frame_hops\": " << r.frame_hops
            << ", \"frame_hops_per_cpu_s\": " << json_number(r.hops_per_cpu_s())
            << ", \"reference_before_events_per_cpu_s\": " << json_number(r.reference_before)
            << ", \"ratio_to_reference\": " << json_number(b.ratio(r)) << ", \"cpu_ns_per_frame_hop\": "
            << json_number(r.cpu_ns_per_hop()) << ", \"peak_rss_kib\": " << r.peak_rss_kib
            << ", \"rss_loaded_kib\": " << r.rss_loaded_kib << ", \"rss_elaborated_kib\": " << r.rss_elaborated_kib
            << ", \"rss_end_kib\": " << r.rss_end_kib << ", \"load_peak_rss_kib\": " << r.load_peak_rss_kib
            << ", \"peak_excludes_loading\": " << (r.peak_reset ? "true" : "false")
            << ", \"end_systems\": " << r.end_systems << ", \"devices\": " << r.devices
            << ", \"bytes_per_end_system\": " << json_number(b.bytes_per_es(r)) << ", \"pcap_bytes\": " << r.pcap_bytes
            << ", \"cpu_s_samples\": " << samples(r.cpu_samples) << ", \"wall_s_samples\": " << samples(r.wall_samples)
            << ", \"reference_before_samples\": " << samples(r.reference_before_samples)
            << "}";
        sep = ",\n";
    }
    out << "\n  ],\n  \"targets\": [";
    sep = "\n";
    for (const auto& t : ts) {
        out << sep << "    {\"target\": " << json_string(t.text) << ", \"value\": "
            << (t.value ? json_number(*t.value) : std::string("null")) << ", \"limit\": " << json_number(t.limit)
            << ", \"at_least\": " << (t.at_least ? "true" : "false") << ", \"met\": "
            << (t.value ? (t.met() ? "true" : "false") : "null") << "}";
        sep = ",\n";
    }
    out << "\n  ]\n}\n";
    if (!out) throw std::runtime_error("cannot write " + path);
}

// The folder holding topologies/: the working directory, else the source tree above the build.
std::string find_source_root() {
    if (fs::is_directory("topologies")) return ".";
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        for (const auto& up : {exe.parent_path().parent_path(), exe.parent_path()})
            if (fs::is_directory(up / "topologies")) return up.string();
    return ".";
}

} // namespace

// One run of a case in a child process of its own: its figures from the child's report.
run_result run_case(const bench_case& c, const std::string& file, ps_t duration, trace_mode mode,
                    const std::string& pcap_dir, bool keep_pcap) {
    std::error_code ec;
    if (mode == trace_mode::pcap) {
        fs::remove_all(pcap_dir, ec);
        fs::create_directories(pcap_dir, ec);
    }
    const child_outcome o =
        run_in_child([&](std::FILE* f) { return run_case_child(f, file, duration, c.sets, mode, pcap_dir); });
    run_result r;
    r.case_name = c.name;
    r.mode = mode;
    r.ok = o.status == exit_ok && o.values.count("frame_hops");
    if (!r.ok) r.error = "child exit status " + std::to_string(o.status);
    r.simulated_s = number(o, "simulated_s");
    r.wall_s = number(o, "wall_s");
    r.cpu_s = number(o, "cpu_s");
    r.setup_wall_s = number(o, "setup_wall_s");
    r.setup_cpu_s = number(o, "setup_cpu_s");
    r.child_cpu_s = o.cpu_s;
    r.peak_rss_kib = o.max_rss_kib;
    r.rss_loaded_kib = static_cast<long>(count(o, "rss_loaded_kib"));
    r.rss_elaborated_kib = static_cast<long>(count(o, "rss_elaborated_kib"));
    r.rss_end_kib = static_cast<long>(count(o, "rss_end_kib"));
    r.load_peak_rss_kib = static_cast<long>(count(o, "load_peak_rss_kib"));
    r.peak_reset = count(o, "peak_reset") == 1;
    r.delta_cycles = count(o, "delta_cycles");
    r.activations = count(o, "activations");
    r.calendar_events = count(o, "calendar_events");
    r.events_ahead = count(o, "events_ahead");
    r.frame_hops = count(o, "frame_hops");
    r.end_systems = count(o, "end_systems");
    r.devices = count(o, "devices");
    if (mode == trace_mode::pcap) {
        r.pcap_bytes = directory_bytes(pcap_dir);
        if (!keep_pcap) fs::remove_all(pcap_dir, ec);
    }
    return r;
}

// One run of the reference (the bare kernel's timed notifications) in a child of its own;
// nothing when it failed (reported).
std::optional<child_outcome> measure_reference(std::uint64_t notifications) {
    child_outcome ref = run_in_child([&](std::FILE* f) {
        const cosim::kernel_reference_result r = cosim::run_kernel_reference(notifications);
        std::fprintf(f, "notifications %llu\ncpu_s %.9g\nwall_s %.9g\n", static_cast<unsigned long long>(r.notifications),
                     r.cpu_seconds, r.wall_seconds);
        return exit_ok;
    });
    if (ref.status != exit_ok) {
        std::cerr << "ttesim bench: the reference run failed (status " << ref.status << ")\n";
        return std::nullopt;
    }
    return ref;
}

// " (run 2 of 3)" in the progress lines when a case runs more than once.
std::string of_runs(int k, int n) {
    return n > 1 ? " (run " + std::to_string(k + 1) + " of " + std::to_string(n) + ")" : std::string();
}

int cmd_bench(const std::vector<std::string>& args) {
    po::options_description opts("Options of 'ttesim bench'");
    opts.add_options()
        ("help,h", "show this help")
        ("quick", "short durations (a smoke test of the harness, e.g. in CI); targets are then indicative")
        ("out,o", po::value<std::string>()->default_value("out/bench"), "directory for bench.json, bench.txt and scenarios/")
        ("case,c", po::value<std::vector<std::string>>()->multitoken()->composing(),
         "run only these cases (repeatable; default: all; see --list)")
        ("scenario", po::value<std::vector<std::string>>()->composing(),
         "also run this scenario file as a case named after it, for its own duration unless --duration "
         "(repeatable; only these when no --case is given)")
        ("set", po::value<std::vector<std::string>>()->composing(),
         "override a scenario value in every run, as 'ttesim run --set' (repeatable)")
        ("duration,d", po::value<std::string>(), "simulate every case for this long instead, e.g. '200 ms' (profiling)")
        ("traces", po::value<std::string>()->default_value("both"), "which runs of each case: off, pcap or both")
        ("repeat,r", po::value<int>(),
         ("run the reference and every case N times and report the fastest run (default 3, 1 with --quick; a "
          "case whose first run takes over " + fixed(repeat_wall_limit_s, 0) + " s runs once; without --repeat, one "
          "with a run under " + fixed(short_run_wall_s, 1) + " s runs " + std::to_string(short_run_repeats) +
          " times)").c_str())
        ("list", "list the cases and exit")
        ("keep-pcap", "keep the captures of the pcap runs under DIR/pcap/ (default: measured, then deleted)");
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(opts).run(), vm);
    po::notify(vm);
    if (vm.count("help")) {
        std::cout << "Usage: ttesim bench [--quick] [--out DIR] [--case NAME...]\n\n"
                     "Measures how fast the simulator runs on this machine. First the reference: the bare SystemC\n"
                     "kernel's rate of timed notifications of one sc_event from an SC_METHOD. Then every case twice,\n"
                     "with traces off and with a pcap capture on every port, each in a child process of its own\n"
                     "and right after a short reference run (the machine's speed at that moment; the reference of\n"
                     "the ratios is the fastest of all reference runs).\n"
                     "Each is run --repeat times (default 3; "
                  << short_run_repeats << " for a case with a run under " << fixed(short_run_wall_s, 1)
                  << " s) and\n"
                     "the fastest run reported: on a shared machine the same run can take twice as long a minute\n"
                     "later. bench.json keeps every run's time.\n"
                     "Prints one table (wall and CPU seconds, simulated seconds per wall second, kernel delta cycles,\n"
                     "process activations and network calendar events, frame-hops = frames crossing one link,\n"
                     "frame-hops per CPU second and its ratio to the reference, peak RSS, bytes per end system) and\n"
                     "whether the performance targets are met; writes DIR/bench.json (the same figures),\n"
                     "DIR/bench.txt (the table) and the generated scale scenarios under DIR/scenarios/ (run one\n"
                     "with 'ttesim run').\n\n"
                     "A missed target is reported, not an error. Exit code 0 every run completed, 1 a run failed,\n"
                     "2 bad usage (e.g. an unknown case). A full run takes about three minutes; --quick a few seconds.\n\n"
                  << opts << "\nExamples:\n  ttesim bench --out out/bench\n  ttesim bench --quick --case star_sync scale_16\n";
        return exit_ok;
    }
    if (vm.count("list")) {
        for (const auto& c : all_cases)
            std::cout << std::left << std::setw(13) << c.name << std::right << std::setw(7)
                      << fixed(static_cast<double>(c.duration) / ps_per_s, 1) << " s  " << c.about << "\n";
        return exit_ok;
    }
    std::vector<bench_case> cases;
    std::vector<std::string> extra_sets;
    if (vm.count("set")) {
        for (const auto& kv : vm["set"].as<std::vector<std::string>>()) {
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0) {
                std::cerr << "ttesim bench: --set expects key=value, got '" << kv << "'\n";
                return exit_bad_input;
            }
            extra_sets.push_back(kv);
        }
    }
    if (vm.count("case")) {
        for (const auto& n : vm["case"].as<std::vector<std::string>>()) {
            const auto it = std::find_if(all_cases.begin(), all_cases.end(), [&](const bench_case& c) { return c.name == n; });
            if (it == all_cases.end()) {
                std::cerr << "ttesim bench: unknown case '" << n << "' (see ttesim bench --list)\n";
                return exit_bad_input;
            }
            cases.push_back(*it);
        }
    } else if (!vm.count("scenario")) {
        cases = all_cases;
    }
    if (vm.count("scenario")) {
        for (const auto& file : vm["scenario"].as<std::vector<std::string>>()) {
            if (!fs::exists(file)) {
                std::cerr << "ttesim bench: no scenario file '" << file << "'\n";
                return exit_bad_input;
            }
            bench_case c;
            c.name = fs::path(file).stem().string();
            c.scenario = fs::absolute(file).string();
            cases.push_back(c);
        }
    }
    for (auto& c : cases) c.sets.insert(c.sets.end(), extra_sets.begin(), extra_sets.end());

    bench_results b;
    b.quick = vm.count("quick") > 0;
    std::optional<ps_t> duration_override;
    if (vm.count("duration")) {
        const auto d = cosim::parse_time(vm["duration"].as<std::string>(), false);
        if (!d) {
            std::cerr << "ttesim bench: --duration: " << d.error << "\n";
            return exit_bad_input;
        }
        duration_override = *d;
    }
    std::vector<trace_mode> modes;
    const std::string traces = vm["traces"].as<std::string>();
    if (traces == "off" || traces == "both") modes.push_back(trace_mode::off);
    if (traces == "pcap" || traces == "both") modes.push_back(trace_mode::pcap);
    if (modes.empty()) {
        std::cerr << "ttesim bench: --traces must be off, pcap or both, got '" << traces << "'\n";
        return exit_bad_input;
    }
    b.repeat = b.quick ? 1 : 3;
    if (vm.count("repeat")) {
        b.repeat_given = true;
        b.repeat = vm["repeat"].as<int>();
        if (b.repeat < 1 || b.repeat > 100) {
            std::cerr << "ttesim bench: --repeat must be 1..100, got " << b.repeat << "\n";
            return exit_bad_input;
        }
    }
    const auto duration_of = [&](const bench_case& c) {
        return duration_override ? *duration_override : b.quick ? c.quick_duration : c.duration;
    };
    const bool keep_pcap = vm.count("keep-pcap") > 0;
    const std::string out = vm["out"].as<std::string>();
    std::error_code ec;
    fs::create_directories(out + "/scenarios", ec);
    if (ec) throw std::runtime_error("cannot create " + out + "/scenarios: " + ec.message());
    const std::string root = find_source_root();

    // Generated scenarios first, so that every run reads a file (and the user can rerun it).
    std::map<std::string, std::string> files;
    for (const auto& c : cases) {
        const ps_t duration = duration_of(c);
        if (c.scenario.rfind("scale:", 0) == 0) {
            cosim::scale_network_options o;
            o.end_systems = std::stoi(c.scenario.substr(6));
            o.duration = duration;
            const std::string path = out + "/scenarios/" + c.name + ".yaml";
            std::ofstream f(path, std::ios::binary | std::ios::trunc);
            f << cosim::scale_network_yaml(o);
            if (!f) throw std::runtime_error("cannot write " + path);
            files[c.name] = path;
        } else {
            files[c.name] = (fs::path(root) / c.scenario).string();
        }
    }

    // The baseline: what a forked child weighs before it does anything.
    b.baseline_rss_kib = run_in_child([](std::FILE*) {
                             malloc_trim(0);
                             reset_peak_rss();
                             return exit_ok;
                         }).max_rss_kib;
    // The reference, first: about a second of kernel work (a tenth with --quick), the fastest
    // of --repeat runs.
    const std::uint64_t notifications = b.quick ? 2'000'000 : 20'000'000;
    for (int k = 0; k < b.repeat; ++k) {
        std::cerr << "bench: reference (bare kernel)" << of_runs(k, b.repeat) << "\n";
        const std::optional<child_outcome> ref = measure_reference(notifications);
        if (!ref) return exit_failure;
        b.reference_cpu_samples.push_back(number(*ref, "cpu_s"));
        b.first_reference_notifications = count(*ref, "notifications");
        take_reference(b, *ref);
    }

    bool all_ok = true;
    for (const auto& c : cases) {
        const ps_t duration = duration_of(c);
        for (trace_mode mode : modes) {
            run_result best;
            std::vector<double> cpu_samples, wall_samples, reference_before_samples;
            int runs = b.repeat;
            for (int k = 0; k < runs; ++k) {
                std::cerr << "bench: " << c.name << ", traces " << to_string(mode) << ", "
                          << (duration > 0 ? fixed(static_cast<double>(duration) / ps_per_s, 3) + " s simulated"
                                           : std::string("the file's duration"))
                          << of_runs(k, runs) << "\n";
                // A short reference right before the run: the machine's speed at that moment (and
                // one more candidate for the fastest reference).
                const std::optional<child_outcome> ref = measure_reference(notifications / 4);
                if (!ref) return exit_failure;
                run_result r = run_case(c, files[c.name], duration, mode, out + "/pcap/" + c.name, keep_pcap);
                r.reference_before = take_reference(b, *ref);
                cpu_samples.push_back(r.cpu_s);
                wall_samples.push_back(r.wall_s);
                reference_before_samples.push_back(r.reference_before);
                // A failed run is the one reported; otherwise the fastest.
                if (k == 0 || (best.ok && (!r.ok || r.cpu_s < best.cpu_s))) best = r;
                if (!r.ok || r.wall_s > repeat_wall_limit_s) break;
                if (b.extends_short_runs() && r.ok && r.wall_s < short_run_wall_s) runs = short_run_repeats;
            }
            best.cpu_samples = std::move(cpu_samples);
            best.wall_samples = std::move(wall_samples);
            best.reference_before_samples = std::move(reference_before_samples);
            all_ok = all_ok && best.ok;
            b.runs.push_back(std::move(best));
        }
    }
    if (!keep_pcap) fs::remove(out + "/pcap", ec);   // only if empty

    const auto ts = check_targets(b);
    std::ostringstream text;
    print_table(b, text);
    print_targets(ts, b.quick, text);
    std::cout << text.str();
    std::ofstream(out + "/bench.txt", std::ios::binary | std::ios::trunc) << text.str();
    write_json(b, ts, out + "/bench.json");
    std::cout << "written: " << out << "/bench.json, " << out << "/bench.txt\n";
    return all_ok ? exit_ok : exit_failure;
}

} // namespace tte::app
