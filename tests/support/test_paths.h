#pragma once
#include <string>

namespace tte::test {
// Absolute path of a file in the source tree, e.g. source_path("topologies/star.yaml").
std::string source_path(const std::string& rel);
// The ttesim executable built alongside the tests.
std::string ttesim_binary();
// A fresh, empty directory for this test's outputs (under the build tree).
std::string scratch_dir(const std::string& name);
// Runs a shell command; returns its exit status and fills `output` with stdout+stderr.
int run_command(const std::string& cmd, std::string* output = nullptr);
} // namespace tte::test
