#pragma once
// Scenario loader: YAML text -> validated `scenario`, or a list of every problem found.
//
// Every diagnostic names the file, the 1-based line and column of the offending key or
// value, the key path (e.g. network.virtual_links[2].period) and what is wrong. The whole
// file is checked; loading never throws on bad input.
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
