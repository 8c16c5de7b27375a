#include "cosim/app/compare.h"

#include <unistd.h>

#include <boost/program_options.hpp>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "cosim/app/child_runs.h"
#include "cosim/app/command_line.h"
#include "traces/plot/svg_plot.h"

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace tte::app {
namespace {

struct variant {
    std::string name;
    child_run run;
    YAML::Node plant;                                  // plant.json of the run
    bool have_plant = false;
    std::map<std::string, std::vector<double>> columns;   // signals.csv
    std::string problem;
};

// signals.csv: a header line, then numbers.
std::map<std::string, std::vector<double>> read_signals(const std::string& path, std::string& problem) {
    std::map<std::string, std::vector<double>> out;
    std::ifstream in(path);
    if (!in) {
        problem = "no " + path;
        return out;
    }
    std::string line;
    std::getline(in, line);
    std::vector<std::string> names;
    std::stringstream header(line);
    for (std::string n; std::getline(header, n, ',');) names.push_back(n);
    std::vector<std::vector<double>*> cols;
    for (const auto& n : names) cols.push_back(&out[n]);
    while (std::getline(in, line)) {
        std::size_t i = 0;
        const char* p = line.c_str();
        while (*p && i < cols.size()) {
            char* end = nullptr;
            cols[i++]->push_back(std::strtod(p, &end));
            p = *end == ',' ? end + 1 : end;
        }
    }
    return out;
}

std::string self_path(const char* argv0) {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string(argv0) : p.string();
}

double number(const YAML::Node& n, const char* key) {
    return n && n[key] ? n[key].as<double>() : std::numeric_limits<double>::quiet_NaN();
}

void overlay(const std::vector<variant>& vs, const std::string& column, const std::string& title, const std::string& ylabel,
             double scale, double from, double to, const std::string& path, bool with_lead) {
    plot::chart c;
    c.title = title;
    c.x = plot::make_axis("time [s]", from, to);
    c.y = plot::make_axis(ylabel);
    for (const variant& v : vs) {
        const auto t = v.columns.find("time_s");
        const auto y = v.columns.find(column);
        if (t == v.columns.end() || y == v.columns.end()) continue;
        plot::series s = plot::make_series(v.name);
        for (std::size_t i = 0; i < t->second.size() && i < y->second.size(); ++i)
            if (t->second[i] >= from && t->second[i] <= to) {
                s.x.push_back(t->second[i]);
                s.y.push_back(y->second[i] * scale);
            }
        c.series.push_back(std::move(s));
    }
    if (with_lead && !vs.empty()) {
        const auto t = vs.front().columns.find("time_s");
        const auto y = vs.front().columns.find("plant.v_lead");
        if (t != vs.front().columns.end() && y != vs.front().columns.end()) {
            plot::series s = plot::make_series("lead");
            s.dashed = true;
            s.color = "#777";
            for (std::size_t i = 0; i < t->second.size(); ++i)
                if (t->second[i] >= from && t->second[i] <= to) {
                    s.x.push_back(t->second[i]);
                    s.y.push_back(y->second[i] * scale);
                }
            c.series.push_back(std::move(s));
        }
    }
    plot::write_svg(c, path);
}

} // namespace

int cmd_compare(const std::vector<std::string>& args, const char* argv0) {
    po::options_description opts("Options of 'ttesim compare FILE...'");
    opts.add_options()
        ("help,h", "show this help")
        ("out,o", po::value<std::string>()->default_value("out/compare"), "directory for the runs, table and plots")
        ("duration,d", po::value<std::string>(), "simulated time of every run, e.g. '50 s'")
        ("set", po::value<std::vector<std::string>>()->composing(), "override a value in every scenario (repeatable)")
        ("zoom", po::value<std::string>()->default_value("25,45"), "window of the zoomed plot, seconds 'FROM,TO'")
        ("jobs,j", po::value<unsigned>()->default_value(2), "runs in parallel");
    const po::variables_map vm = parse_command(args, opts);
    if (vm.count("help")) {
        std::cout << "Usage: ttesim compare FILE... [options]\n\n"
                     "Runs each scenario (each needs a plant: section) in its own process, then prints one\n"
                     "table: oscillation amplitude of the host speed (half the peak-to-peak of v_host minus its\n"
                     "centred 2 s moving average, in the scenario's metrics window), final gap error against the\n"
                     "time-gap policy, minimum gap, top speed, deadline misses and CPU seconds of the run. Writes\n"
                     "under --out: one folder per run (its ttesim run outputs), compare.md, compare.csv,\n"
                     "velocity.svg (whole run), velocity_zoom.svg (--zoom window) and gap.svg.\n\n"
                  << opts
                  << "\nExample: ttesim compare topologies/acc_ideal.yaml topologies/acc_10ms.yaml \\\n"
                     "           topologies/acc_10ms_sync.yaml topologies/acc_5ms.yaml --out out/acc\n";
        return exit_ok;
    }
    const auto files = positionals(vm);
    if (files.empty()) {
        std::cerr << "ttesim compare: expected one or more scenario files (see ttesim compare --help)\n";
        return exit_bad_input;
    }
    double zoom_from = 25, zoom_to = 45;
    {
        const std::string z = vm["zoom"].as<std::string>();
        char comma = 0;
        std::istringstream in(z);
        if (!(in >> zoom_from >> comma >> zoom_to) || comma != ',' || zoom_to <= zoom_from) {
            std::cerr << "ttesim compare: --zoom expects 'FROM,TO' in seconds with FROM < TO, got '" << z << "'\n";
            return exit_bad_input;
        }
    }
    const std::string out = vm["out"].as<std::string>();
    std::vector<variant> vs;
    std::set<std::string> used;
    for (const std::string& f : files) {
        if (!fs::is_regular_file(f)) {
            std::cerr << "ttesim compare: cannot read '" << f << "'\n";
            return exit_bad_input;
        }
        variant v;
        v.name = fs::path(f).stem().string();
        for (int k = 2; used.count(v.name); ++k) v.name = fs::path(f).stem().string() + "_" + std::to_string(k);
        used.insert(v.name);
        v.run.scenario = f;
        v.run.dir = out + "/" + v.name;
        if (vm.count("duration")) v.run.duration = vm["duration"].as<std::string>();
        if (vm.count("set")) v.run.sets = vm["set"].as<std::vector<std::string>>();
        vs.push_back(std::move(v));
    }
    std::vector<child_run> runs;
    for (const auto& v : vs) runs.push_back(v.run);
    std::cerr << "compare: " << runs.size() << " runs under " << out << " ...\n";
    run_children(runs, self_path(argv0), vm["jobs"].as<unsigned>());
    bool all_ok = true;
    for (std::size_t i = 0; i < vs.size(); ++i) {
        variant& v = vs[i];
        v.run = runs[i];
        if (v.run.status != 0) {
            v.problem = "run failed (exit " + std::to_string(v.run.status) + "), see " + v.run.dir + "/run.log";
            all_ok = false;
            continue;
        }
        try {
            v.plant = YAML::LoadFile(v.run.dir + "/plant.json");
            v.have_plant = v.plant.IsMap();
        } catch (const std::exception&) {
        }
        if (!v.have_plant) {
            v.problem = "no plant figures (" + v.run.dir + "/plant.json): does the scenario have a plant: section?";
            all_ok = false;
            continue;
        }
        v.columns = read_signals(v.run.dir + "/signals.csv", v.problem);
    }

    std::ostringstream table;
    table << std::left << std::setw(18) << "variant" << std::right << std::setw(14) << "oscill. km/h" << std::setw(15)
          << "gap error m" << std::setw(12) << "min gap m" << std::setw(14) << "max v km/h" << std::setw(10) << "misses"
          << std::setw(10) << "CPU s" << "\n";
    std::ofstream csv(out + "/compare.csv");
    csv << "variant,oscillation_kmh,final_gap_error_m,min_gap_m,max_v_host_kmh,collision,deadline_misses,cpu_s\n";
    for (const variant& v : vs) {
        if (!v.have_plant) {
            table << std::left << std::setw(18) << v.name << "  " << v.problem << "\n";
            continue;
        }
        table << std::left << std::setw(18) << v.name << std::right << std::fixed << std::setprecision(3) << std::setw(14)
              << number(v.plant, "oscillation_kmh") << std::setprecision(2) << std::setw(15)
              << number(v.plant, "final_gap_error_m") << std::setw(12) << number(v.plant, "min_gap_m") << std::setw(14)
              << number(v.plant, "max_v_host_kmh") << std::setw(10) << std::setprecision(0)
              << number(v.plant, "deadline_misses") << std::setw(10) << std::setprecision(2) << v.run.cpu_seconds
              << (number(v.plant, "collision") > 0 ? "  COLLISION" : "") << "\n";
        csv << v.name << "," << std::setprecision(6) << number(v.plant, "oscillation_kmh") << ","
            << number(v.plant, "final_gap_error_m") << "," << number(v.plant, "min_gap_m") << ","
            << number(v.plant, "max_v_host_kmh") << "," << number(v.plant, "collision") << ","
            << number(v.plant, "deadline_misses") << "," << v.run.cpu_seconds << "\n";
    }
    std::cout << table.str();
    double end = 0;
    for (const variant& v : vs)
        if (auto t = v.columns.find("time_s"); t != v.columns.end() && !t->second.empty())
            end = std::max(end, t->second.back());
    try {
        overlay(vs, "plant.v_host", "Host speed", "v_host [km/h]", 3.6, 0, std::max(end, 1.0), out + "/velocity.svg", true);
        overlay(vs, "plant.v_host", "Host speed, " + std::to_string(static_cast<int>(zoom_from)) + "-" +
                                        std::to_string(static_cast<int>(zoom_to)) + " s",
                "v_host [km/h]", 3.6, zoom_from, zoom_to, out + "/velocity_zoom.svg", false);
        overlay(vs, "plant.gap", "Gap to the lead", "gap [m]", 1.0, 0, std::max(end, 1.0), out + "/gap.svg", false);
    } catch (const std::exception& e) {
        std::cerr << "ttesim compare: " << e.what() << "\n";
        all_ok = false;
    }
    std::ofstream md(out + "/compare.md");
    md << "# ttesim compare\n\n```\n" << table.str() << "```\n\n"
       << "Oscillation: half the peak-to-peak of v_host minus its centred 2 s moving average in each scenario's "
          "metrics window.\n\n"
       << "![host speed](velocity.svg)\n\n![host speed, zoom](velocity_zoom.svg)\n\n![gap](gap.svg)\n";
    std::cout << "outputs in " << out << " (compare.md, compare.csv, velocity.svg, velocity_zoom.svg, gap.svg)\n";
    return all_ok ? exit_ok : exit_failure;
}

} // namespace tte::app
