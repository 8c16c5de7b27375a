// The measured suite: see measured_suite.h and validation/measured/README.md.
#include "cosim/app/measured_suite.h"

#include "cosim/app/child_runs.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "cosim/scenario/loader.h"
#include "cosim/scenario/units.h"
#include "traces/delay_extractor.h"
#include "traces/plot/svg_plot.h"

namespace fs = std::filesystem;

namespace tte::app {
namespace {

struct config {
    std::string title;
    std::string live;        // script, absolute
    std::string scenario;    // equivalent scenario, absolute
    std::vector<std::uint32_t> sizes;
    unsigned frames_per_size = 0;
    ps_t period = 0, offset = 0;
    std::uint32_t calibrate_at = 0;
    double slope_tolerance = 0, mean_tolerance = 0;   // fractions
};

std::string where(const YAML::Node& n, const std::string& file) {
    const auto m = n.Mark();
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

[[noreturn]] void bad(const YAML::Node& n, const std::string& file, const std::string& what) {
    throw std::invalid_argument(where(n, file) + what);
}

YAML::Node need(const YAML::Node& root, const char* key, const std::string& file) {
    if (!root[key]) bad(root, file, std::string("a measured suite needs '") + key + "'");
    return root[key];
}

config load_config(const std::string& dir) {
    const std::string file = dir + "/suite.yaml";
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
        throw std::invalid_argument(file + ": " + e.what());
    }
    config c;
    c.title = root["title"] ? root["title"].as<std::string>() : "measured";
    for (auto [key, out] : {std::pair<const char*, std::string*>{"live", &c.live}, {"scenario", &c.scenario}}) {
        const YAML::Node n = need(root, key, file);
        const fs::path p = fs::path(dir) / n.as<std::string>();
        if (!fs::exists(p)) bad(n, file, std::string(key) + ": " + p.string() + " not found");
        *out = fs::absolute(p).lexically_normal().string();
    }
    const YAML::Node sizes = need(root, "sizes", file);
    if (!sizes.IsSequence() || sizes.size() < 2) bad(sizes, file, "sizes: a list of at least two frame sizes");
    for (const auto& s : sizes) {
        const auto v = cosim::parse_size(s.as<std::string>());
        if (!v || *v < min_frame_bytes || *v > max_frame_bytes)
            bad(s, file, "sizes: '" + s.as<std::string>() + "' is not a frame size 64 B .. 1518 B");
        if (!c.sizes.empty() && *v <= c.sizes.back()) bad(s, file, "sizes: must be increasing");
        c.sizes.push_back(static_cast<std::uint32_t>(*v));
    }
    const YAML::Node frames = need(root, "frames_per_size", file);
    const auto f = cosim::parse_integer(frames.as<std::string>());
    if (!f || *f < 10 || *f > 100000) bad(frames, file, "frames_per_size: an integer 10 .. 100000");
    c.frames_per_size = static_cast<unsigned>(*f);
    for (auto [key, out] : {std::pair<const char*, ps_t*>{"period", &c.period}, {"offset", &c.offset}}) {
        const YAML::Node n = need(root, key, file);
        const auto t = cosim::parse_time(n.as<std::string>());
        if (!t) bad(n, file, std::string(key) + ": " + t.error);
        if (*t % ps_per_us != 0) bad(n, file, std::string(key) + ": a whole number of microseconds");
        *out = *t;
    }
    if (c.period <= 0 || c.offset >= c.period) bad(root, file, "offset must lie inside the period");
    const YAML::Node cal = need(root, "calibrate_at", file);
    const auto cs = cosim::parse_size(cal.as<std::string>());
    if (!cs || std::find(c.sizes.begin(), c.sizes.end(), *cs) == c.sizes.end())
        bad(cal, file, "calibrate_at: one of the sizes");
    c.calibrate_at = static_cast<std::uint32_t>(*cs);
    for (auto [key, out] :
         {std::pair<const char*, double*>{"slope_tolerance", &c.slope_tolerance}, {"mean_tolerance", &c.mean_tolerance}}) {
        const YAML::Node n = need(root, key, file);
        const auto p = cosim::parse_percent(n.as<std::string>());
        if (!p) bad(n, file, std::string(key) + ": " + p.error);
        *out = static_cast<double>(*p) / 1e6;
    }
    return c;
}

// Runs args[0] with its output into `log`; returns the exit status (128 + signal if killed).
int run_child(const std::vector<std::string>& args, const std::string& log) { return run_logged(args, log); }

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// "1ms" / "100us" as live.sh takes them.
std::string shell_time(ps_t t) {
    if (t % ps_per_ms == 0) return std::to_string(t / ps_per_ms) + "ms";
    return std::to_string(t / ps_per_us) + "us";
}

std::string ps_text(ps_t t) { return std::to_string(t) + " ps"; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct size_stats {
    std::uint64_t count = 0;
    long double mean = 0;   // ps
    ps_t p99 = 0;
    std::vector<ps_t> samples;
};

// Per size (= VL id) of class `cls`, each delay plus `add(size)`.
template <typename Add>
std::map<std::uint32_t, size_stats> per_size(const traces::delay_report& r, traffic_class cls,
                                             const std::vector<std::uint32_t>& sizes, Add add) {
    std::map<std::uint32_t, size_stats> out;
    for (std::uint32_t s : sizes) {
        const traces::delay_flow* f = r.find(cls, static_cast<std::uint16_t>(s));
        if (!f || f->count == 0) continue;
        traces::delay_flow g = *f;
        for (ps_t& d : g.samples) d += add(s);
        size_stats st;
        st.count = g.count;
        st.mean = g.mean_ps() + static_cast<long double>(add(s));
        st.p99 = g.quantile(0.99);
        st.samples = std::move(g.samples);
        out[s] = std::move(st);
    }
    return out;
}

// Least-squares slope of mean delay (ps) against size (B): ps per byte.
double slope(const std::map<std::uint32_t, size_stats>& m) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [s, st] : m) {
        const double x = s, y = static_cast<double>(st.mean);
        n += 1;
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const double den = n * sxx - sx * sx;
    return den > 0 ? (n * sxy - sx * sy) / den : 0;
}

std::string us(long double ps, int decimals = 2) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*Lf", decimals, ps / 1e6L);
    return b;
}

std::string pct(double f) {
    char b[32];
    std::snprintf(b, sizeof b, "%+.1f %%", f * 100);
    return b;
}

// The RC VLs of the equivalent scenario: one per size, produced at the live sender's slots.
std::string vl_list(const config& c) {
    const ps_t every = c.period * static_cast<ps_t>(c.sizes.size());
    std::string s = "[";
    for (std::size_t i = 0; i < c.sizes.size(); ++i) {
        s += std::string(i ? ", " : "") + "{ id: " + std::to_string(c.sizes[i]) + ", class: RC, from: sender, to: receiver, size: " +
             std::to_string(c.sizes[i]) + " B, bag: " + ps_text(every / 2) + ", jitter: " + ps_text(every / 4) +
             ", interval: " + ps_text(every) + ", start: " + ps_text(static_cast<ps_t>(i) * c.period + c.offset) + " }";
    }
    return s + "]";
}

// Histogram of `v` over [lo, hi) in `bins` bins, as a fraction of v.size() per bin, drawn as
// steps: x = bin edges (bins + 1 values, the last repeating the last bin), y = fractions.
// Samples beyond hi count in the last bin, so the tail stays visible.
plot::series histogram(const std::string& label, const std::vector<ps_t>& v, double lo, double hi, int bins) {
    plot::series s;
    s.label = label;
    s.style = plot::series::style::steps;
    std::vector<double> count(static_cast<std::size_t>(bins), 0.0);
    for (ps_t d : v) {
        const double x = static_cast<double>(d) / 1e6;
        int b = static_cast<int>(std::floor((x - lo) / (hi - lo) * bins));
        b = std::clamp(b, 0, bins - 1);
        count[static_cast<std::size_t>(b)] += 1;
    }
    for (int b = 0; b <= bins; ++b) {
        s.x.push_back(lo + (hi - lo) * b / bins);
        const double c = count[static_cast<std::size_t>(std::min(b, bins - 1))];
        s.y.push_back(v.empty() ? 0 : c / static_cast<double>(v.size()));
    }
    return s;
}

struct figures {
    std::string delay_vs_size;              // relative to the report
    std::vector<std::pair<std::uint32_t, std::string>> histograms;
};

figures write_figures(const config& c, const std::string& dir, const std::string& rel,
                      const std::map<std::uint32_t, size_stats>& live, const std::map<std::uint32_t, size_stats>& sim,
                      std::uint64_t rate_bps, ps_t switch_latency, ps_t propagation) {
    figures f;
    plot::chart ch;
    ch.title = "TT delay vs frame size under best-effort flood (cf. paper Fig. 6)";
    ch.x.label = "frame size [B]";
    ch.y.label = "delay from the send stamp to the receiver [us]";
    ch.y.min = 0;
    plot::series m{"measured mean", {}, {}, plot::series::style::points, "", false};
    plot::series m99{"measured p99", {}, {}, plot::series::style::line, "", true};
    plot::series s{"simulated mean (calibrated at " + std::to_string(c.calibrate_at) + " B)", {}, {},
                   plot::series::style::line, "", false};
    // The network alone (no software latency): store and forward without waiting, and with the
    // worst wait of one maximum frame at each of the two transmitting ports.
    plot::series floor_{"analytical, network only: 2 x (wire + prop) + switch latency", {}, {},
                        plot::series::style::line, "#777777", true};
    plot::series bound{"analytical, network only: + 1 maximum frame per port", {}, {}, plot::series::style::line,
                       "#aaaaaa", true};
    for (std::uint32_t size : c.sizes) {
        if (auto it = live.find(size); it != live.end()) {
            m.x.push_back(size);
            m.y.push_back(static_cast<double>(it->second.mean) / 1e6);
            m99.x.push_back(size);
            m99.y.push_back(static_cast<double>(it->second.p99) / 1e6);
        }
        if (auto it = sim.find(size); it != sim.end()) {
            s.x.push_back(size);
            s.y.push_back(static_cast<double>(it->second.mean) / 1e6);
        }
        const ps_t fl = 2 * (frame_wire_time(size, rate_bps) + propagation) + switch_latency;
        floor_.x.push_back(size);
        floor_.y.push_back(static_cast<double>(fl) / 1e6);
        bound.x.push_back(size);
        bound.y.push_back(static_cast<double>(fl + 2 * frame_slot_time(max_frame_bytes, rate_bps)) / 1e6);
    }
    ch.series = {m, m99, s, floor_, bound};
    ch.markers.push_back({plot::marker::vertical, static_cast<double>(c.calibrate_at), "calibration"});
    plot::write_svg(ch, dir + "/delay_vs_size.svg");
    f.delay_vs_size = rel + "/delay_vs_size.svg";

    fs::create_directories(dir + "/histograms");
    for (std::uint32_t size : c.sizes) {
        const auto l = live.find(size);
        const auto m2 = sim.find(size);
        if (l == live.end() && m2 == sim.end()) continue;
        // Range: the smallest sample to the larger 99.5th percentile of the two (outliers of
        // the live machine would squash the picture otherwise; they land in the last bin).
        std::vector<ps_t> all;
        double hi = 0;
        for (const auto* st : {l == live.end() ? nullptr : &l->second, m2 == sim.end() ? nullptr : &m2->second}) {
            if (!st) continue;
            all.insert(all.end(), st->samples.begin(), st->samples.end());
            std::vector<ps_t> v = st->samples;
            const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(0.995 * v.size())) - 1);
            std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
            hi = std::max(hi, static_cast<double>(v[k]) / 1e6);
        }
        const double lo = static_cast<double>(*std::min_element(all.begin(), all.end())) / 1e6;
        if (!(hi > lo)) hi = lo + 1;
        plot::chart h;
        h.title = "Delay histogram, VL " + std::to_string(size) + " (" + std::to_string(size) + " B frames)";
        h.x.label = "delay [us] (last bin: everything above the 99.5th percentile)";
        h.y.label = "fraction of frames per bin";
        h.y.min = 0;
        if (l != live.end()) h.series.push_back(histogram("measured (" + std::to_string(l->second.count) + " frames)",
                                                          l->second.samples, lo, hi, 60));
        if (m2 != sim.end()) h.series.push_back(histogram("simulated (" + std::to_string(m2->second.count) + " frames)",
                                                          m2->second.samples, lo, hi, 60));
        const std::string name = "histograms/vl_" + std::to_string(size) + ".svg";
        plot::write_svg(h, dir + "/" + name);
        f.histograms.push_back({size, rel + "/" + name});
    }
    return f;
}

