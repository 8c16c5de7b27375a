#pragma once
// AS6802 synchronisation master (as6802.md §4.2): startup (coldstart and integration),
// the cyclic IN dispatch, clock correction from the compression masters' PCFs, and
// synchronous / asynchronous clique detection with restart (§5).
//
// Every transition of §4.2 is one row of the table in sm_role.cpp; handle() is the only
// place the state changes, and every change is reported through
// sync_context::state_changed with a reason naming the event and its numbers.
//
// Time: the device's local clock is the SM's clock. "local_clock := X; IC := n" is one
// clock step (alignment_step), the integration cycle number is read off the clock
// (cycle_of), and timers are one-shot in local time, armed after any step of the same
// action. Timer ids: 0 the state timer, 1..4 the cyclic events (sync_rounds.h).
//
// Deliberate differences from CoRE4INET (as6802.md §4.2 "bugs to avoid"):
//  - the CA acceptance window in FLOOD is ca_round_trip +- ca_acceptance_window/2 after
//    the own CA (inclusive at both ends);
//  - TENTATIVE_SYNC -> STABLE is reachable: the "in between" rows follow the SYNC row;
//  - the WAIT_4_CYCLE_START timeout tests the sync membership the right way round;
//  - sync domain and priority come from sync_params; CA carries the cycle its clock reads
//    (0, the cycle just reset to) like CS, not a hard-coded 64.
#include <cstdint>
#include <optional>
#include <string>

#include "ttethernet/sync/sync_rounds.h"
#include "ttethernet/sync/sync_types.h"

namespace tte {

struct sm_stats {
    std::uint64_t restarts = 0;        // clique or sync loss, from TENTATIVE/SYNC/STABLE/WAIT_4_CYCLE_START
    std::uint64_t cs_sent = 0;
    std::uint64_t ca_sent = 0;
    std::uint64_t in_sent = 0;
    std::uint64_t clock_corrections = 0;
};

class sm_role : public sync_role {
  public:
    // `arming`: lazy_rotation (the async rotation only while the async membership holds a
    // bit, where that is the same as every cycle: async_events); every_cycle for comparison.
    sm_role(const sync_params& p, sync_context& ctx, std::uint32_t own_bit_index,
            async_events arming = async_events::lazy_rotation);

    void power_on() override;
    void on_permanent(const permanent_pcf& pcf) override;
    void on_timer(std::uint32_t id) override;
    sync_state state() const override { return state_; }
    sync_role_kind kind() const override { return sync_role_kind::sm; }
    std::uint32_t local_integration_cycle() const override;

    // popcount of the membership the last sync evaluation found (own bit after a CA).
    std::uint32_t local_sync_membership() const { return popcount(sync_membership_); }
    std::uint32_t sync_membership_bits() const { return sync_membership_; }
    std::uint32_t local_async_membership() const { return rounds_.async_current(); }
    std::uint32_t stable_cycle_counter() const { return stable_counter_; }
    ps_t last_clock_corr() const { return last_clock_corr_; }
    const sm_stats& stats() const { return stats_; }
    std::uint32_t own_bit() const { return own_bit_; }

    static std::string transition_table_markdown();

    // One event as the table sees it.
    struct input {
        smc_event event;
        const permanent_pcf* pcf = nullptr;   // CS/CA/IN events
        std::uint32_t popcount = 0;           // PCF, sync (sync eval) or async (async eval) popcount
        std::optional<ps_t> deviation{};      // IN: set iff in schedule
    };

  private:
    struct rules;   // the transition table with its guards and actions (sm_role.cpp)
    void handle(const input& in);

    // --- helpers ---
    // as6802.md §4.2 "reset": clock (to cycle 0, position 0), cycle counter, memberships,
    // stable counter := 0; cyclic events stopped; state timer cancelled.
    void reset();
    void restart(ps_t timeout, const char* timer_name, bool send_cs);
    void align_clock(std::uint32_t cycle, ps_t pit, const char* why);
    void adopt(const permanent_pcf& pcf);
    void arm_state_timer(ps_t duration, const char* name);
    void cancel_state_timer();
    void send(pcf_type type);
    std::uint32_t own_mask() const { return 1u << own_bit_; }

    const sync_params& p_;
    sync_context& ctx_;
    std::uint32_t own_bit_;
    smc_rounds rounds_;

    sync_state state_ = sync_state::init;
    std::uint32_t sync_membership_ = 0;
    std::uint32_t stable_counter_ = 0;
    std::optional<ps_t> ca_sent_at_;          // FLOOD: local time of the own CA
    const char* state_timer_name_ = "timer";
    ps_t last_clock_corr_ = 0;
    sm_stats stats_;
};

} // namespace tte
