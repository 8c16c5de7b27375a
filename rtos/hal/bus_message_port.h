#pragma once
// The message_port of a PE whose network interface sits on the node bus (paper Fig. 2): a
// message is a bus transaction to the interface's address carrying a network_extension that
// names its traffic class and virtual link (the protocol is in network_extension.h).
// send() is a write, latest() a read of the interface's receive buffer for the VL.
#include <cstdint>
#include <vector>

#include "rtos/hal/hal_if.h"
#include "rtos/kernel/message_port.h"

namespace tte::rtos {

// How a message of the software layer maps onto the network.
struct nic_route {
    message_id id = 0;
    traffic_class cls = traffic_class::tt;
    std::uint16_t vl = 0;
    std::uint32_t max_size = 64;   // bytes read back by latest()
};

class bus_message_port final : public message_port {
  public:
    bus_message_port(hal_if& hal, std::uint64_t nic_address, std::vector<nic_route> routes);

    void send(message_id id, const std::uint8_t* data, std::size_t size) override;
    message_view latest(message_id id) override;

  private:
    struct route_state {
        nic_route route;
        std::vector<std::uint8_t> buffer;
    };
    route_state& find(message_id id);
    hal_if& hal_;
    std::uint64_t address_;
    std::vector<route_state> routes_;   // sorted by id
};

} // namespace tte::rtos
