#pragma once
// How tasks exchange state messages with tasks on other nodes (paper §3.1.1, "Inter-task
// communication"): the RTOS hands a task's outgoing messages to a message_port when the task
// finishes, and a task reads the last received value of an incoming message when it starts.
//
// This is the seam to the network. Implementations:
//  - loopback_message_port (rtos/kernel): a stand-in network for tests, optionally with TT
//    slots on a clock and a fixed latency;
//  - bus_message_port (rtos/hal): over the HAL and the node's TLM-2.0 bus to a network
//    interface target (the TTEthernet end system's host interface, see network_extension.h);
//  - cosim::node_message_port (cosim/elab/nodes.h): directly on an end system's host_if
//    (ttethernet/endsystem/host_if.h), what the scenario's `nodes:` elaborate to.
//
// State-message semantics: reading never blocks and never consumes; the last received value
// is kept until a newer one arrives. A message is identified by a 16-bit id that the
// deployment maps to a virtual link (by default the VL's CT-ID itself).
#include <cstddef>
#include <cstdint>

#include "ttethernet/core/time.h"

namespace tte::rtos {

using message_id = std::uint16_t;

// The last received value of a message. `data` stays valid until the next call on the port
// for the same message; count == 0 means nothing has been received yet (data is null).
struct message_view {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    ps_t received = -1;        // simulation time the value became readable
    std::uint64_t count = 0;   // values received so far
    bool valid() const { return count > 0; }
};

class message_port {
  public:
    virtual ~message_port() = default;
    // Hand `size` bytes of message `id` to the network now. Never blocks.
    virtual void send(message_id id, const std::uint8_t* data, std::size_t size) = 0;
    // The last received value of message `id`. Never blocks.
    virtual message_view latest(message_id id) = 0;
};

} // namespace tte::rtos
