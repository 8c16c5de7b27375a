#include "ttethernet/clock/local_clock.h"

namespace tte {

ps_t local_clock::local_at(ps_t sim) const {
    const __int128 elapsed = sim - base_sim_;
    return base_local_ + static_cast<ps_t>(elapsed * (billion + drift_ppb_) / billion);
}

ps_t local_clock::sim_at(ps_t local) const {
    const __int128 span = local - base_local_;
    const __int128 rate = billion + drift_ppb_;
    // Ceiling division, so the returned instant is the first at which local time has been reached.
    __int128 q = span * billion / rate;
    if (q * rate < span * billion) ++q;
    ps_t sim = base_sim_ + static_cast<ps_t>(q);
    while (local_at(sim) < local) ++sim;   // guard against truncation in local_at
    return sim;
}

void local_clock::correct(ps_t sim, ps_t delta) {
    base_local_ = local_at(sim) + delta;
    base_sim_ = sim;
}

} // namespace tte
