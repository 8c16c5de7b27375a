#pragma once
// AS6802 synchronisation client (as6802.md §4.5): integrates on the compression masters'
// IN PCFs and corrects its clock like an SM, but never transmits. States INTEGRATE,
// SYNC, STABLE; one transition table (sc_role.cpp) behind handle(), and the acceptance,
// correction and clique logic of sync_rounds.h shared with the SM.
//
// An SC cannot coldstart, so INTEGRATE has no timer: after power-on or a restart it
// waits for an IN PCF with enough membership, however long that takes.
#include <cstdint>
#include <optional>
#include <string>

#include "ttethernet/sync/sync_rounds.h"
#include "ttethernet/sync/sync_types.h"

namespace tte {

struct sc_stats {
    std::uint64_t restarts = 0;
    std::uint64_t clock_corrections = 0;
};

class sc_role : public sync_role {
  public:
    // `arming`: lazy (async eval and rotation only while the async membership holds a bit);
    // ranked_every_cycle gives the same behaviour with every cycle event armed (tests).
    sc_role(const sync_params& p, sync_context& ctx, async_events arming = async_events::lazy);

    void power_on() override;
    void on_permanent(const permanent_pcf& pcf) override;
    void on_timer(std::uint32_t id) override;
    sync_state state() const override { return state_; }
    sync_role_kind kind() const override { return sync_role_kind::sc; }
    std::uint32_t local_integration_cycle() const override;

    std::uint32_t local_sync_membership() const { return popcount(sync_membership_); }
    std::uint32_t sync_membership_bits() const { return sync_membership_; }
    std::uint32_t local_async_membership() const { return rounds_.async_current(); }
    std::uint32_t stable_cycle_counter() const { return stable_counter_; }
    ps_t last_clock_corr() const { return last_clock_corr_; }
    const sc_stats& stats() const { return stats_; }

    static std::string transition_table_markdown();

    struct input {
        smc_event event;
        const permanent_pcf* pcf = nullptr;   // IN events
        std::uint32_t popcount = 0;           // PCF, sync (sync eval) or async (async eval) popcount
        std::optional<ps_t> deviation{};      // IN: set iff in schedule
    };

  private:
    struct rules;   // the transition table with its guards and actions (sc_role.cpp)
    void handle(const input& in);
    void reset();

    const sync_params& p_;
    sync_context& ctx_;
    smc_rounds rounds_;

    sync_state state_ = sync_state::init;
    std::uint32_t sync_membership_ = 0;
    std::uint32_t stable_counter_ = 0;
    ps_t last_clock_corr_ = 0;
    sc_stats stats_;
};

} // namespace tte