struct sim_run {
    int status = -1;
    std::map<std::uint32_t, size_stats> stats;
    std::string dir;
};

sim_run simulate(const config& c, const std::string& self, const std::string& dir, ps_t base, std::uint64_t rate_bps) {
    sim_run r;
    r.dir = dir;
    fs::create_directories(dir);
    const ps_t duration = c.period * static_cast<ps_t>(c.sizes.size() * c.frames_per_size) + 50 * ps_per_ms;
    const std::vector<std::string> args = {self, "run", c.scenario, "--quiet", "--out", dir, "--duration",
                                           ps_text(duration), "--set", "network.virtual_links=" + vl_list(c),
                                           "--set", "network.devices.sender.software_latency.base=" + ps_text(base),
                                           "--set", "traces.pcap=[receiver]"};
    {
        std::ofstream cmd(dir + "/command.txt");
        for (const auto& a : args) cmd << "'" << a << "' ";
        cmd << "\n";
    }
    r.status = run_child(args, dir + "/run.log");
    if (r.status != 0) return r;
    // The simulator's capture stamps the first bit; the live receiver sees a frame when its
    // shaper releases it, i.e. when its last bit would have been sent: add the wire time.
    const auto rep = traces::extract_send_delays_from_file(dir + "/receiver.pcap");
    r.stats = per_size(rep, traffic_class::rc, c.sizes,
                       [&](std::uint32_t s) { return frame_wire_time(s, rate_bps); });
    return r;
}

} // namespace

