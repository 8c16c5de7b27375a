// ttesim: the command line.
//
//   ttesim run FILE [--out DIR] [--duration T] [--seed N] [--set key=value]... [--quiet]
//   ttesim check FILE...
//   ttesim delays A.pcap [B.pcap] [--csv FILE]
//   ttesim validate [SUITE...] [--out DIR]
//   ttesim bench [--quick] [--out DIR] [--case NAME...]
//
// Exit codes: 0 success, 1 runtime failure (or interrupted run), 2 bad input (command line
// or scenario file).
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <boost/program_options.hpp>
#include <systemc>

#include "cosim/app/command_line.h"
#include "cosim/app/compare.h"
#include "cosim/app/bench.h"
#include "cosim/app/validate.h"
#include "cosim/elab/simulation.h"
#include "cosim/scenario/loader.h"
#include "traces/delay_extractor.h"

namespace po = boost::program_options;
using namespace tte;
using app::exit_bad_input;
using app::exit_failure;
using app::exit_ok;
using app::parse_command;
using app::positionals;

namespace {

const char* const overview =
    "ttesim - co-simulation of time-triggered systems on a TTEthernet (SAE AS6802) network\n"
    "\n"
    "Usage: ttesim <command> [options]\n"
    "\n"
    "Commands:\n"
    "  run FILE      simulate a scenario and print its summary (frames, latencies, drops)\n"
    "  check FILE... validate scenario files without simulating\n"
    "  delays A.pcap [B.pcap]\n"
    "                per-VL end-to-end delays between two captures (or within one)\n"
    "  validate [SUITE...]\n"
    "                run the validation suites of validation/ and write a report\n"
    "  compare FILE...\n"
    "                run several plant scenarios (e.g. the ACC variants) and compare their\n"
    "                control performance in one table and overlay plots\n"
    "  bench         measure simulation speed against the bare kernel (table + JSON)\n"
    "\n"
    "Run 'ttesim <command> --help' for the options of a command.\n"
    "Scenario files are described in topologies/README.md; try: ttesim run topologies/star.yaml\n"
    "\n"
    "Exit codes: 0 success, 1 runtime failure or interrupted run, 2 bad input.\n";

void print_errors(const std::vector<cosim::diagnostic>& errors) {
    for (const auto& d : errors) std::cerr << d.to_string() << "\n";
    std::cerr << errors.size() << (errors.size() == 1 ? " error\n" : " errors\n");
}

int cmd_check(const std::vector<std::string>& args) {
    po::options_description opts("Options of 'ttesim check FILE...'");
    opts.add_options()("help,h", "show this help");
    const po::variables_map vm = parse_command(args, opts);
    if (vm.count("help")) {
        std::cout << "Usage: ttesim check FILE...\n\nValidates scenario files: every problem is printed as\n"
                     "file:line:column: key.path: message. Exit code 2 if any file has errors.\n\n"
                  << opts;
        return exit_ok;
    }
    if (!vm.count("file")) {
        std::cerr << "ttesim check: no scenario file given (see ttesim check --help)\n";
        return exit_bad_input;
    }
    int rc = exit_ok;
    for (const auto& file : vm["file"].as<std::vector<std::string>>()) {
        const cosim::load_result r = cosim::load_scenario_file(file);
        if (!r.ok()) {
            print_errors(r.errors);
            rc = exit_bad_input;
            continue;
        }
        const auto& n = r.value->network;
        std::cout << file << ": OK (" << n.devices.size() << " devices, " << n.links.size() << " links, "
                  << n.virtual_links.size() << " virtual links, " << n.best_effort.size() << " best-effort flows)\n";
    }
    return rc;
}

int cmd_delays(const std::vector<std::string>& args) {
    po::options_description opts("Options of 'ttesim delays A.pcap [B.pcap]'");
    opts.add_options()
        ("help,h", "show this help")
        ("csv", po::value<std::string>(), "also write the table as CSV to this file")
        ("from-send-stamp", "one capture: delay = capture time - the sender's stamp in the ttesim header");
    const po::variables_map vm = parse_command(args, opts);
    if (vm.count("help")) {
        std::cout << "Usage: ttesim delays A.pcap B.pcap [--csv FILE]\n"
                     "       ttesim delays BOTH.pcap [--csv FILE]\n"
                     "       ttesim delays B.pcap --from-send-stamp [--csv FILE]\n\n"
                     "Matches every frame captured at A with the same frame captured at B and prints the\n"
                     "end-to-end delay (B - A) per VL: count, min, mean, max, jitter, unmatched frames.\n"
                     "Frames with the ttesim header match by (class, VL/CT-ID, sequence number); other frames\n"
                     "(from any tool, e.g. tcpdump) by a hash of their content, grouped by destination MAC.\n"
                     "With one capture holding both directions, successive sightings of a frame are paired.\n"
                     "--from-send-stamp: the delay of each frame of one capture from the instant its sender\n"
                     "stamped into the ttesim header ('created', ps modulo 2^64 on the capture's clock).\n"
                     "Exit code 2 if a file is missing, truncated or not an Ethernet capture.\n\n"
                  << opts;
        return exit_ok;
    }
    const auto files = positionals(vm);
    if (files.empty() || files.size() > 2) {
        std::cerr << "ttesim delays: expected one or two capture files (see ttesim delays --help)\n";
        return exit_bad_input;
    }
    const bool send_stamp = vm.count("from-send-stamp") > 0;
    if (send_stamp && files.size() != 1) {
        std::cerr << "ttesim delays: --from-send-stamp takes exactly one capture file\n";
        return exit_bad_input;
    }
    traces::delay_report rep;
    try {
        rep = send_stamp ? traces::extract_send_delays_from_file(files[0])
                         : traces::extract_delays_from_files(files[0], files.size() == 2 ? files[1] : files[0]);
    } catch (const std::runtime_error& e) {
        std::cerr << "ttesim delays: " << e.what() << "\n";
        return exit_bad_input;
    }
    traces::print_delay_table(rep, std::cout);
    if (vm.count("csv")) traces::write_delay_csv(rep, vm["csv"].as<std::string>());
    return exit_ok;
}

void on_signal(int) { cosim::simulation::request_stop(); }

int cmd_run(const std::vector<std::string>& args) {
    po::options_description opts("Options of 'ttesim run FILE'");
    opts.add_options()
        ("help,h", "show this help")
        ("out,o", po::value<std::string>()->default_value("out"), "directory for traces and reports")
        ("duration,d", po::value<std::string>(), "simulated time, e.g. '10 s' (overrides the file)")
        ("seed,s", po::value<std::string>(), "random seed (overrides the file)")
        ("set", po::value<std::vector<std::string>>()->composing(),
         "override a scenario value: --set network.rate='1 Gbit/s' (repeatable)")
        ("quiet,q", "print nothing but errors")
        ("no-run-ahead", "serve every network event at the kernel's time (slower; the outputs are the same, "
                         "which this option lets you check)");
    const po::variables_map vm = parse_command(args, opts);
    if (vm.count("help")) {
        std::cout << "Usage: ttesim run FILE [options]\n\n"
                     "Simulates the scenario FILE and prints a summary: frames per traffic class, latency\n"
                     "(min/mean/max/jitter) per virtual link and destination, drops per reason. Writes under\n"
                     "--out: latency.csv, summary.json, run.txt and one pcap per capture point named in the\n"
                     "scenario's traces.pcap. Ctrl-C stops at the current time and still writes every output.\n\n"
                  << opts
                  << "\nExample: ttesim run topologies/star.yaml --duration '1 s' --out out/star\n";
        return exit_ok;
    }
    const auto files = positionals(vm);
    if (files.size() != 1) {
        std::cerr << "ttesim run: expected exactly one scenario file (see ttesim run --help)\n";
        return exit_bad_input;
    }
    cosim::load_options lo;
    if (vm.count("duration")) lo.overrides.push_back({"duration", vm["duration"].as<std::string>()});
    if (vm.count("seed")) lo.overrides.push_back({"seed", vm["seed"].as<std::string>()});
    if (vm.count("set")) {
        for (const auto& kv : vm["set"].as<std::vector<std::string>>()) {
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0) {
                std::cerr << "ttesim run: --set expects key=value, got '" << kv << "'\n";
                return exit_bad_input;
            }
            lo.overrides.push_back({kv.substr(0, eq), kv.substr(eq + 1)});
        }
    }
    const cosim::load_result r = cosim::load_scenario_file(files[0], lo);
    if (!r.ok()) {
        print_errors(r.errors);
        return exit_bad_input;
    }
    const bool quiet = vm.count("quiet") > 0;
    cosim::run_options ro;
    ro.out_dir = vm["out"].as<std::string>();
    ro.progress = !quiet && isatty(STDERR_FILENO);
    ro.run_ahead = vm.count("no-run-ahead") == 0;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    cosim::simulation sim(*r.value, ro);
    const cosim::run_report rep = sim.run(std::cerr);
    if (!quiet) sim.print_summary(rep, std::cout);
    if (rep.interrupted) {
        std::cerr << "ttesim run: interrupted at " << static_cast<double>(rep.simulated) / ps_per_s
                  << " s simulated; outputs are complete up to that time\n";
        return exit_failure;
    }
    return exit_ok;
}

} // namespace

