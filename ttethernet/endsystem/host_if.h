#pragma once
// The host interface of an end system: how the node's application (the RTOS of rtos/, wired
// in cosim/elab) exchanges state messages with the controller. ttethernet/ knows nothing of
// the application beyond this interface.
//
// State-message semantics: at each dispatch of a TT VL (each production of an RC VL) the end
// system asks the host for the VL's current payload (the last value the host wrote; none yet:
// an empty payload); every accepted TT/RC frame is handed to the host, which keeps the last
// received value.
#include <cstddef>
#include <cstdint>

#include "ttethernet/core/time.h"

namespace tte {

class host_if {
  public:
    virtual ~host_if() = default;
    // Copies the current payload of `vl` (at most `capacity` bytes) into `data`; returns its length.
    virtual std::size_t payload_for(std::uint16_t vl, std::uint8_t* data, std::size_t capacity) = 0;
    // An accepted frame of `vl` carrying `len` bytes of application data, readable from `time`
    // (simulation time of its last bit).
    virtual void delivered(std::uint16_t vl, const std::uint8_t* data, std::size_t len, ps_t time) = 0;
};

} // namespace tte
