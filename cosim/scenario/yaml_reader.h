#pragma once
// Internal to the scenario loader: typed, diagnosing access to a YAML tree.
//
// Every accessor reports what is wrong (with file, line, column and key path) into a
// `diagnostics` sink and returns nullopt, so the loader can carry on and find every
// problem in one pass. Nothing here throws on bad input.
#include <cstdint>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "cosim/scenario/loader.h"
#include "cosim/scenario/scenario.h"

namespace tte::cosim::detail {

// 1-based position of a parsed node; {0, 0} for nodes made by --set or an empty document.
source_pos pos_of(const YAML::Node& node);

// A node with the key path that leads to it and the position to blame for it.
struct located {
    YAML::Node node;
    std::string path;
    source_pos pos;       // of the value; of its key when the value is empty (YAML puts a null's mark after it)
    source_pos key_pos;   // of the key (= pos for sequence elements and the root)
};

std::string child_path(const std::string& parent, const std::string& key);
std::string element_path(const std::string& parent, std::size_t index);

class diagnostics {
  public:
    explicit diagnostics(std::string file) : file_(std::move(file)) {}

    void error(const source_pos& pos, const std::string& path, std::string message);
    void error(const located& at, std::string message) { error(at.pos, at.path, std::move(message)); }

    // Values set by `--set key=value` have no position in the file: problems at `path` (or
    // inside it) are reported as "--set key" instead.
    void add_override(std::string path, std::string key) { overrides_.emplace_back(std::move(path), std::move(key)); }

    // Beyond scenario_limits::errors, problems are only counted: one last diagnostic says how
    // many more there were (so a file of 10^5 bad entries costs neither time nor memory).
    std::size_t count() const { return list_.size() + dropped_; }
    bool full() const { return list_.size() >= scenario_limits::errors; }
    std::vector<diagnostic> take();
    const std::string& file() const { return file_; }

  private:
    const std::pair<std::string, std::string>* override_for(const std::string& path) const;

    std::string file_;
    std::vector<std::pair<std::string, std::string>> overrides_;   // normalised path, key as given
    std::vector<diagnostic> list_;
    std::size_t dropped_ = 0;   // problems beyond the limit
};

// "a map", "a list", "a scalar", "nothing": for "expected X, got Y" messages.
std::string node_kind(const YAML::Node& node);

// A YAML map whose keys are checked against the allowed set: unknown keys (with a
// did-you-mean hint), duplicate keys and non-scalar keys are reported on construction.
// If the node is not a map, that is reported (as "expected <what>") and valid() is false.
class map_view {
  public:
    map_view(diagnostics& d, const located& node, std::initializer_list<const char*> allowed,
             const char* what = "a map");
    // The same, with the allowed keys computed (e.g. from a table of fields).
    map_view(diagnostics& d, const located& node, const std::vector<const char*>& allowed, const char* what = "a map");

    bool valid() const { return valid_; }
    const located& self() const { return self_; }
    // The value of `key`, if the key is present (its value may still be empty).
    std::optional<located> get(const std::string& key) const;
    // As get(), reporting a missing key at the map's position.
    std::optional<located> require(const std::string& key) const;
    // Every present key, in file order.
    const std::vector<std::pair<std::string, located>>& entries() const { return entries_; }

  private:
    diagnostics& d_;
    located self_;
    bool valid_ = false;
    std::vector<std::pair<std::string, located>> entries_;
};

// The elements of a YAML list, located; reports (and returns empty) if the node is not a list.
std::optional<std::vector<located>> read_list(diagnostics& d, const located& at, const char* what = "a list");

// Scalar accessors. `what` completes "expected ...".
std::optional<std::string> read_scalar(diagnostics& d, const located& at, const char* what);
std::optional<std::string> read_name(diagnostics& d, const located& at);   // non-empty string
std::optional<ps_t> read_time(diagnostics& d, const located& at, bool allow_negative = false);
std::optional<ps_t> read_positive_time(diagnostics& d, const located& at);
// A time >= `min` (> 0); `why` completes "shorter than <min>, ..." (scenario_limits).
std::optional<ps_t> read_time_at_least(diagnostics& d, const located& at, ps_t min, const char* why);
std::optional<std::uint64_t> read_rate(diagnostics& d, const located& at);       // also checks 10/100/1000 Mbit/s
std::optional<std::uint64_t> read_size(diagnostics& d, const located& at);      // bytes, any size
std::optional<std::uint32_t> read_frame_size(diagnostics& d, const located& at); // 64..1518 B
std::optional<ps_t> read_length(diagnostics& d, const located& at);              // -> propagation
std::optional<std::uint64_t> read_percent(diagnostics& d, const located& at);    // ppm
std::optional<double> read_ppm(diagnostics& d, const located& at, bool allow_negative = false);   // "40 ppm"
std::optional<std::uint64_t> read_integer(diagnostics& d, const located& at, std::uint64_t min, std::uint64_t max);
std::optional<bool> read_bool(diagnostics& d, const located& at);
// Index into `names` of the (exact) value.
std::optional<std::size_t> read_choice(diagnostics& d, const located& at, const std::vector<std::string>& names);

// A single name or a list of names, each located. Bad elements are reported and left out
// (so the good ones can still be checked); `all_good` tells whether any was left out.
std::optional<std::vector<std::pair<std::string, located>>> read_names(diagnostics& d, const located& at,
                                                                       bool* all_good = nullptr);

// Applies `--set key=value` overrides to `root` (see loader.h); problems are reported with
// path "--set key". Registers each applied override with `d`.
void apply_overrides(YAML::Node& root, const std::vector<std::pair<std::string, std::string>>& overrides,
                     diagnostics& d);

} // namespace tte::cosim::detail
