#pragma once
// `ttesim validate [SUITE...] [--out DIR]`: runs the validation suites of validation/ (one
// folder per suite with a README.md and a suite.yaml listing its cases), each case as a child
// `ttesim run` process, compares the simulated value with the expected one, prints a table
// per suite and writes report.md under --out. Exit 0 all pass, 1 a case fails (or a run
// fails), 2 unknown suite or bad suite file.
#include <string>
#include <vector>

namespace tte::app {

int cmd_validate(const std::vector<std::string>& args, const char* argv0);

} // namespace tte::app
