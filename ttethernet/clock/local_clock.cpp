#include "ttethernet/clock/local_clock.h"

#include <cmath>

namespace tte {

// local = base_local + trunc(elapsed * (1e9 + drift) / 1e9). Every frame and action converts
// times, so this avoids the 128-bit division (a libgcc call): with elapsed = q * 1e9 + r,
// elapsed * drift / 1e9 = q * drift + r * drift / 1e9, where r * drift fits 64 bits because
// |drift| < 1e9 ppb (the loader's bound). The result is rounded as before: towards zero,
// i.e. down for elapsed >= 0 and up for elapsed < 0 (the rate 1e9 + drift is positive).
ps_t local_clock::raw_local_at(ps_t sim) const {
    const ps_t elapsed = sim - base_sim_;
    if (drift_ppb_ == 0) return base_local_ + elapsed;
    if (drift_ppb_ <= -billion || drift_ppb_ >= billion) {
        const __int128 e = elapsed;
        return base_local_ + static_cast<ps_t>(e * (billion + drift_ppb_) / billion);
    }
    const ps_t q = elapsed / billion;
    const ps_t rd = (elapsed % billion) * drift_ppb_;
    ps_t frac = rd / billion;   // truncated; adjust to floor (elapsed >= 0) or ceiling (< 0)
    if (rd % billion != 0) {
        if (elapsed >= 0 && rd < 0) --frac;
        if (elapsed < 0 && rd > 0) ++frac;
    }
    return base_local_ + elapsed + q * drift_ppb_ + frac;
}

ps_t local_clock::local_at(ps_t sim) const {
    const ps_t raw = raw_local_at(sim);
    if (tick_ == 1) return raw;
    const ps_t q = raw >= 0 ? raw / tick_ : -((-raw + tick_ - 1) / tick_);
    return q * tick_;
}

ps_t local_clock::ceil_scaled(ps_t span) const {
    const ps_t rate = billion + drift_ppb_;
    if (rate <= 0 || rate >= 2 * billion) {   // outside the loader's bound: the general way
        const __int128 target = static_cast<__int128>(span) * billion;
        auto q = static_cast<ps_t>(std::ceil(static_cast<long double>(span) * billion / static_cast<long double>(rate)));
        while (static_cast<__int128>(q) * rate < target) ++q;
        while (static_cast<__int128>(q - 1) * rate >= target) --q;
        return q;
    }
    ps_t a = span / rate;
    ps_t b = span % rate;
    if (b < 0) {   // floor division
        --a;
        b += rate;
    }
    return a * billion + (b * billion + rate - 1) / rate;
}

ps_t local_clock::sim_at(ps_t local) const {
    // With ticks, `local` is reached when the raw time reaches the next tick boundary.
    if (tick_ > 1) {
        const ps_t q = local >= 0 ? (local + tick_ - 1) / tick_ : -((-local) / tick_);
        local = q * tick_;
    }
    const ps_t span = local - base_local_;
    if (drift_ppb_ == 0) return base_sim_ + span;   // raw_local_at(base_sim + span) == local exactly
    // Ceiling division q = ceil(span * 1e9 / rate), so the returned instant is the first at
    // which local time has been reached. Exact in 64 bits (every frame and action converts,
    // and long double or 128-bit division is slow): with span = a * rate + b, 0 <= b < rate,
    // q = a * 1e9 + ceil(b * 1e9 / rate), where b * 1e9 < 2e18 because rate < 2e9.
    ps_t sim = base_sim_ + ceil_scaled(span);
    // From the last correction on (span >= 0) raw_local_at rounds down, so q is exact: local
    // time reaches `local` exactly when elapsed * rate >= span * 1e9. Before it (span < 0)
    // raw_local_at rounds towards zero, i.e. up: step to the first instant that reaches it.
    if (span < 0)
        while (raw_local_at(sim) < local) ++sim;
    return sim;
}

void local_clock::correct(ps_t sim, ps_t delta) {
    base_local_ = raw_local_at(sim) + delta;
    base_sim_ = sim;
    ++version_;
}

void local_clock::set_drift(ps_t sim, std::int64_t drift_ppb) {
    base_local_ = raw_local_at(sim);
    base_sim_ = sim;
    drift_ppb_ = drift_ppb;
    ++version_;
}

} // namespace tte
