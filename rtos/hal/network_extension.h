#pragma once
// Generic-payload extension for bus transactions to the node's network interface (the
// TTEthernet end system as a TLM-2.0 target on the node bus; paper §3.1.3: "Generic payload
// extensions are added to show which traffic class the Ethernet frame belongs to").
//
// The network-interface protocol (what a target at the NIC's address range must do):
//  - WRITE with this extension: the data is the payload of the next message on virtual
//    link `vl` of class `cls` (for TT: the state buffer sent at the VL's next dispatch;
//    for RC/BE: a frame to queue). The address is ignored (the extension names the VL).
//  - READ with this extension: copy the last received payload of VL `vl` into the data
//    (at most the data length) and fill in `length` (bytes of the payload), `received`
//    (simulation time it arrived, -1 if none) and `count` (payloads received so far). A
//    read never blocks and never consumes: state-message semantics.
//  - Without the extension: TLM_COMMAND_ERROR_RESPONSE (the NIC has no plain registers).
// loopback_nic (rtos/hal) implements this protocol for tests.
#include <cstdint>

#include <tlm>

#include "ttethernet/core/frame.h"

namespace tte::rtos {

class network_extension : public tlm::tlm_extension<network_extension> {
  public:
    // --- set by the initiator ---
    traffic_class cls = traffic_class::tt;
    std::uint16_t vl = 0;   // CT-ID (TT/RC) or BE flow
    // --- filled by the network interface on reads ---
    std::uint32_t length = 0;
    ps_t received = -1;
    std::uint64_t count = 0;

    tlm::tlm_extension_base* clone() const override { return new network_extension(*this); }
    void copy_from(const tlm::tlm_extension_base& other) override {
        *this = static_cast<const network_extension&>(other);
    }
};

} // namespace tte::rtos
