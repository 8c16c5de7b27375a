#pragma once
// `ttesim bench [--quick] [--out DIR] [--case NAME...]`: the benchmark harness (issue 7).
//
// In one invocation it measures, each in a forked child of its own (SystemC allows one
// elaboration per process, and the child's wall/CPU time and peak RSS come from wait4):
//  1. the reference — the bare kernel's rate of timed notifications of one sc_event from an
//     SC_METHOD (cosim/bench/kernel_reference.h) — first, on this machine, in this run;
//  2. every case (a scenario file or a generated scale network, a simulated duration and
//     --set overrides), once with traces off and once with a pcap capture on every port.
// It prints one table (wall s, CPU s, simulated s per wall s, delta cycles, process
// activations, frame-hops, frame-hops per CPU second and its ratio to the reference, peak
// RSS, bytes per end system), checks the performance targets of the issue (met / missed,
// never failing the command), and writes the same as DIR/bench.json and DIR/bench.txt.
// Exit 0 every run completed, 1 a run failed, 2 bad usage.
#include <string>
#include <vector>

namespace tte::app {

int cmd_bench(const std::vector<std::string>& args);

} // namespace tte::app
