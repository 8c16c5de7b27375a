#pragma once
// A network interface target for the node bus that implements the protocol of
// network_extension.h over a loopback_message_port (keyed by VL). Several loopback_nics on
// one loopback_message_port join their nodes like a network; the end system of the
// TTEthernet model takes its place in a full virtual prototype.
#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "rtos/kernel/loopback_message_port.h"

namespace tte::rtos {

class loopback_nic : public sc_core::sc_module {
  public:
    tlm_utils::simple_target_socket<loopback_nic> socket;

    loopback_nic(sc_core::sc_module_name name, loopback_message_port& network);

  private:
    // Writes reach the network at now + delay; reads sample the receive buffer when issued.
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    loopback_message_port& network_;
};

} // namespace tte::rtos
