#include "ttethernet/clock/local_clock.h"

namespace tte {

ps_t local_clock::raw_local_at(ps_t sim) const {
    const __int128 elapsed = sim - base_sim_;
    return base_local_ + static_cast<ps_t>(elapsed * (billion + drift_ppb_) / billion);
}

ps_t local_clock::local_at(ps_t sim) const {
    const ps_t raw = raw_local_at(sim);
    if (tick_ == 1) return raw;
    const ps_t q = raw >= 0 ? raw / tick_ : -((-raw + tick_ - 1) / tick_);
    return q * tick_;
}

ps_t local_clock::sim_at(ps_t local) const {
    // With ticks, `local` is reached when the raw time reaches the next tick boundary.
    if (tick_ > 1) {
        const ps_t q = local >= 0 ? (local + tick_ - 1) / tick_ : -((-local) / tick_);
        local = q * tick_;
    }
    const __int128 span = local - base_local_;
    const __int128 rate = billion + drift_ppb_;
    // Ceiling division, so the returned instant is the first at which local time has been reached.
    __int128 q = span * billion / rate;
    if (q * rate < span * billion) ++q;
    ps_t sim = base_sim_ + static_cast<ps_t>(q);
    while (raw_local_at(sim) < local) ++sim;   // guard against truncation in raw_local_at
    return sim;
}

void local_clock::correct(ps_t sim, ps_t delta) {
    base_local_ = raw_local_at(sim) + delta;
    base_sim_ = sim;
}

void local_clock::set_drift(ps_t sim, std::int64_t drift_ppb) {
    base_local_ = raw_local_at(sim);
    base_sim_ = sim;
    drift_ppb_ = drift_ppb;
}

} // namespace tte
