#pragma once
// The reference of `ttesim bench`: how fast the bare SystemC kernel runs the cheapest timed
// step there is — one SC_METHOD that re-notifies the one sc_event it is sensitive to, 1 ns
// later, `count` times. Its rate (notifications per second) is the machine's ceiling for
// any model that needs one kernel event per step; the benchmark states frame-hops per
// second as a fraction of it.
//
// Elaborates a module, so it needs a process of its own (one elaboration per process).
#include <cstdint>

namespace tte::cosim {

struct kernel_reference_result {
    std::uint64_t notifications = 0;
    double wall_seconds = 0;
    double cpu_seconds = 0;
    std::uint64_t delta_cycles = 0;
};

kernel_reference_result run_kernel_reference(std::uint64_t count);

} // namespace tte::cosim
