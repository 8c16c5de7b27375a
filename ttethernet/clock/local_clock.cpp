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
    // The usual case, from the last correction on and while elapsed * drift fits 64 bits
    // (a synchronised clock is corrected every integration cycle): floor(elapsed * drift / 1e9)
    // in one product and one division by a constant (a multiplication).
    if (ps_t product; elapsed >= 0 && !__builtin_mul_overflow(elapsed, drift_ppb_, &product)) {
        ps_t frac = product / billion;
        frac -= (product < 0) & (frac * billion != product);   // (no branch: the sign is the drift's)
        return base_local_ + elapsed + frac;
    }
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
    // The usual case, a span of up to 9.2 ms (span * 1e9 fits 63 bits) from the last
    // correction: ceil(x / rate) for x = span * 1e9 with the reciprocal of the rate
    // (floor((2^64 - 1) / rate), computed when the drift is set) instead of a division. The
    // estimate floor(x * inverse / 2^64) is floor(x / rate) or one less (the reciprocal is
    // short of 2^64 / rate by less than 1 + 1 / rate <= 2, times x < 2^63: less than 2^64),
    // which the remainder tells.
    if (span >= 0 && span <= max_fast_span && inverse_rate_ != 0) {
        const auto x = static_cast<std::uint64_t>(span) * static_cast<std::uint64_t>(billion);
        const auto r = static_cast<std::uint64_t>(rate);
        auto q = static_cast<std::uint64_t>((static_cast<unsigned __int128>(x) * inverse_rate_) >> 64);
        std::uint64_t rest = x - q * r;
        if (rest >= r) {
            ++q;
            rest -= r;
        }
        return static_cast<ps_t>(q + (rest != 0 ? 1 : 0));
    }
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
    inverse_rate_ = inverse_of_rate(drift_ppb);
    ++version_;
}

std::uint64_t local_clock::inverse_of_rate(std::int64_t drift_ppb) {
    const std::int64_t rate = billion + drift_ppb;
    if (rate <= 0 || rate >= 2 * billion) return 0;   // outside the loader's bound: no fast path
    return ~std::uint64_t{0} / static_cast<std::uint64_t>(rate);
}

} // namespace tte
