#pragma once
// The fault-tolerant compression function of the compression master (as6802.md §3.4).
//
// Pure functions and one small collector class; no clock, no timers. The CM role owns
// the timers and calls compression_instance::close_window() when deadline() is reached.
#include <cstdint>
#include <vector>

#include "ttethernet/sync/sync_types.h"

namespace tte {

// The fault-tolerant value FT of n >= 1 permanence pits (any order), as6802.md §3.4 step 3.
// Sorted p1 <= ... <= pn:
//   n = 1: p1          n = 2: (p1+p2)/2     n = 3: p2          n = 4: (p2+p3)/2
//   n = 5: (p2+p4)/2 (five_input_rule::midpoint_p2_p4, CoRE4INET)  or  p3 (median_p3, SAL)
//   n >= 6: the average of the k-th smallest and the k-th largest, k = max(f, 1) + 1:
//           drop max(f, 1) values at each end, as the n = 3..5 rows drop one. (The
//           reading "k = f + 1" of as6802.md would give the midrange (p1+pn)/2 for f = 0,
//           which follows a single outlier; we never drop fewer than the n = 5 row does.)
// Averages round towards the earlier pit (whole ps). Throws std::invalid_argument if n = 0.
ps_t fault_tolerant_value(std::vector<ps_t> pits, five_input_rule rule5, std::uint32_t faulty_sms = 1);
// The same over pits[0..n), which are left as they are (sorted in a copy on the stack for up
// to 64 inputs: no allocation per compression).
ps_t fault_tolerant_value(const ps_t* pits, std::size_t n, five_input_rule rule5, std::uint32_t faulty_sms);

// Output membership of a compressed PCF: the OR of the inputs' memberships.
std::uint32_t membership_or(const std::vector<std::uint32_t>& memberships);

struct compression_config {
    ps_t observation_window = 0;                  // OW
    std::uint32_t max_observation_windows = 1;    // f + 1
    ps_t calculation_overhead = 0;
    five_input_rule rule5 = five_input_rule::midpoint_p2_p4;
    std::uint32_t faulty_sms = 0;

    static compression_config from(const sync_params& p);
    // compressed pit - FT: the same whatever number of windows was used.
    ps_t constant_delay() const {
        return static_cast<ps_t>(max_observation_windows) * observation_window + calculation_overhead;
    }
};

struct compression_result {
    std::uint32_t integration_cycle = 0;
    std::uint32_t membership = 0;     // OR of the inputs
    ps_t fault_tolerant_pit = 0;      // FT
    ps_t compressed_pit = 0;          // FT + max_OW*OW + calc (local time)
    std::uint32_t inputs = 0;
    std::uint32_t windows_used = 0;
};

// Collects the permanent PCFs of one integration cycle number (as6802.md §3.4 steps 1-2).
// The first PCF opens an observation window [p1, p1 + OW]. When a window ends, another one
// opens if at least one further PCF became permanent in it (beyond the one that opened the
// collection) and fewer than max_observation_windows were used; otherwise collection stops.
// The compressed pit is FT + max_OW*OW + calc: C4's p1 + max_OW*OW + calc + (FT - p1).
// Since FT >= p1 and collection ends by p1 + max_OW*OW, it always lies after collection.
class compression_instance {
  public:
    compression_instance(const compression_config& cfg, std::uint32_t integration_cycle, ps_t first_pit,
                         std::uint32_t membership);

    std::uint32_t integration_cycle() const { return ic_; }
    bool collecting() const { return collecting_; }
    std::uint32_t windows_used() const { return windows_; }
    std::size_t inputs() const { return pits_.size(); }

    // Adds a PCF permanent at `pit`. Accepted while collecting, and afterwards only at the
    // very end of the last window (a PCF permanent at the same instant as the window end
    // belongs to that window, whatever order the two events are handled in).
    bool add(ps_t pit, std::uint32_t membership);

    // While collecting: the end of the current window; afterwards: the compressed pit.
    ps_t deadline() const;
    // The current window has ended: open another one or stop collecting.
    void close_window();

    compression_result result() const;

    // The local clock was stepped by `delta`: keep every pit at the same real time.
    void shift(ps_t delta);

  private:
    compression_config cfg_;
    std::uint32_t ic_;
    std::vector<ps_t> pits_;            // reserved once: one allocation per instance
    std::uint32_t membership_ = 0;      // OR of the inputs' memberships
    ps_t window_start_;
    std::size_t inputs_at_window_start_ = 1;   // the opening PCF does not count as "further"
    std::uint32_t windows_ = 1;
    bool collecting_ = true;
};

} // namespace tte
