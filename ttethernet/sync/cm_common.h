#pragma once
// What the standard-integrity and the high-integrity compression master share
// (as6802.md §3.4–§3.7, §4.3, §4.4, §5): the compression data path, the dispatch of
// compressed PCFs, integration ("local_clock := cm_scheduled_pit"), the in-schedule test
// and the best compressed pit of a round, clock correction, async membership, the cyclic
// events and restart. The two roles (cm_si_role.h, cm_hi_role.h) add their transition
// tables; every state change happens in their handle().
//
// Data path, independent of the state: every permanent IN PCF feeds the compression
// instance of its integration cycle number; when an instance yields its compressed pit
// (CP), the state machine sees a `compressed_in` event at that pit. CS and CA PCFs are
// events of their own; what happens to them (relay, compress, block) is in the tables.
//
// Time. Two kinds of deadlines live in local time but mean different things:
//  - the cyclic schedule (sync eval, clock correction, async rotation) and the state
//    timers are local-clock events: a clock step moves them with the clock;
//  - observation windows, compressed pits and dispatch delays measure intervals between
//    real events: on every clock step the role moves them by the step, so that they keep
//    their real time. step_clock() below does both.
//
// Timer ids: 0 state timer, 1..3 cyclic events, 4 dispatches, 8..15 IN compressions,
// 16..19 CA compressions.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ttethernet/sync/compression.h"
#include "ttethernet/sync/state_table.h"
#include "ttethernet/sync/sync_rounds.h"
#include "ttethernet/sync/sync_types.h"

namespace tte {

// Everything that can happen to a CM.
enum class cm_event : std::uint8_t {
    power_on,
    timeout,         // the one asynchronous state timer
    cs_permanent,
    ca_permanent,
    compressed_in,   // a compression instance of IN PCFs reached its compressed pit
    compressed_ca,   // the same for CA PCFs (SI CM)
    sync_eval,       // cm_sync_eval_pit (= cm_async_eval_pit): clique detection, stable counting
    clock_corr,      // cm_clock_corr_pit
};
const char* to_string(cm_event e);

// One event as the tables see it.
struct cm_input {
    cm_event event = cm_event::power_on;
    const permanent_pcf* pcf = nullptr;   // cs_permanent, ca_permanent
    compression_result cp;                // compressed_in, compressed_ca
    std::optional<ps_t> deviation;        // compressed_in: CP - cm_scheduled_pit, set iff in schedule
    std::uint32_t popcount = 0;           // compressed_*: of the CP; sync_eval: local sync membership
    std::uint32_t async_popcount = 0;     // sync_eval: local async membership

    static cm_input of(cm_event e) {
        cm_input in;
        in.event = e;
        return in;
    }
};

struct cm_stats {
    std::uint64_t compressions_in = 0, compressions_ca = 0;
    std::uint64_t compression_overflows = 0;   // PCFs dropped: every compression slot busy
    std::uint64_t in_dispatched = 0, ca_dispatched = 0, cs_relayed = 0, ca_relayed = 0;
    std::uint64_t clock_corrections = 0;
    std::uint64_t restarts = 0;
};

class cm_base : public sync_role {
  public:
    cm_base(const sync_params& p, sync_context& ctx);

    void power_on() override { handle(cm_input::of(cm_event::power_on)); }
    void on_permanent(const permanent_pcf& pcf) override;
    void on_timer(std::uint32_t id) override;
    sync_state state() const override { return state_; }
    sync_role_kind kind() const override { return sync_role_kind::cm; }
    std::uint32_t local_integration_cycle() const override { return cycle_of(ctx_.local_now(), p_); }

    // popcount of the membership the last sync evaluation (or integration) found.
    std::uint32_t local_sync_membership() const { return popcount(sync_membership_); }
    std::uint32_t local_async_membership() const { return async_.current(); }
    std::uint32_t stable_cycle_counter() const { return stable_counter_; }
    ps_t last_clock_corr() const { return last_clock_corr_; }
    const cm_stats& stats() const { return stats_; }

    static constexpr std::uint32_t state_timer = 0;
    static constexpr std::uint32_t sync_eval_timer = 1, clock_corr_timer = 2, async_rotate_timer = 3;
    static constexpr std::uint32_t dispatch_timer = 4;
    static constexpr std::uint32_t first_in_slot_timer = 8, in_slot_count = 8;
    static constexpr std::uint32_t first_ca_slot_timer = 16, ca_slot_count = 4;

  protected:
    virtual void handle(const cm_input& in) = 0;

