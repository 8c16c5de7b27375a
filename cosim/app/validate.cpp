// ttesim validate: see validate.h and validation/README.md.
#include "cosim/app/validate.h"

#include "cosim/app/child_runs.h"
#include "cosim/app/command_line.h"
#include "cosim/app/measured_suite.h"

#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>

#include "cosim/scenario/units.h"
#include "traces/delay_extractor.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;

namespace tte::app {
namespace {


struct bad_suite : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One simulator run: what `ttesim run` is called with.
struct run_spec {
    std::string scenario;                 // absolute path
    std::string duration;                 // empty: the file's
    std::vector<std::string> sets;        // key=value
    std::string dir;                      // output directory (set when scheduled)
    int status = -1;                      // exit status of the child
    std::string key() const {
        std::string k = scenario + "\n" + duration;
        for (const auto& s : sets) k += "\n" + s;
        return k;
    }
};

enum class check_kind { equal, at_most, at_least };

// Filters of a `drops` case (drops.csv rows) and of a `sync` case (sync.csv rows).
struct drop_filter {
    std::optional<std::string> reason, device, port, cls, fault;   // fault "*": any fault
    std::optional<std::uint16_t> vl;
    std::optional<ps_t> from, until;   // time window [from, until]
};
struct sync_query {
    std::vector<std::string> devices;   // empty: every device
    ps_t from = 0;                      // rows at or after this instant
};

struct test_case {
    std::string name;
    std::string fault;            // faults matrix: the fault the row is about
    std::string measure;          // latency | pcap_delay | send_stamp | drops | sync
    traffic_class cls = traffic_class::tt;
    std::uint16_t vl = 0;
    std::string destination;      // latency: destination device
    std::string from, to;         // pcap_delay: capture points; send_stamp: `to` only
    std::string stat;             // min | mean | max | jitter | count; sync: see sync_stats
    bool is_count = false;
    drop_filter drops;
    sync_query sync;
    long double expected = 0;     // ps, or a count
    long double tolerance = 0;
    check_kind check = check_kind::equal;
    std::string source;           // where the expected value comes from
    std::size_t run = 0, minus_run = 0;   // indices into the run list
    bool has_minus = false;
    // results
    bool ok = false;
    bool have_value = false;
    long double simulated = 0;
    std::string note;
};

struct suite {
    std::string name, title, dir;
    bool matrix = false;          // `kind: faults`: printed as fault, expected, observed, result
    std::vector<test_case> cases;
};

// sync measures: counts, except the times.
const std::vector<std::string> sync_stats{"restarts", "unsynchronised_at_end", "worst_precision", "largest_correction",
                                          "stable_after"};
bool sync_stat_is_count(const std::string& s) { return s == "restarts" || s == "unsynchronised_at_end"; }

std::string at(const YAML::Node& n, const std::string& file) {
    const auto m = n.Mark();
    return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": ";
}

std::string required(const YAML::Node& c, const char* key, const std::string& file) {
    if (!c[key] || !c[key].IsScalar()) throw bad_suite(at(c, file) + "case needs '" + key + "'");
    return c[key].as<std::string>();
}

traffic_class class_of(const std::string& s, const YAML::Node& n, const std::string& file) {
    if (s == "TT") return traffic_class::tt;
    if (s == "RC") return traffic_class::rc;
    if (s == "BE") return traffic_class::be;
    throw bad_suite(at(n, file) + "class must be TT, RC or BE, got '" + s + "'");
}

long double value_of(const YAML::Node& n, bool is_count, const std::string& file, const char* what) {
    const std::string text = n.as<std::string>();
    if (is_count) {
        const auto v = cosim::parse_integer(text);
        if (!v) throw bad_suite(at(n, file) + what + ": " + v.error);
        return static_cast<long double>(*v);
    }
    const auto v = cosim::parse_time(text, true);
    if (!v) throw bad_suite(at(n, file) + what + ": " + v.error);
    return static_cast<long double>(*v);
}

std::size_t add_run(std::vector<run_spec>& runs, std::map<std::string, std::size_t>& index, run_spec r) {
    const auto it = index.find(r.key());
    if (it != index.end()) return it->second;
    runs.push_back(r);
    index.emplace(r.key(), runs.size() - 1);
    return runs.size() - 1;
}

suite load_suite(const std::string& name, const std::string& dir, std::vector<run_spec>& runs,
                 std::map<std::string, std::size_t>& index) {
    const std::string file = dir + "/suite.yaml";
    YAML::Node root;
    try {
        root = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
        throw bad_suite(file + ": " + e.what());
    }
    suite s;
    s.name = name;
    s.dir = dir;
    s.title = root["title"] ? root["title"].as<std::string>() : name;
    s.matrix = root["kind"] && root["kind"].as<std::string>() == "faults";
    const YAML::Node cases = root["cases"];
    if (!cases || !cases.IsSequence() || cases.size() == 0) throw bad_suite(file + ": 'cases' must be a non-empty list");
    for (const auto& c : cases) {
        test_case t;
        t.name = required(c, "name", file);
        t.measure = required(c, "measure", file);
        if (t.measure != "latency" && t.measure != "pcap_delay" && t.measure != "send_stamp" && t.measure != "drops" &&
            t.measure != "sync")
            throw bad_suite(at(c, file) + "measure must be latency, pcap_delay, send_stamp, drops or sync");
        if (c["fault"]) t.fault = c["fault"].as<std::string>();
        const auto time_of = [&](const char* key) {
            const auto v = cosim::parse_time(c[key].as<std::string>(), false);
            if (!v) throw bad_suite(at(c[key], file) + key + ": " + v.error);
            return *v;
        };
        if (t.measure == "drops") {
            // Every row of drops.csv that matches all the given filters.
            t.stat = "count";
            t.is_count = true;
            for (const char* key : {"reason", "device", "port", "class", "caused_by"})
                if (c[key]) {
                    const std::string v = c[key].as<std::string>();
                    if (std::string(key) == "reason") t.drops.reason = v;
                    else if (std::string(key) == "device") t.drops.device = v;
                    else if (std::string(key) == "port") t.drops.port = v;
                    else if (std::string(key) == "class") t.drops.cls = v;
                    else t.drops.fault = v;
                }
            if (c["vl"]) {
                const auto vl = cosim::parse_integer(c["vl"].as<std::string>());
                if (!vl || *vl > 0xffff) throw bad_suite(at(c["vl"], file) + "vl: not a 16-bit integer");
                t.drops.vl = static_cast<std::uint16_t>(*vl);
            }
            if (c["from"]) t.drops.from = time_of("from");
            if (c["until"]) t.drops.until = time_of("until");
        } else if (t.measure == "sync") {
            t.stat = required(c, "stat", file);
            if (std::find(sync_stats.begin(), sync_stats.end(), t.stat) == sync_stats.end())
                throw bad_suite(at(c, file) + "a sync stat is restarts, unsynchronised_at_end, worst_precision, "
                                              "largest_correction or stable_after");
            t.is_count = sync_stat_is_count(t.stat);
            if (c["devices"]) for (const auto& d : c["devices"]) t.sync.devices.push_back(d.as<std::string>());
            if (c["device"]) t.sync.devices.push_back(c["device"].as<std::string>());
            if (c["from"]) t.sync.from = time_of("from");
            if (t.stat == "stable_after" && (t.sync.devices.size() != 1 || !c["from"]))
                throw bad_suite(at(c, file) + "stable_after needs one 'device' and 'from' (the instant it counts from)");
        } else {
            t.cls = class_of(required(c, "class", file), c, file);
            const auto vl = cosim::parse_integer(required(c, "vl", file));
            if (!vl || *vl > 0xffff) throw bad_suite(at(c["vl"], file) + "vl: not a 16-bit integer");
            t.vl = static_cast<std::uint16_t>(*vl);
            t.stat = required(c, "stat", file);
            if (t.stat != "min" && t.stat != "mean" && t.stat != "max" && t.stat != "jitter" && t.stat != "count")
                throw bad_suite(at(c, file) + "stat must be min, mean, max, jitter or count");
            t.is_count = t.stat == "count";
        }
        t.expected = value_of(c["expected"] ? c["expected"] : YAML::Node(), t.is_count, file, "expected");
        t.tolerance = c["tolerance"] ? value_of(c["tolerance"], t.is_count, file, "tolerance") : 0;
        const std::string check = c["check"] ? c["check"].as<std::string>() : "equal";
        if (check == "equal") t.check = check_kind::equal;
        else if (check == "at_most") t.check = check_kind::at_most;
        else if (check == "at_least") t.check = check_kind::at_least;
        else throw bad_suite(at(c, file) + "check must be equal, at_most or at_least");
        t.source = c["source"] ? c["source"].as<std::string>() : "";
        if (s.matrix && (t.fault.empty() || t.source.empty()))
            throw bad_suite(at(c, file) + "a faults case names its 'fault' and the 'source' of its expectation");

        run_spec r;
        const fs::path scen = fs::path(dir) / required(c, "scenario", file);
        if (!fs::exists(scen)) throw bad_suite(at(c, file) + "scenario " + scen.string() + " not found");
        r.scenario = fs::absolute(scen).lexically_normal().string();
        if (c["duration"]) r.duration = c["duration"].as<std::string>();
        if (c["set"]) for (const auto& kv : c["set"]) r.sets.push_back(kv.as<std::string>());
        if (t.measure == "latency") {
            t.destination = required(c, "destination", file);
            r.sets.push_back("traces.pcap=[]");   // latency.csv is all we need
        } else if (t.measure == "drops" || t.measure == "sync") {
            r.sets.push_back("traces.pcap=[]");   // drops.csv / sync.csv; the same run as a latency case
        } else if (t.measure == "pcap_delay") {
            t.from = required(c, "from", file);
            t.to = required(c, "to", file);
            r.sets.push_back("traces.pcap=[" + t.from + ", " + t.to + "]");
        } else {
            t.to = required(c, "to", file);
            r.sets.push_back("traces.pcap=[" + t.to + "]");
        }
        t.run = add_run(runs, index, r);
        if (c["minus"]) {
            run_spec m = r;
            m.sets.pop_back();
            if (c["minus"]["set"]) for (const auto& kv : c["minus"]["set"]) m.sets.push_back(kv.as<std::string>());
            m.sets.push_back(r.sets.back());
            t.has_minus = true;
            t.minus_run = add_run(runs, index, m);
        }
        s.cases.push_back(t);
    }
    return s;
}

// Runs every spec as `self run ...` children, `jobs` at a time (child_runs.h).
void execute(std::vector<run_spec>& runs, const std::string& self, unsigned jobs) {
    std::vector<child_run> children;
    for (const run_spec& r : runs) children.push_back({r.scenario, r.dir, r.duration, r.sets});
    run_children(children, self, jobs);
    for (std::size_t i = 0; i < runs.size(); ++i) runs[i].status = children[i].status;
}

// The first `n` comma-separated fields of a CSV line; the last one keeps the rest of the line.
std::vector<std::string> fields(const std::string& line, std::size_t n) {
    std::vector<std::string> f;
    std::size_t start = 0;
    while (f.size() + 1 < n) {
        const auto comma = line.find(',', start);
        if (comma == std::string::npos) break;
        f.push_back(line.substr(start, comma - start));
        start = comma + 1;
    }
    f.push_back(line.substr(start));
    return f;
}

// drops: the rows of drops.csv (time_ps,device,port,event,class,vl,seq,reason,fault) that
// pass every filter of the case.
bool count_drops(const test_case& t, const run_spec& r, long double& value, std::string& why) {
    std::ifstream in(r.dir + "/drops.csv");
    std::string line;
    if (!std::getline(in, line) || line != "time_ps,device,port,event,class,vl,seq,reason,fault") {
        why = "no drops.csv with the expected header in " + r.dir;
        return false;
    }
    const drop_filter& q = t.drops;
    std::uint64_t n = 0;
    while (std::getline(in, line)) {
        const auto f = fields(line, 9);
        if (f.size() != 9 || f[3] != "drop") continue;
        const ps_t when = std::stoll(f[0]);
        if ((q.from && when < *q.from) || (q.until && when > *q.until)) continue;
        if ((q.device && f[1] != *q.device) || (q.port && f[2] != *q.port) || (q.cls && f[4] != *q.cls) ||
            (q.reason && f[7] != *q.reason) || (q.vl && f[5] != std::to_string(*q.vl)))
            continue;
        if (q.fault && (*q.fault == "*" ? f[8].empty() : f[8] != *q.fault)) continue;
        ++n;
    }
    value = static_cast<long double>(n);
    return true;
}

// sync: a figure of sync.csv (time_ps,device,event,from,to,value_ps,reason).
bool sync_figure(const test_case& t, const run_spec& r, long double& value, std::string& why) {
    std::ifstream in(r.dir + "/sync.csv");
    std::string line;
    if (!std::getline(in, line) || line.rfind("time_ps,device,event,from,to,value_ps,reason", 0) != 0) {
        why = "no sync.csv in " + r.dir + " (does the scenario set traces.sync?)";
        return false;
    }
    const auto wanted = [&](const std::string& d) {
        return t.sync.devices.empty() || std::find(t.sync.devices.begin(), t.sync.devices.end(), d) != t.sync.devices.end();
    };
    const auto up = [](const std::string& s) { return s == "SYNC" || s == "STABLE"; };
    struct dev_state {
        std::string state = "INIT";
        ps_t synchronised_since = -1;
    };
    std::map<std::string, dev_state> devs;
    long double result = 0;
    bool found = false;
    while (std::getline(in, line)) {
        const auto f = fields(line, 7);
        if (f.size() != 7) continue;
        const ps_t when = std::stoll(f[0]);
        const std::string& dev = f[1];
        const std::string& event = f[2];
        if (event == "state") {
            dev_state& d = devs[dev];
            if (up(f[4]) && !up(f[3])) d.synchronised_since = when;
            d.state = f[4];
            if (!wanted(dev) || when < t.sync.from) continue;
            const bool was_up = f[3] == "SYNC" || f[3] == "STABLE" || f[3] == "TENTATIVE_SYNC";
            if (t.stat == "restarts" && was_up && (f[4] == "INTEGRATE" || f[4] == "UNSYNC")) result += 1;
            if (t.stat == "stable_after" && !found && f[4] == "STABLE") {
                result = static_cast<long double>(when - t.sync.from);
                found = true;
            }
        } else if (event == "clock" && t.stat == "largest_correction") {
            const dev_state& d = devs[dev];
            // A correction: a step while synchronised, not the adoption step at the instant of entry.
            if (wanted(dev) && when >= t.sync.from && up(d.state) && when > d.synchronised_since)
                result = std::max(result, std::fabs(static_cast<long double>(std::stoll(f[5]))));
        } else if (event == "precision" && t.stat == "worst_precision" && when >= t.sync.from) {
            result = std::max(result, static_cast<long double>(std::stoll(f[5])));
        }
    }
    if (t.stat == "unsynchronised_at_end") {
        for (const auto& [name, d] : devs)
            if (wanted(name) && !up(d.state)) result += 1;
        for (const auto& name : t.sync.devices)
            if (!devs.count(name)) {
                why = "no state of '" + name + "' in " + r.dir + "/sync.csv";
                return false;
            }
    }
    if (t.stat == "stable_after" && !found) {
        why = t.sync.devices.front() + " never STABLE after " + std::to_string(t.sync.from) + " ps";
        return false;
    }
    value = result;
    return true;
}

// The case's value in one run; false with `why` when it cannot be had.
bool measure(const test_case& t, const run_spec& r, long double& value, std::string& why) {
    if (r.status != 0) {
        why = "run failed (exit " + std::to_string(r.status) + "), see " + r.dir + "/run.log";
        return false;
    }
    if (t.measure == "drops") return count_drops(t, r, value, why);
    if (t.measure == "sync") return sync_figure(t, r, value, why);
    std::uint64_t count = 0;
    long double mn = 0, mean = 0, mx = 0;
    if (t.measure == "latency") {
        std::ifstream in(r.dir + "/latency.csv");
        std::string line;
        bool found = false;
        std::getline(in, line);
        while (std::getline(in, line)) {
            std::vector<std::string> f;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) f.push_back(cell);
            if (f.size() < 10) continue;
            if (f[0] != to_string(t.cls) || f[1] != std::to_string(t.vl) || f[3] != t.destination) continue;
            count = std::stoull(f[4]);
            mn = std::stold(f[5]);
            mean = std::stold(f[6]);
            mx = std::stold(f[7]);
            found = true;
        }
        if (!found) {
            if (t.is_count) {
                value = 0;
                return true;
            }
            why = std::string("no ") + to_string(t.cls) + " " + std::to_string(t.vl) + " flow to " + t.destination +
                  " in " + r.dir + "/latency.csv";
            return false;
        }
    } else {
        // pcap_delay: B - A per frame; send_stamp: capture time at `to` - the frame's `created`.
        const auto rep =
            t.measure == "send_stamp"
                ? traces::extract_send_delays_from_file(r.dir + "/" + t.to + ".pcap")
                : traces::extract_delays_from_files(r.dir + "/" + t.from + ".pcap", r.dir + "/" + t.to + ".pcap");
        const auto* f = rep.find(t.cls, t.vl);
        if (!f || f->count == 0) {
            why = std::string("no matched ") + to_string(t.cls) + " " + std::to_string(t.vl) + " frames " +
                  (t.measure == "send_stamp" ? "at " + t.to : "between " + t.from + " and " + t.to);
            return false;
        }
        count = f->count;
        mn = static_cast<long double>(f->min);
        mx = static_cast<long double>(f->max);
        mean = f->mean_ps();
    }
    if (t.stat == "count") value = static_cast<long double>(count);
    else if (t.stat == "min") value = mn;
    else if (t.stat == "max") value = mx;
    else if (t.stat == "mean") value = mean;
    else value = mx - mn;
    return true;
}

std::string show(long double v, bool is_count) {
    char buf[64];
    if (is_count) std::snprintf(buf, sizeof buf, "%.0Lf", v);
    else std::snprintf(buf, sizeof buf, "%.6Lf us", v / 1e6L);
    return buf;
}

std::string show_error(long double v, bool is_count) {
    char buf[64];
    if (is_count) std::snprintf(buf, sizeof buf, "%+.0Lf", v);
    else if (std::fabs(v) < 1e6L) std::snprintf(buf, sizeof buf, "%+.3Lf ps", v);
    else std::snprintf(buf, sizeof buf, "%+.6Lf us", v / 1e6L);
    return buf;
}

std::string show_tolerance(const test_case& t) {
    std::string s = t.check == check_kind::at_most ? "<= expected" : t.check == check_kind::at_least ? ">= expected" : "";
    char buf[64];
    if (t.is_count) std::snprintf(buf, sizeof buf, "%.0Lf", t.tolerance);
    else std::snprintf(buf, sizeof buf, "%.0Lf ps", t.tolerance);
    if (t.check == check_kind::at_most) return t.tolerance == 0 ? s : s + " + " + buf;
    if (t.check == check_kind::at_least) return t.tolerance == 0 ? s : s + " - " + buf;
    return std::string("+/- ") + buf;
}

// The expectation as a relation: "= 20", "<= 4.0066 ms", "0 +/- 80 ps".
std::string show_expectation(const test_case& t) {
    std::string e = (t.check == check_kind::at_most ? "<= " : t.check == check_kind::at_least ? ">= " : "= ") +
                    show(t.expected, t.is_count);
    if (t.tolerance != 0) e += " (tol " + show_tolerance(t) + ")";
    return e;
}

// The faults matrix (`kind: faults`): fault, case, expected, observed, PASS/FAIL; the source of
// each expectation goes into the report.
void print_matrix(const suite& s, std::ostream& md) {
    std::cout << "suite " << s.name << ": " << s.title << "\n";
    char line[640];
    std::snprintf(line, sizeof line, "  %-30s %-30s %26s %20s  %s\n", "fault", "case", "expected", "observed", "result");
    std::cout << line;
    md << "## Suite `" << s.name << "`: " << s.title << "\n\n"
       << "See `" << s.dir << "/README.md` for each fault, its expected outcome and how it is derived.\n\n"
       << "| fault | case | expected | observed | result | source |\n"
       << "|---|---|---:|---:|---|---|\n";
    for (const auto& t : s.cases) {
        const std::string obs = t.have_value ? show(t.simulated, t.is_count) : "-";
        std::snprintf(line, sizeof line, "  %-30s %-30s %26s %20s  %s\n", t.fault.c_str(), t.name.c_str(),
                      show_expectation(t).c_str(), obs.c_str(), t.ok ? "PASS" : "FAIL");
        std::cout << line;
        if (!t.note.empty()) std::cout << "      " << t.note << "\n";
        md << "| " << t.fault << " | " << t.name << " | " << show_expectation(t) << " | " << obs << " | "
           << (t.ok ? "PASS" : "**FAIL**") << " | " << t.source << (t.note.empty() ? "" : " (" + t.note + ")") << " |\n";
    }
}

std::string find_suites_dir(const std::string& given, const char* argv0) {
    if (!given.empty()) return given;
    if (fs::is_directory("validation")) return "validation";
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        for (const auto& up : {exe.parent_path().parent_path() / "validation", exe.parent_path() / "validation"})
            if (fs::is_directory(up)) return up.string();
    }
    return "validation";
}

} // namespace

