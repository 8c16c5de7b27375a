#pragma once
// The hardware abstraction layer of a node (paper §3.1.1, "PE Integration"): a hierarchical
// channel that implements hal_if for the RTOS by starting transactions on the node bus, and
// collects the IRQs of all peripherals and forwards them to the RTOS.
//
//   peripherals ──irq──► irq_in ┐                 ┌─► cpu ──► rtos.irq_in
//                               └──── hal ────────┤
//   rtos.hal_port ──────────────►  hal_if         └─► bus_socket ──► bus
//
// Any number of peripheral sc_port<irq_if> bind to irq_in. Transactions are loosely timed
// generic payloads (one payload object, reused: no allocation per access).
#include <cstdint>
#include <map>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "rtos/hal/hal_if.h"
#include "rtos/hal/irq_if.h"

namespace tte::rtos {

class hal : public sc_core::sc_module, public hal_if, public irq_if {
  public:
    tlm_utils::simple_initiator_socket_optional<hal> bus_socket;   // optional: an IRQ-only HAL
    sc_core::sc_export<irq_if> irq_in;
    sc_core::sc_port<irq_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> cpu;

    explicit hal(sc_core::sc_module_name name);

    bus_result read(std::uint64_t address, std::uint8_t* data, std::uint32_t size,
                    network_extension* ext = nullptr) override;
    bus_result write(std::uint64_t address, const std::uint8_t* data, std::uint32_t size,
                     network_extension* ext = nullptr) override;
    void raise(std::uint32_t line) override;

    std::uint64_t transactions() const { return transactions_; }
    std::uint64_t irqs(std::uint32_t line) const;

  private:
    bus_result transport(tlm::tlm_command cmd, std::uint64_t address, std::uint8_t* data, std::uint32_t size,
                         network_extension* ext);
    tlm::tlm_generic_payload gp_;
    std::uint64_t transactions_ = 0;
    std::map<std::uint32_t, std::uint64_t> irqs_;
};

} // namespace tte::rtos
