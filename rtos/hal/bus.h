#pragma once
// The intra-node bus (paper §3.1.3): a TLM-2.0 interconnect with any number of initiators
// (the HAL, DMA-capable devices) and targets (sensors, actuators, the network interface),
// an address map and a configurable latency.
//
// Loosely timed. Each transaction occupies the bus for `latency`; a transaction issued while
// the bus is busy starts when it is free (arbitration in call order), and the total is
// annotated on the transaction's delay, to which the target may add its own. The target
// sees the address relative to the base of its range. b_transport never wait()s, so
// initiators may call it from SC_METHODs. Unmapped addresses: TLM_ADDRESS_ERROR_RESPONSE.
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include "ttethernet/core/time.h"

namespace tte::rtos {

struct bus_params {
    ps_t latency = 0;   // per transaction, simulation-time ps
};

class bus : public sc_core::sc_module {
  public:
    // Initiators bind to `in`; targets are bound to `out` by connect(). Either may be empty.
    tlm_utils::multi_passthrough_target_socket<bus, 32, tlm::tlm_base_protocol_types, 0,
                                               sc_core::SC_ZERO_OR_MORE_BOUND> in;
    tlm_utils::multi_passthrough_initiator_socket<bus, 32, tlm::tlm_base_protocol_types, 0,
                                                  sc_core::SC_ZERO_OR_MORE_BOUND> out;

    bus(sc_core::sc_module_name name, const bus_params& p);

    // Bind `target` to the next binding of `out` and map [base, base + size) to it.
    template <typename TargetSocket>
    void connect(TargetSocket& target, std::uint64_t base, std::uint64_t size, std::string label = {}) {
        out.bind(target);
        map(base, size, std::move(label));
    }

    struct range {
        std::uint64_t base = 0, size = 0;
        std::size_t target = 0;   // index of the `out` binding
        std::string label;
    };
    const std::vector<range>& address_map() const { return map_; }
    std::uint64_t transactions() const { return transactions_; }
    const bus_params& params() const { return params_; }

  private:
    void map(std::uint64_t base, std::uint64_t size, std::string label);
    const range* decode(std::uint64_t address, std::uint64_t length) const;
    void b_transport(int from, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned int transport_dbg(int from, tlm::tlm_generic_payload& gp);

    bus_params params_;
    std::vector<range> map_;   // sorted by base
    std::size_t targets_ = 0;
    ps_t busy_until_ = 0;
    std::uint64_t transactions_ = 0;
};

} // namespace tte::rtos