    // The state change of a table row (nothing if `to` is the current state).
    void change_state(sync_state to, cm_event event, std::string why);

    // --- actions shared by both tables ---
    void arm_state_timer(ps_t duration, const char* name);
    // as6802.md §5.3 reset: cyclic events stopped, pending IN dispatch dropped, round,
    // memberships and stable counter := 0, state timer cancelled. The local clock is left
    // alone: nothing reads it until the next integration aligns it; compression instances
    // in progress go on (the compression function runs whatever the state).
    void reset();
    void restart();   // reset; timer := cm_restart_timeout
    // Integration: local_clock := cm_scheduled_pit at the CP, IC := its IC; dispatch the CP
    // dispatch_delay later; start the cyclic schedule (SYNC, TENTATIVE_SYNC).
    void adopt(const compression_result& cp);
    // The same without the cyclic schedule (HI WAIT_4_CYCLE_START): wait one cycle for a
    // confirming CP; timer := int_cycle_duration + AW/2.
    void adopt_and_wait(const compression_result& cp);
    // A confirming CP in WAIT_4_CYCLE_START: local_clock -= deviation at once; dispatch.
    void realign(const compression_result& cp, ps_t deviation);
    // An in-schedule CP: keep it if it is the best of the round, and dispatch the best.
    void keep_best(const compression_result& cp, ps_t deviation);
    void note_async(std::uint32_t membership) { async_.add(membership); }
    // At cm_clock_corr_pit: local_clock -= (best CP - cm_scheduled_pit); the round ends.
    void correct_clock();
    void start_cycles();
    void count_cycle() { ++stable_counter_; }
    void zero_counter() { stable_counter_ = 0; }
    // CS/CA relay: the same fields, TC 0, our sync domain and priority.
    void relay(const permanent_pcf& pcf);
    void compress_ca(const permanent_pcf& pcf);
    void dispatch_compressed_ca(const compression_result& cp);

    // --- what guards read ---
    const sync_thresholds& th() const { return p_.thresholds; }
    bool waiting_confirms(const cm_input& in) const;   // a CP of a later cycle than the adopted one
    std::uint32_t sync_membership_bits() const { return sync_membership_; }

    const sync_params& p_;
    sync_context& ctx_;
    sync_state state_ = sync_state::init;
    const char* state_timer_name_ = "timer";
    cm_stats stats_;

  private:
    struct round_best {   // the best in-schedule CP of the current cycle
        bool valid = false;
        std::uint32_t cycle = 0;
        std::uint32_t membership = 0;
        ps_t deviation = 0;
    };
    struct pending_dispatch {
        ps_t at;   // local time
        pcf_fields fields;
    };
    template <std::size_t N>
    using slots = std::array<std::optional<compression_instance>, N>;

    static bool better(std::uint32_t membership, ps_t deviation, const round_best& than);
    template <std::size_t N>
    void feed(slots<N>& s, std::uint32_t first_timer, const permanent_pcf& pcf);
    template <std::size_t N>
    void on_slot_timer(slots<N>& s, std::uint32_t first_timer, std::uint32_t index, cm_event event);
    cm_input compressed_input(cm_event event, const compression_result& cp) const;

    void integrate(const compression_result& cp);
    // Step the local clock and keep every real-time deadline at its real time.
    void step_clock(ps_t delta, const char* why);
    void queue_dispatch(ps_t at, const pcf_fields& f);
    void drop_pending(pcf_type t);
    void arm_dispatch_timer();
    void dispatch_due();
    pcf_fields own_pcf(pcf_type t, std::uint32_t integration_cycle, std::uint32_t membership) const;
    ps_t dispatch_at(const compression_result& cp) const;
    ps_t cycle_pit(std::uint32_t id) const;
    void on_cycle_timer(std::uint32_t id);
    void stop_cycles();

    compression_config compression_;
    slots<in_slot_count> in_slots_;
    slots<ca_slot_count> ca_slots_;
    std::vector<pending_dispatch> pending_;   // ordered by `at`
    round_best round_;
    async_membership async_;
    std::uint32_t sync_membership_ = 0;
    std::uint32_t stable_counter_ = 0;
    std::uint32_t adopted_cycle_ = 0;         // WAIT_4_CYCLE_START: the cycle adopted on entry
    ps_t last_clock_corr_ = 0;
    bool cycles_running_ = false;
    std::array<ps_t, async_rotate_timer + 1> cycle_at_{};   // by timer id: local time it is armed at
};

// Transition rows of both CM tables.
template <class Role>
using cm_transition = transition<Role, cm_event, cm_input>;

} // namespace tte