int cmd_validate(const std::vector<std::string>& args, const char* argv0) {
    po::options_description opts("Options of 'ttesim validate [SUITE...]'");
    opts.add_options()
        ("help,h", "show this help")
        ("out,o", po::value<std::string>()->default_value("out/validate"), "directory for report.md and the runs")
        ("suites", po::value<std::string>()->default_value(""),
         "folder holding the suites (default: ./validation, else next to the build)")
        ("jobs,j", po::value<unsigned>()->default_value(std::max(1u, std::thread::hardware_concurrency())),
         "simulator runs in parallel");
    const po::variables_map vm = parse_command(args, opts, "suite");
    if (vm.count("help")) {
        std::cout << "Usage: ttesim validate [SUITE...] [options]\n\n"
                     "Runs validation suites (folders of validation/ with a README.md and a suite.yaml; all of\n"
                     "them when none is named). Each case simulates a scenario as a child 'ttesim run' and\n"
                     "compares one figure (a latency statistic, a pcap delay, a count of drops.csv rows, a\n"
                     "sync.csv figure) with its expected value: prints a table per suite (case, expected,\n"
                     "simulated, error, tolerance, PASS/FAIL; the faults suite as a matrix of fault,\n"
                     "expected, observed, PASS/FAIL) and writes report.md under --out.\n"
                     "Exit code 0 all cases pass, 1 a case fails, 2 unknown suite or bad suite file.\n\n"
                  << opts << "\nSuites: analytical, reference, faults (fault-injection matrix), measured (live).\n"
                     "Example: ttesim validate analytical reference faults --out out/validate\n";
        return exit_ok;
    }
    const std::string root = find_suites_dir(vm["suites"].as<std::string>(), argv0);
    std::vector<std::string> names;
    if (vm.count("suite")) {
        names = vm["suite"].as<std::vector<std::string>>();
    } else if (fs::is_directory(root)) {
        for (const auto& e : fs::directory_iterator(root))
            if (fs::exists(e.path() / "suite.yaml")) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
    }
    if (names.empty()) {
        std::cerr << "ttesim validate: no suites found in " << root << "\n";
        return exit_bad_input;
    }
    for (const auto& n : names) {
        if (n.find('/') != std::string::npos || !fs::exists(fs::path(root) / n / "suite.yaml")) {
            std::cerr << "ttesim validate: unknown suite '" << n << "' (no " << (fs::path(root) / n / "suite.yaml").string()
                      << ")\n";
            return exit_bad_input;
        }
    }
    const std::string out = vm["out"].as<std::string>();
    std::vector<run_spec> runs;
    std::map<std::string, std::size_t> index;
    std::vector<suite> suites;
    std::vector<std::string> measured;   // live suites (measured_suite.h), run after the others
    try {
        for (const auto& n : names) {
            const std::string dir = (fs::path(root) / n).string();
            if (is_measured_suite(dir)) {
                check_measured_suite(dir);
                measured.push_back(n);
            } else {
                suites.push_back(load_suite(n, dir, runs, index));
            }
        }
    } catch (const bad_suite& e) {
        std::cerr << "ttesim validate: " << e.what() << "\n";
        return exit_bad_input;
    } catch (const std::invalid_argument& e) {
        std::cerr << "ttesim validate: " << e.what() << "\n";
        return exit_bad_input;
    }
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw std::runtime_error(out + ": cannot create directory: " + ec.message());
    for (std::size_t i = 0; i < runs.size(); ++i) runs[i].dir = out + "/runs/" + std::to_string(i);

    std::error_code sec;
    std::string self = fs::read_symlink("/proc/self/exe", sec).string();
    if (sec) self = argv0;
    execute(runs, self, std::max(1u, vm["jobs"].as<unsigned>()));

    bool all_ok = true;
    std::ostringstream md;
    md << "# ttesim validation report\n\n";
    for (auto& s : suites) {
        std::size_t passed = 0;
        for (auto& t : s.cases) {
            long double v = 0, m = 0;
            std::string why;
            if (!measure(t, runs[t.run], v, why) || (t.has_minus && !measure(t, runs[t.minus_run], m, why))) {
                t.note = why;
            } else {
                t.have_value = true;
                t.simulated = v - m;
                const long double err = t.simulated - t.expected;
                t.ok = t.check == check_kind::equal     ? std::fabs(err) <= t.tolerance
                       : t.check == check_kind::at_most ? err <= t.tolerance
                                                        : -err <= t.tolerance;
            }
            passed += t.ok;
            all_ok = all_ok && t.ok;
        }
        if (s.matrix) {
            print_matrix(s, md);
        } else {
            // Console table.
            std::cout << "suite " << s.name << ": " << s.title << "\n";
            char line[512];
            std::snprintf(line, sizeof line, "  %-34s %20s %20s %16s %22s  %s\n", "case", "expected", "simulated", "error",
                          "tolerance", "result");
            std::cout << line;
            md << "## Suite `" << s.name << "`: " << s.title << "\n\n"
               << "See `" << s.dir << "/README.md` for what is compared and where the expected values come from.\n\n"
               << "| case | expected | simulated | error | tolerance | result | source |\n"
               << "|---|---:|---:|---:|---|---|---|\n";
            for (const auto& t : s.cases) {
                const std::string sim = t.have_value ? show(t.simulated, t.is_count) : "-";
                const std::string err = t.have_value ? show_error(t.simulated - t.expected, t.is_count) : "-";
                std::snprintf(line, sizeof line, "  %-34s %20s %20s %16s %22s  %s\n", t.name.c_str(),
                              show(t.expected, t.is_count).c_str(), sim.c_str(), err.c_str(), show_tolerance(t).c_str(),
                              t.ok ? "PASS" : "FAIL");
                std::cout << line;
                if (!t.note.empty()) std::cout << "      " << t.note << "\n";
                md << "| " << t.name << " | " << show(t.expected, t.is_count) << " | " << sim << " | " << err << " | "
                   << show_tolerance(t) << " | " << (t.ok ? "PASS" : "**FAIL**") << " | " << t.source
                   << (t.note.empty() ? "" : " (" + t.note + ")") << " |\n";
            }
        }
        std::cout << "  " << passed << "/" << s.cases.size() << " passed\n\n";
        md << "\n" << passed << " of " << s.cases.size() << " cases pass.\n\n";
    }
    for (const auto& n : measured) {
        const measured_outcome mo = run_measured_suite(n, (fs::path(root) / n).string(), out, self, std::cout);
        md << mo.markdown;
        all_ok = all_ok && mo.status != suite_status::failed;
    }
    md << (all_ok ? "All cases pass.\n" : "Some cases FAIL.\n");
    const std::string report = out + "/report.md";
    std::ofstream f(report);
    f << md.str();
    f.close();
    if (!f) throw std::runtime_error(report + ": cannot write the report");
    std::cout << "report: " << report << "\n";
    return all_ok ? exit_ok : exit_failure;
}

} // namespace tte::app
