#pragma once
// The permanence function and transparent-clock units (as6802.md §2.2, §3.2, §3.3).
//
// A PCF becomes permanent max_transmission_delay after its dispatch, whatever its path:
// the receiver knows how long it has been under way (the transparent clock, TC) and waits
// for the rest. This restores dispatch order and spacing at every receiver.
#include <cstdint>

#include "ttethernet/core/time.h"

namespace tte {

// permanence_pit = receive_pit + (mtd - TC). TC > mtd is a fault the caller should reject;
// the formula then yields a pit before the reception.
constexpr ps_t permanence_pit(ps_t receive_pit, ps_t transparent_clock_ps, ps_t max_transmission_delay) {
    return receive_pit + (max_transmission_delay - transparent_clock_ps);
}

// TC unit = 2^-16 ns, so 1 ps = 65536/1000 = 8192/125 units. Writing ps = 125*q + r makes
// both conversions exact integer arithmetic, without intermediate overflow, over the whole
// range of the 64-bit field (2^64 units = 2.8e17 ps, about 78 hours).

// ps -> TC units, rounded to the nearest unit (half up). Negative delays become 0.
constexpr std::uint64_t tc_units_from_ps(ps_t ps) {
    if (ps <= 0) return 0;
    const auto v = static_cast<std::uint64_t>(ps);
    return (v / 125) * 8192 + ((v % 125) * 8192 + 62) / 125;
}

// TC units -> ps, rounded to the nearest ps (half up). For every integral ps value x,
// tc_ps_from_units(tc_units_from_ps(x)) == x: one unit is 1/65.536 ps, so the first
// rounding errs by at most 0.0077 ps.
constexpr ps_t tc_ps_from_units(std::uint64_t units) {
    return static_cast<ps_t>((units / 8192) * 125 + ((units % 8192) * 125 + 4096) / 8192);
}

// Add a delay (residence + link) to a TC field, keeping the field an exact image of the
// integral ps sum. Adding tc_units_from_ps(delay) per hop instead accumulates up to half a
// unit of rounding per hop and drifts off the ps sum after ~65 unlucky hops.
constexpr std::uint64_t tc_add_ps(std::uint64_t units, ps_t delay_ps) {
    return tc_units_from_ps(tc_ps_from_units(units) + delay_ps);
}

} // namespace tte
