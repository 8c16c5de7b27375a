#include "ttethernet/sync/sync_rounds.h"

namespace tte {

const char* to_string(smc_event e) {
    switch (e) {
    case smc_event::power_on: return "power-on";
    case smc_event::timeout: return "timer expires";
    case smc_event::cs_permanent: return "CS permanent";
    case smc_event::ca_permanent: return "CA permanent";
    case smc_event::in_permanent: return "IN permanent";
    case smc_event::async_eval: return "async eval (dispatch pit)";
    case smc_event::sync_eval: return "sync eval";
    case smc_event::clock_corr: return "clock corr pit";
    case smc_event::async_rotate: return "async rotate pit";
    }
    return "?";
}

// ---- reasons ----

namespace {
bool explain(bool holds, std::string& why, const char* what, std::int64_t value, const char* op,
             const char* limit_name, std::int64_t limit) {
    if (!holds) return false;
    why = std::string(what) + " " + std::to_string(value) + " " + op + " ";
    if (*limit_name != '\0') why += std::string(limit_name) + " ";
    why += std::to_string(limit);
    return true;
}
} // namespace

bool at_least(std::string& why, const char* what, std::int64_t value, const char* limit_name, std::int64_t limit) {
    return explain(value >= limit, why, what, value, ">=", limit_name, limit);
}

bool below(std::string& why, const char* what, std::int64_t value, const char* limit_name, std::int64_t limit) {
    return explain(value < limit, why, what, value, "<", limit_name, limit);
}

std::string format_us(ps_t t) {
    const bool negative = t < 0;
    const std::uint64_t a = negative ? static_cast<std::uint64_t>(-t) : static_cast<std::uint64_t>(t);
    std::string s = (negative ? "-" : "") + std::to_string(a / 1'000'000);
    if (const std::uint64_t frac = a % 1'000'000; frac != 0) {
        std::string f = std::to_string(frac);
        f.insert(0, 6 - f.size(), '0');
        while (f.back() == '0') f.pop_back();
        s += "." + f;
    }
    return s + " us";
}

std::optional<ps_t> schedule_deviation(const permanent_pcf& pcf, ps_t scheduled_pit, const sync_params& p) {
    if (pcf.fields.integration_cycle != cycle_of(pcf.permanence_pit, p)) return std::nullopt;
    const ps_t deviation = position_in_cycle(pcf.permanence_pit, p) - scheduled_pit;
    const ps_t half_window = p.acceptance_window / 2;
    if (deviation < -half_window || deviation > half_window) return std::nullopt;
    return deviation;
}

// ---- channel_round ----

bool channel_round::better(std::uint32_t membership, ps_t deviation, const entry& than) {
    const std::uint32_t bits = popcount(membership), than_bits = popcount(than.membership);
    return bits > than_bits || (bits == than_bits && deviation > than.deviation);
}

void channel_round::offer(std::uint16_t port, std::uint32_t membership, ps_t deviation) {
    for (entry& e : entries_) {
        if (e.port != port) continue;
        if (better(membership, deviation, e)) e = entry{port, membership, deviation};
        return;
    }
    entries_.push_back(entry{port, membership, deviation});
}

std::uint32_t channel_round::best_membership() const {
    const entry* best = nullptr;
    for (const entry& e : entries_)
        if (best == nullptr || better(e.membership, e.deviation, *best)) best = &e;
    return best != nullptr ? best->membership : 0;
}

ps_t channel_round::mean_deviation() const {
    if (entries_.empty()) return 0;
    ps_t sum = 0;
    for (const entry& e : entries_) sum += e.deviation;
    return sum / static_cast<ps_t>(entries_.size());
}

// ---- clique detection ----

clique_kind detect_clique(std::uint32_t async_popcount, std::uint32_t threshold_async, std::uint32_t sync_popcount,
                          bool relative_detection) {
    if (async_popcount >= threshold_async) return clique_kind::threshold;
    if (relative_detection && async_popcount > 0 && async_popcount >= sync_popcount) return clique_kind::relative;
    return clique_kind::none;
}

bool clique_guard(std::string& why, std::uint32_t async_popcount, const char* threshold_name,
                  std::uint32_t threshold_async, std::uint32_t sync_popcount, bool relative_detection) {
    switch (detect_clique(async_popcount, threshold_async, sync_popcount, relative_detection)) {
    case clique_kind::threshold:
        return at_least(why, "async clique: popcount", async_popcount, threshold_name, threshold_async);
    case clique_kind::relative:
        return at_least(why, "relative clique: async popcount", async_popcount, "local_sync_membership",
                        sync_popcount);
    case clique_kind::none: break;
    }
    return false;
}

// ---- smc_rounds ----

namespace {
// lazy_rotation where it is the same as every_cycle (async_events says when), else every_cycle.
async_events effective(async_events wanted, const sync_params& p) {
    if (wanted != async_events::lazy_rotation) return wanted;
    const ps_t rotate_pit = p.int_cycle_duration - p.acceptance_window;
    const bool alone = p.sm_dispatch_pit != rotate_pit && p.smc_sync_eval_pit != rotate_pit &&
                       p.smc_clock_corr_pit != rotate_pit;
    return alone && p.max_transmission_delay < p.int_cycle_duration ? wanted : async_events::every_cycle;
}
} // namespace

smc_rounds::smc_rounds(const sync_params& p, sync_context& ctx, async_events arming)
    : p_(p), ctx_(ctx), arming_(effective(arming, p)), cycle_(p.int_cycle_duration) {}

ps_t smc_rounds::correct_clock() {
    const bool any = !round_.empty();
    const ps_t clock_corr = round_.mean_deviation();
    round_.clear();
    // A PCF that became permanent clock_corr late means our clock runs clock_corr ahead
    // of the cluster: step it back by clock_corr.
    if (any) ctx_.step_clock(-clock_corr, "clock correction");
    return clock_corr;
}

ps_t smc_rounds::pit_of(std::size_t k) const {
    switch (cycle_events[k]) {
    case smc_event::async_eval: return p_.sm_dispatch_pit;
    case smc_event::sync_eval: return p_.smc_sync_eval_pit;
    case smc_event::clock_corr: return p_.smc_clock_corr_pit;
    default: return p_.int_cycle_duration - p_.acceptance_window;   // async_rotate
    }
}

bool smc_rounds::ranked(std::size_t k) const {
    switch (arming_) {
    case async_events::every_cycle: return false;
    case async_events::lazy_rotation: return k == async_rotate_k;
    case async_events::ranked_every_cycle:
    case async_events::lazy: return k == async_eval_k || k == async_rotate_k;
    }
    return false;
}

bool smc_rounds::lazy(std::size_t k) const {
    return (arming_ == async_events::lazy && (k == async_eval_k || k == async_rotate_k)) ||
           (arming_ == async_events::lazy_rotation && k == async_rotate_k);
}

void smc_rounds::arm(std::size_t k) {
    const std::uint32_t id = first_cycle_timer_id + static_cast<std::uint32_t>(k);
    armed_[k] = true;
    if (ranked(k))
        ctx_.set_ranked_timer(id, at_[k], static_cast<std::uint32_t>(k));
    else
        ctx_.set_timer(id, at_[k]);
}

void smc_rounds::pass_unarmed(ps_t local) {
    for (const std::size_t k : {async_eval_k, async_rotate_k})
        if (!armed_[k] && at_[k] <= local) at_[k] += ((local - at_[k]) / cycle_ + 1) * cycle_;
}

void smc_rounds::start_cycles(ps_t from) {
    running_ = true;
    const ps_t cycle_start = from - position_in_cycle(from, p_);
    for (std::size_t k = 0; k < cycle_event_count; ++k) {
        ps_t at = cycle_start + pit_of(k);
        if (at < from) at += p_.int_cycle_duration;
        at_[k] = at;
        armed_[k] = false;
        if (!lazy(k) || !async_.empty()) arm(k);
    }
}

void smc_rounds::stop_cycles() {
    if (!running_) return;
    running_ = false;
    for (std::size_t k = 0; k < cycle_event_count; ++k) {
        if (armed_[k]) ctx_.cancel_timer(first_cycle_timer_id + static_cast<std::uint32_t>(k));
        armed_[k] = false;
    }
}

void smc_rounds::accept_out_of_schedule(std::uint32_t membership, ps_t pit) {
    const bool was_empty = async_.empty();
    async_.add(membership);
    if (!running_ || !was_empty || async_.empty()) return;
    pass_unarmed(pit);
    for (const std::size_t k : {async_eval_k, async_rotate_k})
        if (lazy(k) && !armed_[k]) arm(k);
}

std::optional<smc_event> smc_rounds::on_timer(std::uint32_t id) {
    if (!running_ || id < first_cycle_timer_id || id >= first_cycle_timer_id + cycle_event_count) return std::nullopt;
    const std::size_t k = id - first_cycle_timer_id;
    // Lazy arming: the pits of unarmed async events up to this one's have passed, before
    // this event (a clock correction) may step the clock back over them.
    pass_unarmed(at_[k]);
    // Re-arm from the armed time, not from "now": a clock correction made by this very
    // event (clock_corr) or since the timer was armed must not shift the cycle grid.
    at_[k] += cycle_;
    armed_[k] = false;
    const bool idle =
        lazy(k) && (k == async_eval_k ? async_.empty() : async_.empty_after_rotate());
    if (!idle) arm(k);
    return cycle_events[k];
}

void smc_rounds::reset() {
    stop_cycles();
    round_.clear();
    async_.clear();
}

bool unstable_too_long(std::string& why, bool weak, std::uint32_t counter, std::uint32_t num_unstable_cycles) {
    std::string unstable;
    if (!weak || !at_least(unstable, "unstable cycles", counter, "num_unstable_cycles", num_unstable_cycles)) return false;
    why += ", " + unstable;
    return true;
}

} // namespace tte
