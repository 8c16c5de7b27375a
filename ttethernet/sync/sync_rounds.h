#pragma once
// The per-cycle machinery that synchronisation masters and clients share once they run
// the cyclic schedule (as6802.md §3.6, §3.7, §5.1, §5.2):
//  - the in-schedule test of a permanent IN PCF against smc_scheduled_receive_pit;
//  - one round of in-schedule PCFs, the best one per channel (receive port);
//  - the clock correction: mean deviation over the channels, applied as a clock step;
//  - out-of-schedule membership in two overlapping accumulators (async clique detection);
//  - clique rules (threshold and relative);
//  - the four cyclic events of an integration cycle as one-shot timers in local time;
//  - the events both roles' transition tables are written in, and helpers that make guards
//    explain themselves ("IN popcount 6 >= sm_integrate_to_sync 6").
// Plain C++; the roles own one smc_rounds each.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ttethernet/sync/sync_types.h"

namespace tte {

// Everything that can happen to an SM or SC.
enum class smc_event : std::uint8_t {
    power_on,
    timeout,        // the one asynchronous state timer (as6802.md §4.2 "timer")
    cs_permanent,
    ca_permanent,
    in_permanent,
    async_eval,     // smc_async_eval_pit = sm_dispatch_pit: async clique check, IN dispatch
    sync_eval,      // smc_sync_eval_pit: sync clique check, stable counting
    clock_corr,     // smc_clock_corr_pit
    async_rotate,   // int_cycle_duration - acceptance_window: retire one async accumulator
};
const char* to_string(smc_event e);

// Guard helpers: compare, and when the comparison holds write the reason into `why`
// ("<what> <value> >= <limit_name> <limit>"; an empty limit_name is left out).
bool at_least(std::string& why, const char* what, std::int64_t value, const char* limit_name, std::int64_t limit);
bool below(std::string& why, const char* what, std::int64_t value, const char* limit_name, std::int64_t limit);
// STABLE lost (as6802.md §4.2-§4.5): a weak round (`weak`, its comparison already in `why`)
// after at least num_unstable_cycles weak rounds; appends the counter comparison to `why`.
bool unstable_too_long(std::string& why, bool weak, std::uint32_t counter, std::uint32_t num_unstable_cycles);
// "12.3456 us": exact to the picosecond, trailing zeros dropped.
std::string format_us(ps_t t);

// Deviation (permanence pit - scheduled pit, local time) of an IN PCF that is in schedule:
// its integration cycle is the local one at its permanence pit and the deviation is within
// +-AW/2 (inclusive). nullopt when out of schedule.
std::optional<ps_t> schedule_deviation(const permanent_pcf& pcf, ps_t scheduled_pit, const sync_params& p);

// The in-schedule PCFs of one round, keeping per channel the best one: most membership
// bits; on a tie the later one (as6802.md §3.7).
class channel_round {
  public:
    struct entry {
        std::uint16_t port;
        std::uint32_t membership;
        ps_t deviation;
    };

    void offer(std::uint16_t port, std::uint32_t membership, ps_t deviation);
    void clear() { entries_.clear(); }
    bool empty() const { return entries_.empty(); }
    std::size_t channels() const { return entries_.size(); }
    const std::vector<entry>& entries() const { return entries_; }
    // Membership of the best PCF over all channels, by the same order; 0 if none.
    std::uint32_t best_membership() const;
    // Mean over channels of the deviation, truncated toward zero (off by < 1 ps); 0 if none.
    ps_t mean_deviation() const;

  private:
    static bool better(std::uint32_t membership, ps_t deviation, const entry& than);
    std::vector<entry> entries_;   // one per channel, in order of first arrival
};

// local_async_membership (as6802.md §5.2). The monitoring interval is longer than a
// cycle, so two accumulators overlap: every out-of-schedule PCF goes into both; the async
// eval reads the current one, and at int_cycle_duration - AW of the same cycle that one
// is cleared and the other becomes current. Each read therefore covers the last
// int_cycle_duration + AW. Independent of cycle-number parity, so it also works with an
// odd (or one) max_integration_cycles.
class async_membership {
  public:
    void add(std::uint32_t membership) { acc_[0] |= membership; acc_[1] |= membership; }
    std::uint32_t current() const { return acc_[cur_]; }
    void rotate() { acc_[cur_] = 0; cur_ ^= 1u; }
    void clear() { acc_ = {0, 0}; cur_ = 0; }
    // The current accumulator has taken every membership the other one has and more (it has
    // not been cleared since): both are empty when it is.
    bool empty() const { return acc_[cur_] == 0; }
    bool empty_after_rotate() const { return acc_[cur_ ^ 1u] == 0; }

