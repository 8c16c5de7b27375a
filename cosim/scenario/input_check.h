#pragma once
// Internal to the scenario loader: the checks that run before the YAML tree is built, so a
// hostile or mistaken input is rejected in bounded memory and time (scenario_limits in
// loader.h, topologies/README.md "Limits").
//
//  - check_text: at most scenario_limits::file_bytes, UTF-8, only characters YAML allows
//    (no NUL or other control characters). Reports the first offending byte.
//  - check_shape: one pass of the YAML parser without building a tree, counting nodes (an
//    alias counts as the whole node it repeats), nesting depth and the entries of every list
//    and map, and the bytes of all scalars (aliases expanded too, so repeating a long value
//    by reference costs what writing it out would); an alias inside the node it names (a
//    cycle) is an error. Syntax errors are
//    reported here, as "invalid YAML: ...".
// Both report at most one problem (loading stops there) and return false if they did.
#include <string>

#include "cosim/scenario/yaml_reader.h"

namespace tte::cosim::detail {

bool check_text(const std::string& text, diagnostics& d);
bool check_shape(const std::string& text, diagnostics& d);

} // namespace tte::cosim::detail
