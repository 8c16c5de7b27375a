#pragma once
// What the RTOS asks of its hardware abstraction layer (paper §3.1.1, "PE Integration": the
// RTOS is connected to the HAL through an sc_port parameterised with this interface, and
// the HAL turns each call into a bus transaction).
//
// Loosely timed: a call returns at once with the data (read) or with the write handed to
// the bus; `delay` is the latency annotated along the path (bus + target), i.e. the write
// takes effect at the device at now + delay. A task's WCET is taken to include its I/O
// accesses, so the RTOS does not add `delay` to the execution time. Neither call wait()s,
// so the RTOS's SC_METHOD can call them.
#include <cstdint>

#include <systemc>
#include <tlm>

#include "rtos/hal/network_extension.h"
#include "ttethernet/core/time.h"

namespace tte::rtos {

struct bus_result {
    tlm::tlm_response_status status = tlm::TLM_INCOMPLETE_RESPONSE;
    ps_t delay = 0;
    bool ok() const { return status == tlm::TLM_OK_RESPONSE; }
};

class hal_if : public virtual sc_core::sc_interface {
  public:
    // `ext` (optional) travels with the transaction; a network interface fills its
    // received/length/count fields on reads.
    virtual bus_result read(std::uint64_t address, std::uint8_t* data, std::uint32_t size,
                            network_extension* ext = nullptr) = 0;
    virtual bus_result write(std::uint64_t address, const std::uint8_t* data, std::uint32_t size,
                             network_extension* ext = nullptr) = 0;
};

} // namespace tte::rtos
