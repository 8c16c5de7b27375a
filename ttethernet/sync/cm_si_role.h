#pragma once
// AS6802 compression master, standard integrity (as6802.md §4.3; C4 `SICM`).
//
// States: INTEGRATE, UNSYNC, CA_ENABLED, WAIT_4_IN, SYNC, STABLE. Coldstart as the CM sees
// it (§4.6): in UNSYNC the first permanent CS is relayed to all ports and the CM enters
// CA_ENABLED, where it compresses the SMs' CAs and relays each compressed CA after
// dispatch_delay; on cm_ca_enabled_timeout it waits in WAIT_4_IN for a compressed IN with
// enough bits and adopts it. INTEGRATE blocks CS and CA.
//
// Every transition of §4.3 is one row of the table in cm_si_role.cpp (printable with
// transition_table_markdown()); the machinery the rows call is in cm_common.h.
//
// Choices where as6802.md leaves room (see also cm_common.h):
//  - every restart into INTEGRATE (clique or sync loss) arms cm_restart_timeout, so that a
//    CM that finds no cluster to re-integrate into goes on to UNSYNC (§5.3);
//  - UNSYNC compresses CAs (to notice a coldstart whose CS it missed) but does not relay
//    the compressed CA; the guard is popcount > cm_sync_sync, strictly, as in §4.3;
//  - CS and CA are ignored in CA_ENABLED (CS), WAIT_4_IN, SYNC and STABLE.
#include <string>

#include "ttethernet/sync/cm_common.h"

namespace tte {

class cm_si_role final : public cm_base {
  public:
    cm_si_role(const sync_params& p, sync_context& ctx) : cm_base(p, ctx) {}

    static std::string transition_table_markdown();
    static std::size_t transition_count();

  private:
    struct rules;   // the transition table with its guards and actions (cm_si_role.cpp)
    void handle(const cm_input& in) override;
};

} // namespace tte
