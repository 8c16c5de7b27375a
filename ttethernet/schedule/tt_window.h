#pragma once
// TT receive-window arithmetic (as6802.md §6.2), pure.
//
// A VL's window [start, end] is given as offsets from the start of the sender's period;
// it may extend past the period end when the path crosses a period boundary. A frame
// arriving at local time t belongs to period k (starting at k*period) iff
// start <= t - k*period <= end.
#include <cstdint>
#include <optional>

#include "ttethernet/core/time.h"

namespace tte {

inline std::optional<std::int64_t> tt_period_of_arrival(ps_t t, ps_t period, ps_t window_start, ps_t window_end) {
    const ps_t rel = t - window_start;
    // floor division, also for arrivals before the first window
    std::int64_t k = rel >= 0 ? rel / period : -((-rel + period - 1) / period);
    if (t - k * period <= window_end) return k;
    return std::nullopt;
}

} // namespace tte
