#pragma once
// A device's local clock as a mapping between simulation time and local time (paper
// §3.1.2, design.md "Time"): it never ticks. Local time is piecewise linear in simulation
// time: local(t) = base_local + (t - base_sim) * (1 + drift), with the drift given in
// parts per billion. A perfect clock has drift 0 and offset 0.
//
// Devices schedule actions in local time and convert to simulation time with sim_at();
// the synchronisation service (a later issue) corrects the clock through correct().
#include <cstdint>
#include <limits>

#include "ttethernet/core/time.h"

namespace tte {

class local_clock {
  public:
    local_clock() = default;
    // `tick` > 1 ps: local time advances in steps of one tick (a counter clocked at 1/tick).
    explicit local_clock(std::int64_t drift_ppb, ps_t tick = 1)
        : drift_ppb_(drift_ppb), tick_(tick < 1 ? 1 : tick), inverse_rate_(inverse_of_rate(drift_ppb)) {}

    // Local time at simulation time `sim` (>= the last correction).
    ps_t local_at(ps_t sim) const;
    // Earliest simulation time at which the local time is >= `local`.
    ps_t sim_at(ps_t local) const;
    // The local time then is `local` or less than this much past it: one step of the local
    // time, at most two ticks of at most 2 ps per ps (the loader bounds drifts below 1e9 ppb).
    ps_t reach_slack() const { return 2 * tick_ + 2; }
    ps_t local_now() const { return local_at(now_ps()); }

    // Step the local time by `delta` at simulation time `sim` (state correction).
    void correct(ps_t sim, ps_t delta);
    // From simulation time `sim` on, run with a new drift (no step).
    void set_drift(ps_t sim, std::int64_t drift_ppb);
    std::int64_t drift_ppb() const { return drift_ppb_; }
    ps_t tick() const { return tick_; }
    // Changes with every correct() and set_drift(): times converted before are stale.
    std::uint64_t version() const { return version_; }

  private:
    static constexpr std::int64_t billion = 1'000'000'000;
    ps_t base_sim_ = 0;
    ps_t base_local_ = 0;
    std::int64_t drift_ppb_ = 0;
    ps_t tick_ = 1;
    std::uint64_t version_ = 0;
    std::uint64_t inverse_rate_ = inverse_of_rate(0);   // floor((2^64 - 1) / (1e9 + drift)), 0: none
    static constexpr ps_t max_fast_span = std::numeric_limits<std::int64_t>::max() / billion;
    static std::uint64_t inverse_of_rate(std::int64_t drift_ppb);
    // The unquantised local time (ps) at `sim`.
    ps_t raw_local_at(ps_t sim) const;
    // ceil(span * 1e9 / (1e9 + drift)), exact.
    ps_t ceil_scaled(ps_t span) const;
};

} // namespace tte
