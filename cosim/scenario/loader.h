#pragma once
// Scenario loader: YAML text -> validated `scenario`, or a list of every problem found.
//
// Every diagnostic names the file, the 1-based line and column of the offending key or
// value, the key path (e.g. network.virtual_links[2].period) and what is wrong. The whole
// file is checked; loading never throws on bad input.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cosim/scenario/scenario.h"

namespace tte::cosim {

struct diagnostic {
    std::string file;
    int line = 0;       // 1-based; 0 when the problem has no position (e.g. a --set override)
    int column = 0;
    std::string path;   // key path
    std::string message;
    // "file:line:column: path: message"; path is "<document>" for problems of the file itself
    // (syntax errors, a key that is not a name).
    std::string to_string() const;
};

// Limits on a scenario file (topologies/README.md "Limits"). The text and the shape of the
// YAML are checked before the YAML tree is built, so loading any input — a huge or deeply
// nested file, an alias bomb, a list of 10^9 devices, bytes that are not text — takes bounded
// memory (the tree of at most `yaml_nodes` nodes, ~100 MB) and time (no section reads more
// than `list_entries` entries); each limit is reported with file:line:column like any error.
struct scenario_limits {
    static constexpr std::size_t file_bytes = std::size_t{1} << 20;   // 1 MiB; the largest shipped file is 8 KB
    static constexpr std::size_t yaml_nodes = 200'000;   // scalars, lists and maps, every alias expanded
    static constexpr std::size_t text_bytes = std::size_t{4} << 20;   // of all scalars, every alias expanded
    static constexpr std::size_t nesting_depth = 32;     // lists and maps inside each other, as written
    static constexpr std::size_t list_entries = 65'536;  // elements of one list, keys of one map (the bench's 1024-ES cascade has 6144 VLs)
    static constexpr std::size_t errors = 100;           // diagnostics reported; the rest are counted
    // Rates, so a run costs bounded work per simulated second: no source produces frames more
    // often than one 64 B frame slot at 1 Gbit/s (672 ns; BE intervals, RC BAGs and intervals),
    // and nothing else periodic (tasks, the plant step, the clock walk) runs more than a
    // million times per simulated second.
    static constexpr ps_t min_frame_interval = frame_slot_time(min_frame_bytes, 1'000'000'000);
    static constexpr ps_t min_period = ps_per_us;
    // The longest run: local clocks (drift below 100 %, so at most twice simulation time, plus
    // their corrections) must stay within 64-bit picoseconds (±106 days).
    static constexpr ps_t max_duration = 30LL * 86'400 * ps_per_s;
};

struct load_options {
    // `--set key=value`: key is a dotted path (network.rate, network.virtual_links.0.offset,
    // network.devices.switch1.latency — a sequence element by index or by its name/id).
    std::vector<std::pair<std::string, std::string>> overrides;
};

struct load_result {
    std::optional<scenario> value;
    std::vector<diagnostic> errors;
    bool ok() const { return value.has_value() && errors.empty(); }
};

load_result load_scenario_file(const std::string& path, const load_options& options = {});
// `file` is only used in messages.
load_result load_scenario_text(const std::string& yaml, const std::string& file, const load_options& options = {});

} // namespace tte::cosim
