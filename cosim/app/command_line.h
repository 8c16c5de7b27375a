#pragma once
// What every `ttesim` subcommand shares: its exit codes and how its options are parsed.
#include <string>
#include <vector>

#include <boost/program_options.hpp>

namespace tte::app {

// Exit codes scripts can rely on (main.cpp's --help lists them).
constexpr int exit_ok = 0;
constexpr int exit_failure = 1;      // a failed check, a runtime failure or an interrupted run
constexpr int exit_bad_input = 2;    // a bad file, option or value

// Parses a subcommand's options; every positional argument is collected under `positional`
// (read it with positionals()). Throws boost::program_options::error on unknown options.
inline boost::program_options::variables_map parse_command(const std::vector<std::string>& args,
                                                           const boost::program_options::options_description& opts,
                                                           const char* positional = "file") {
    namespace po = boost::program_options;
    po::options_description hidden;
    hidden.add_options()(positional, po::value<std::vector<std::string>>(), "positional arguments");
    po::positional_options_description pos;
    pos.add(positional, -1);
    po::options_description all;
    all.add(opts).add(hidden);
    po::variables_map vm;
    po::store(po::command_line_parser(args).options(all).positional(pos).run(), vm);
    po::notify(vm);
    return vm;
}

// The positional arguments parse_command collected (none: empty).
inline std::vector<std::string> positionals(const boost::program_options::variables_map& vm,
                                            const char* positional = "file") {
    return vm.count(positional) ? vm[positional].as<std::vector<std::string>>() : std::vector<std::string>{};
}

} // namespace tte::app
