#pragma once
// Helpers for tests that run the real `ttesim` command.
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"

namespace tte::test {

// `ttesim ARGS` from the source tree; returns the exit status, output in `out`.
inline int ttesim(const std::string& args, std::string* out = nullptr) {
    return run_command("cd '" + source_path("") + "' && '" + ttesim_binary() + "' " + args, out);
}

inline std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> out;
    std::string cur;
    std::istringstream in(s);
    while (std::getline(in, cur, sep)) out.push_back(cur);
    return out;
}

// latency.csv rows keyed by "class vl source destination".
inline std::map<std::string, std::vector<std::string>> latency_rows(const std::string& csv_path) {
    std::map<std::string, std::vector<std::string>> rows;
    const auto lines = split(read_file(csv_path), '\n');
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto f = split(lines[i], ',');
        if (f.size() < 10) continue;
        rows[f[0] + " " + f[1] + " " + f[2] + " " + f[3]] = f;
    }
    return rows;
}

inline bool have_tshark() { return run_command("command -v tshark >/dev/null") == 0; }

} // namespace tte::test