int sc_main(int argc, char* argv[]) {
    sc_core::sc_set_time_resolution(1, sc_core::SC_PS);
    sc_core::sc_report_handler::set_actions("/IEEE_Std_1666/deprecated", sc_core::SC_DO_NOTHING);
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" ||
        std::string(argv[1]) == "help") {
        std::cout << overview;
        return argc < 2 ? exit_bad_input : exit_ok;
    }
    const std::string command = argv[1];
    const std::vector<std::string> args(argv + 2, argv + argc);
    try {
        if (command == "run") return cmd_run(args);
        if (command == "check") return cmd_check(args);
        if (command == "delays") return cmd_delays(args);
        if (command == "validate") return app::cmd_validate(args, argv[0]);
        if (command == "compare") return app::cmd_compare(args, argv[0]);
        if (command == "bench") return app::cmd_bench(args);
        std::cerr << "ttesim: unknown command '" << command << "'\n\n" << overview;
        return exit_bad_input;
    } catch (const po::error& e) {
        std::cerr << "ttesim " << command << ": " << e.what() << " (see ttesim " << command << " --help)\n";
        return exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "ttesim " << command << ": error: " << e.what() << "\n";
        return exit_failure;
    }
}

int main(int argc, char* argv[]) {
    // The SystemC banner would pollute the summary on stdout.
    setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
    return sc_core::sc_elab_and_sim(argc, argv);
}