  private:
    std::array<std::uint32_t, 2> acc_{0, 0};
    unsigned cur_ = 0;
};

enum class clique_kind : std::uint8_t { none, threshold, relative };
// Async clique detection: popc(async) >= threshold_async, or (relative detection) the
// async set is at least as large as our own clique: popc(async) >= local_sync_membership.
// The relative rule needs a non-empty async set; otherwise 0 >= 0 would fire whenever a
// round came in empty.
clique_kind detect_clique(std::uint32_t async_popcount, std::uint32_t threshold_async,
                          std::uint32_t sync_popcount, bool relative_detection);
// The same as a guard: true on a clique, with the deciding comparison in `why`
// ("async clique: popcount 4 >= sm_sync_async 3", "relative clique: ...").
bool clique_guard(std::string& why, std::uint32_t async_popcount, const char* threshold_name,
                  std::uint32_t threshold_async, std::uint32_t sync_popcount, bool relative_detection);

// Timer ids used by smc_rounds; the roles use state_timer_id for their state timer.
constexpr std::uint32_t state_timer_id = 0;
constexpr std::uint32_t first_cycle_timer_id = 1;

// How smc_rounds arms the two cyclic events that concern the async membership.
enum class async_events : std::uint8_t {
    // Every cycle, as ordinary timers.
    every_cycle,
    // The SM (its async eval also dispatches its IN, so it runs every cycle): the rotation as
    // in `lazy` below, a ranked timer armed only while the async membership holds a bit. The
    // same as every_cycle when no other cycle event shares the rotation's pit and a PCF is
    // permanent within a cycle of its reception (max_transmission_delay < int_cycle_duration:
    // then a rotation armed a cycle early runs before a PCF permanent at its pit anyway), and
    // the role steps its clock only through correct_clock() while the cycles run. Where the
    // first two do not hold, smc_rounds arms the rotation every_cycle instead.
    lazy_rotation,
    // Ranked timers (before every other action due at the same local time), every cycle:
    // the reference the lazy arming below must reproduce exactly (tests compare the two).
    ranked_every_cycle,
    // Ranked timers armed only while the async membership holds a bit (the SC, when its async
    // thresholds are >= 1): with both accumulators empty the async eval then finds no clique
    // (the relative rule needs a bit too) and a rotation changes nothing, so neither needs to run.
    // The first out-of-schedule PCF arms them at their next pits after its permanence pit;
    // a rotation that leaves both accumulators empty, or an eval that finds them empty, does
    // not re-arm its timer. The grid is kept meanwhile: a pit the local time has reached
    // counts as passed even if a clock correction later steps back over it. The role must
    // rotate at every async_rotate event.
    lazy,
};

class smc_rounds {
  public:
    smc_rounds(const sync_params& p, sync_context& ctx, async_events arming = async_events::every_cycle);

    // --- PCFs ---
    std::optional<ps_t> in_schedule(const permanent_pcf& pcf) const {
        return schedule_deviation(pcf, p_.smc_scheduled_receive_pit, p_);
    }
    void accept(std::uint16_t port, std::uint32_t membership, ps_t deviation) {
        round_.offer(port, membership, deviation);
    }
    // An out-of-schedule PCF that became permanent at local time `pit`.
    void accept_out_of_schedule(std::uint32_t membership, ps_t pit);
    std::uint32_t best_membership() const { return round_.best_membership(); }
    std::uint32_t async_current() const { return async_.current(); }
    const channel_round& round() const { return round_; }

    // At smc_clock_corr_pit: clock_corr = mean deviation over channels; local -= clock_corr.
    // Returns clock_corr (0, and no step, for an empty round). Clears the round. A zero
    // correction of a non-empty round is still stepped (by 0), so that a trace of the
    // steps shows every cycle's correction.
    ps_t correct_clock();
    void rotate_async() { async_.rotate(); }

    // --- cyclic events ---
    // Arms each cyclic event at its first occurrence at or after local time `from`.
    void start_cycles(ps_t from);
    void stop_cycles();
    bool cycles_running() const { return running_; }
    // The event behind timer `id` (re-armed for the next cycle), or nullopt when `id` is
    // not a running cycle timer.
    std::optional<smc_event> on_timer(std::uint32_t id);

    // Stop the cycles, forget the round and the async membership (as6802.md §5.3 reset).
    void reset();

  private:
    static constexpr std::size_t cycle_event_count = 4;
    static constexpr smc_event cycle_events[cycle_event_count] = {smc_event::async_eval, smc_event::sync_eval,
                                                                  smc_event::clock_corr, smc_event::async_rotate};
    static constexpr std::size_t async_eval_k = 0, async_rotate_k = 3;
    bool ranked(std::size_t k) const;   // cycle event k is a ranked timer
    bool lazy(std::size_t k) const;     // ... armed only while the async membership holds a bit
    ps_t pit_of(std::size_t k) const;
    void arm(std::size_t k);   // cycle timer k at at_[k]
    // Lazy arming: move the grid of the async events not armed past local time `local` (a
    // pit at `local` itself counts as passed: a ranked timer runs first).
    void pass_unarmed(ps_t local);

    const sync_params& p_;
    sync_context& ctx_;
    channel_round round_;
    async_membership async_;
    bool running_ = false;
    const async_events arming_;
    std::array<ps_t, cycle_event_count> at_{};   // local time each cycle timer is armed at (its next pit)
    std::array<bool, cycle_event_count> armed_{};
    // p_.int_cycle_duration, next to at_: the timers re-arm every cycle, and p_ (the device's
    // parameters) is a cache line elsewhere, cold in a large network.
    const ps_t cycle_;
};

} // namespace tte
