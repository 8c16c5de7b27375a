#pragma once
// An interrupt request line, as a function call (paper §3.1.1, "PE Integration").
//
// Peripherals hold an sc_port<irq_if> and call raise(line) when they want the PE's
// attention; any number of them bind to the HAL's irq_in export, and the HAL forwards to
// the RTOS. A call instead of an sc_signal per line: an IRQ is an instant, not a level, and
// a call adds no delta cycle between the device's action and the RTOS seeing it, so the
// RTOS can batch everything that happens at one instant into one scheduler invocation.
#include <cstdint>

#include <systemc>

namespace tte::rtos {

class irq_if : public virtual sc_core::sc_interface {
  public:
    // Request an interrupt on `line`. Must not wait(): callable from SC_METHODs.
    virtual void raise(std::uint32_t line) = 0;
};

} // namespace tte::rtos
