#pragma once
// AS6802 compression master, high integrity (as6802.md §4.4; C4 `HICM`).
//
// States: INTEGRATE, UNSYNC, WAIT_4_CYCLE_START, TENTATIVE_SYNC, SYNC, STABLE. Unlike the
// SI CM it does not compress CAs and has no CA_ENABLED/WAIT_4_IN: it relays CS and CA
// frames, regenerated with TC 0 (C4), and reaches SYNC through TENTATIVE_SYNC when a
// compressed IN carries fewer bits than the sync thresholds ask for.
//
// Every transition of §4.4 is one row of the table in cm_hi_role.cpp (printable with
// transition_table_markdown()); the machinery the rows call is in cm_common.h.
//
// Choices where as6802.md leaves room:
//  - CS is relayed in UNSYNC only (INTEGRATE blocks it, as the SI CM and C4 do); CA is
//    relayed in the unsynchronised states INTEGRATE, UNSYNC, WAIT_4_CYCLE_START and
//    TENTATIVE_SYNC, and not in SYNC/STABLE, so that one babbling SM cannot send a running
//    cluster into a new coldstart (SMs go to WAIT_4_CYCLE_START_CS on any CA, §5.3);
//  - every adoption dispatches the CP, WAIT_4_CYCLE_START included: with a single CM per
//    channel the SMs would otherwise lose this channel while the CM waits;
//  - WAIT_4_CYCLE_START (entered from INTEGRATE with cm_integrate_to_wait <= popc <
//    cm_integrate_to_sync) waits int_cycle_duration + AW/2 for an in-schedule CP of a
//    later cycle with popc >= cm_wait_sync; such a CP re-aligns the clock at once and sets
//    the sync membership; on the timeout the CM goes to TENTATIVE_SYNC if one came, else
//    to UNSYNC;
//  - SYNC with too few bits falls back to TENTATIVE_SYNC keeping its schedule (no reset).
#include <string>

#include "ttethernet/sync/cm_common.h"

namespace tte {

class cm_hi_role final : public cm_base {
  public:
    cm_hi_role(const sync_params& p, sync_context& ctx) : cm_base(p, ctx) {}

    static std::string transition_table_markdown();
    static std::size_t transition_count();

  private:
    struct rules;   // the transition table with its guards and actions (cm_hi_role.cpp)
    void handle(const cm_input& in) override;
};

} // namespace tte
