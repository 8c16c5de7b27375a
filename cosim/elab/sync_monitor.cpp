#include "cosim/elab/sync_monitor.h"

#include <algorithm>

namespace tte::cosim {

sync_monitor::sync_monitor(sc_core::sc_module_name name, std::vector<tte_device*> devices, ps_t cluster_cycle,
                           ps_t sample_interval, traces::sync_trace& trace)
    : sc_core::sc_module(name), devices_(std::move(devices)), cycle_(cluster_cycle), interval_(sample_interval),
      trace_(trace) {
    SC_METHOD(sample);
}

ps_t sync_monitor::circular_spread(const std::vector<ps_t>& readings, ps_t cycle) {
    if (readings.size() < 2) return 0;
    // Differences to the first reading, folded into (-cycle/2, cycle/2]: the clocks agree on
    // the position in the cluster cycle, not on how many cycles have passed since power-on.
    ps_t lo = 0, hi = 0;
    for (ps_t r : readings) {
        ps_t d = (r - readings.front()) % cycle;
        if (d > cycle / 2) d -= cycle;
        if (d <= -cycle / 2) d += cycle;
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return hi - lo;
}

void sync_monitor::sample() {
    readings_.clear();
    const ps_t now = now_ps();
    // One cache line per device (its clock, power and synchronised flag), requested a few
    // devices ahead: a large network's devices have left the caches between two samples, and
    // one miss after the other was most of a sample's time.
    constexpr std::size_t ahead = 8;
    const std::size_t n = devices_.size();
    for (std::size_t i = 0; i < n; ++i) {
        if (i + ahead < n) __builtin_prefetch(&devices_[i + ahead]->clock());
        const tte_device* d = devices_[i];
        if (d->powered() && d->synchronised()) readings_.push_back(d->clock().local_at(now));
    }
    if (readings_.size() >= 2) trace_.precision_sample(now, circular_spread(readings_, cycle_), readings_.size());
    next_trigger(to_sc(interval_));
}

fault_injector::fault_injector(sc_core::sc_module_name name, std::vector<step> steps)
    : sc_core::sc_module(name), steps_(std::move(steps)) {
    std::stable_sort(steps_.begin(), steps_.end(), [](const step& a, const step& b) { return a.at < b.at; });
    SC_METHOD(run);
    sensitive << due_;
    dont_initialize();
    if (!steps_.empty()) due_.notify(to_sc(steps_.front().at));
}

void fault_injector::run() {
    const ps_t now = now_ps();
    while (next_ < steps_.size() && steps_[next_].at <= now) {
        const step& s = steps_[next_++];
        if (sink_) sink_(now, s.target, s.start, s.description);
        s.act();
    }
    if (next_ < steps_.size()) due_.notify(to_sc(steps_[next_].at - now));
}

} // namespace tte::cosim
