#pragma once
// `ttesim compare FILE... [--out DIR]`: runs several scenarios (e.g. the ACC variants of
// topologies/) as child runs, prints one table of their control-performance figures
// (oscillation amplitude, final gap error, minimum gap, top speed, deadline misses, CPU time)
// and writes compare.md, compare.csv and overlay plots (the paper's Figs. 10-12 and 14).
// Exit 0 when every run succeeded, 1 when one failed, 2 on bad usage.
#include <string>
#include <vector>

namespace tte::app {

int cmd_compare(const std::vector<std::string>& args, const char* argv0);

} // namespace tte::app
