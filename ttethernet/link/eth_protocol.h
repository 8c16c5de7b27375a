#pragma once
// The TLM-2.0 protocol of an Ethernet wire (style.md §5.4): our own payload type, so an
// Ethernet socket cannot be bound to a memory-mapped one by mistake.
//
// A transmitting port calls b_transport(start) at the instant the first bit leaves and,
// for preemption, b_transport(abort) when it cuts the frame short. The link calls the
// receiving port's b_transport(start) at the instant the last bit arrives. b_transport
// never waits, so SC_METHODs may call it; `delay` is always zero.
#include <cstdint>

#include <tlm>

#include "ttethernet/core/frame.h"

namespace tte {

enum class eth_command : std::uint8_t { start, abort };

struct eth_transaction {
    eth_command command = eth_command::start;
    frame_ref frame;
    ps_t first_bit = 0;   // when the first bit left the transmitter
};

struct eth_protocol {
    using tlm_payload_type = eth_transaction;
    using tlm_phase_type = tlm::tlm_phase;
};

using eth_initiator_socket = tlm::tlm_initiator_socket<32, eth_protocol>;
using eth_target_socket = tlm::tlm_target_socket<32, eth_protocol>;

// Receiving side of a wire: only b_transport is meaningful. (The TLM convenience sockets
// assume the generic payload's memory manager, so we bind the interfaces directly.)
class eth_receiver_if : public tlm::tlm_fw_transport_if<eth_protocol> {
  public:
    tlm::tlm_sync_enum nb_transport_fw(eth_transaction&, tlm::tlm_phase&, sc_core::sc_time&) override {
        return tlm::TLM_COMPLETED;
    }
    bool get_direct_mem_ptr(eth_transaction&, tlm::tlm_dmi&) override { return false; }
    unsigned int transport_dbg(eth_transaction&) override { return 0; }
};

// Sending side of a wire: a wire has no backward path.
class eth_sender_if : public tlm::tlm_bw_transport_if<eth_protocol> {
  public:
    tlm::tlm_sync_enum nb_transport_bw(eth_transaction&, tlm::tlm_phase&, sc_core::sc_time&) override {
        return tlm::TLM_COMPLETED;
    }
    void invalidate_direct_mem_ptr(sc_dt::uint64, sc_dt::uint64) override {}
};

} // namespace tte