void check_measured_suite(const std::string& dir) { (void)load_config(dir); }

bool is_measured_suite(const std::string& dir) {
    try {
        const YAML::Node root = YAML::LoadFile(dir + "/suite.yaml");
        return root["kind"] && root["kind"].as<std::string>() == "measured";
    } catch (const YAML::Exception&) {
        return false;   // the regular loader reports the problem
    }
}

measured_outcome run_measured_suite(const std::string& name, const std::string& dir, const std::string& out,
                                    const std::string& self, std::ostream& console) {
    const config c = load_config(dir);
    measured_outcome o;
    std::ostringstream md;
    md << "## Suite `" << name << "`: " << c.title << "\n\n"
       << "See `" << dir << "/README.md` for the live network, the equivalent scenario and the checks.\n\n";
    console << "suite " << name << ": " << c.title << "\n";
    const std::string base_dir = out + "/" + name;
    const std::string live_dir = base_dir + "/live";
    fs::create_directories(live_dir);

    // The equivalent scenario, for the rates and the analytical curve.
    const auto loaded = cosim::load_scenario_file(c.scenario);
    if (!loaded.ok()) throw std::invalid_argument(c.scenario + ": " + loaded.errors.front().to_string());
    const cosim::scenario& eq = *loaded.value;
    const cosim::link_config* last = nullptr;
    for (const auto& l : eq.network.links)
        if (l.a == "receiver" || l.b == "receiver") last = &l;
    if (!last || !eq.find_device("bridge") || !eq.find_device("sender"))
        throw std::invalid_argument(c.scenario + ": needs devices sender, bridge and receiver");
    const std::uint64_t rate = last->rate_bps;

    // 1. The live network.
    std::string sizes;
    for (std::uint32_t s : c.sizes) sizes += (sizes.empty() ? "" : ",") + std::to_string(s);
    const auto t_live = std::chrono::steady_clock::now();
    const std::string bin = fs::path(self).parent_path().string();
    const int live_rc = run_child({c.live, "--bin", bin, "--out", live_dir, "--sizes", sizes, "--count",
                                   std::to_string(c.frames_per_size * c.sizes.size()), "--period", shell_time(c.period),
                                   "--offset", shell_time(c.offset)},
                                  live_dir + "/live.log");
    const double live_s = seconds_since(t_live);
    if (live_rc == 3) {
        std::string reason = "the live network cannot run here";
        std::istringstream log(read_text(live_dir + "/live.log"));
        for (std::string l; std::getline(log, l);)
            if (l.rfind("skipped: ", 0) == 0) reason = l.substr(9);
        console << "  SKIPPED: " << reason << " (nothing was measured, so nothing is compared)\n\n";
        md << "**Skipped:** " << reason << ". Nothing was measured, so nothing is compared.\n\n";
        o.status = suite_status::skipped;
        o.markdown = md.str();
        return o;
    }
    if (live_rc != 0) {
        console << "  FAIL: the live network failed (exit " << live_rc << "), see " << live_dir << "/live.log\n\n";
        md << "**FAIL:** the live network failed (exit " << live_rc << "), see `" << live_dir << "/live.log`.\n\n";
        o.markdown = md.str();
        return o;
    }
    const auto live =
        per_size(traces::extract_send_delays_from_file(live_dir + "/rx.pcap"), traffic_class::tt, c.sizes,
                 [](std::uint32_t) { return ps_t{0}; });

    // 2. Simulate, calibrate the base at one size, simulate again.
    const auto t_sim = std::chrono::steady_clock::now();
    const sim_run raw = simulate(c, self, base_dir + "/sim_uncalibrated", 0, rate);
    std::string problem;
    ps_t base = 0;
    sim_run cal;
    if (raw.status != 0) {
        problem = "simulation failed (exit " + std::to_string(raw.status) + "), see " + raw.dir + "/run.log";
    } else if (!live.count(c.calibrate_at) || !raw.stats.count(c.calibrate_at)) {
        problem = "no " + std::to_string(c.calibrate_at) + " B frames to calibrate with";
    } else {
        const long double diff = live.at(c.calibrate_at).mean - raw.stats.at(c.calibrate_at).mean;
        base = std::max<ps_t>(0, static_cast<ps_t>(std::llround(diff / 1000.0L)) * 1000);   // whole ns
        cal = simulate(c, self, base_dir + "/sim", base, rate);
        if (cal.status != 0)
            problem = "simulation failed (exit " + std::to_string(cal.status) + "), see " + cal.dir + "/run.log";
    }
    const double sim_s = seconds_since(t_sim);
    if (!problem.empty()) {
        console << "  FAIL: " << problem << "\n\n";
        md << "**FAIL:** " << problem << ".\n\n";
        o.markdown = md.str();
        return o;
    }

    // 3. Table and checks.
    bool ok = true;
    char line[512];
    std::snprintf(line, sizeof line, "  %6s %7s %14s %14s %15s %14s %9s  %s\n", "size", "frames", "measured_mean",
                  "measured_p99", "simulated_mean", "simulated_p99", "error", "result");
    console << line;
    md << "Calibrated software-latency base: **" << us(base, 3) << " us** (measured mean − simulated mean at "
       << c.calibrate_at << " B, simulated with base 0). Delays are from the sender's stamp to the receiver's capture, in us.\n\n"
       << "| size | frames | measured mean | measured p99 | simulated mean | simulated p99 | error | check |\n"
       << "|---:|---:|---:|---:|---:|---:|---:|---|\n";
    for (std::uint32_t s : c.sizes) {
        const auto l = live.find(s);
        const auto m = cal.stats.find(s);
        std::string verdict = "-";
        std::string err = "-";
        if (l == live.end() || m == cal.stats.end()) {
            verdict = "FAIL (no frames)";
            ok = false;
        } else {
            const double e = static_cast<double>((m->second.mean - l->second.mean) / l->second.mean);
            err = pct(e);
            if (s == c.calibrate_at) verdict = "calibration";
            else if (s < c.calibrate_at) verdict = "not checked";
            else {
                const bool pass = std::fabs(e) <= c.mean_tolerance;
                verdict = pass ? "PASS" : "FAIL";
                ok = ok && pass;
            }
        }
        const auto cell = [](const auto& map, std::uint32_t k, bool p99) {
            const auto it = map.find(k);
            if (it == map.end()) return std::string("-");
            return p99 ? us(it->second.p99) : us(it->second.mean);
        };
        const std::string frames = l == live.end() ? "0" : std::to_string(l->second.count);
        std::snprintf(line, sizeof line, "  %6u %7s %14s %14s %15s %14s %9s  %s\n", s, frames.c_str(),
                      cell(live, s, false).c_str(), cell(live, s, true).c_str(), cell(cal.stats, s, false).c_str(),
                      cell(cal.stats, s, true).c_str(), err.c_str(), verdict.c_str());
        console << line;
        md << "| " << s << " | " << frames << " | " << cell(live, s, false) << " | " << cell(live, s, true) << " | "
           << cell(cal.stats, s, false) << " | " << cell(cal.stats, s, true) << " | " << err << " | "
           << (verdict == "FAIL" ? "**FAIL**" : verdict) << " |\n";
    }
    const double ms = slope(live), ss = slope(cal.stats);
    const double slope_err = ms != 0 ? (ss - ms) / ms : 1.0;
    const bool slope_ok = std::fabs(slope_err) <= c.slope_tolerance;
    ok = ok && slope_ok;
    char sl[256];
    std::snprintf(sl, sizeof sl, "slope (least squares of the means): measured %.1f ns/B, simulated %.1f ns/B, error %s, "
                  "tolerance %.0f %%: %s", ms / 1000, ss / 1000, pct(slope_err).c_str(), c.slope_tolerance * 100,
                  slope_ok ? "PASS" : "FAIL");
    char tol[128];
    std::snprintf(tol, sizeof tol, "means above %u B within %.0f %%", c.calibrate_at, c.mean_tolerance * 100);
    console << "  " << sl << "\n  calibrated base " << us(base, 3) << " us; " << tol << "; live " << std::fixed
            << std::setprecision(1) << live_s << " s, simulation " << sim_s << " s\n";
    md << "\n" << sl << ".\n\nCheck: " << tol << ". Run times: live network " << std::fixed << std::setprecision(1)
       << live_s << " s, simulation " << sim_s << " s. Live set-up and counters: `" << live_dir << "/setup.txt`.\n\n";

    // 4. Figures.
    const ps_t sw = eq.find_device("bridge")->technology_latency;
    const figures f = write_figures(c, base_dir, name, live, cal.stats, rate, sw, last->propagation);
    md << "![delay vs frame size](" << f.delay_vs_size << ")\n\nDelay histograms per VL (frame size):";
    for (const auto& [s, path] : f.histograms) md << " [" << s << " B](" << path << ")";
    md << "\n\n" << (ok ? "All checks pass.\n\n" : "Some checks FAIL.\n\n");
    console << "  " << (ok ? "all checks pass" : "some checks FAIL") << "\n\n";
    o.status = ok ? suite_status::passed : suite_status::failed;
    o.markdown = md.str();
    return o;
}

} // namespace tte::app
