#include "ttethernet/sync/cm_common.h"

#include <algorithm>

namespace tte {

const char* to_string(cm_event e) {
    switch (e) {
    case cm_event::power_on: return "power-on";
    case cm_event::timeout: return "timer expires";
    case cm_event::cs_permanent: return "CS permanent";
    case cm_event::ca_permanent: return "CA permanent";
    case cm_event::compressed_in: return "compressed IN (CP)";
    case cm_event::compressed_ca: return "compressed CA";
    case cm_event::sync_eval: return "sync eval";
    case cm_event::clock_corr: return "clock corr pit";
    }
    return "?";
}

cm_base::cm_base(const sync_params& p, sync_context& ctx)
    : p_(p), ctx_(ctx), compression_(compression_config::from(p)) {}

// ---- events -------------------------------------------------------------------------------

void cm_base::on_permanent(const permanent_pcf& pcf) {
    // Different sync domains never synchronise; a foreign priority is not ours either (§3.1).
    if (pcf.fields.sync_domain != p_.sync_domain || pcf.fields.sync_priority != p_.sync_priority) return;
    cm_input in = cm_input::of(cm_event::cs_permanent);
    in.pcf = &pcf;
    in.popcount = popcount(pcf.fields.membership_new);
    switch (static_cast<pcf_type>(pcf.fields.type)) {
    case pcf_type::integration: feed(in_slots_, first_in_slot_timer, pcf); return;
    case pcf_type::coldstart: break;
    case pcf_type::coldstart_ack: in.event = cm_event::ca_permanent; break;
    default: return;   // not a PCF type we know
    }
    handle(in);
}

void cm_base::on_timer(std::uint32_t id) {
    if (id == state_timer) {
        handle(cm_input::of(cm_event::timeout));
    } else if (id <= async_rotate_timer) {
        on_cycle_timer(id);
    } else if (id == dispatch_timer) {
        dispatch_due();
    } else if (id >= first_in_slot_timer && id < first_in_slot_timer + in_slot_count) {
        on_slot_timer(in_slots_, first_in_slot_timer, id - first_in_slot_timer, cm_event::compressed_in);
    } else if (id >= first_ca_slot_timer && id < first_ca_slot_timer + ca_slot_count) {
        on_slot_timer(ca_slots_, first_ca_slot_timer, id - first_ca_slot_timer, cm_event::compressed_ca);
    }
}

void cm_base::change_state(sync_state to, cm_event event, std::string why) {
    if (to == state_) return;
    // Timer expiries are named after the timer; an unexplained event after itself.
    if (event == cm_event::timeout) why = why.empty() ? state_timer_name_ : std::string(state_timer_name_) + ": " + why;
    else if (why.empty()) why = to_string(event);
    const sync_state from = state_;
    state_ = to;
    stable_counter_ = 0;   // the counter counts cycles of the state it is in
    ctx_.state_changed(from, to, why.c_str());
}

// ---- compression data path ----------------------------------------------------------------

template <std::size_t N>
void cm_base::feed(slots<N>& s, std::uint32_t first_timer, const permanent_pcf& pcf) {
    const std::uint32_t ic = pcf.fields.integration_cycle;
    const std::uint32_t m = pcf.fields.membership_new;
    for (auto& inst : s)
        if (inst && inst->integration_cycle() == ic && inst->add(pcf.permanence_pit, m)) return;
    // The first PCF of this cycle number (or one after its collection ended) opens a new
    // collection phase.
    for (std::uint32_t i = 0; i < N; ++i) {
        if (s[i]) continue;
        s[i].emplace(compression_, ic, pcf.permanence_pit, m);
        ctx_.set_timer(first_timer + i, s[i]->deadline());
        return;
    }
    ++stats_.compression_overflows;
}

template <std::size_t N>
void cm_base::on_slot_timer(slots<N>& s, std::uint32_t first_timer, std::uint32_t index, cm_event event) {
    std::optional<compression_instance>& inst = s[index];
    if (!inst) return;
    if (inst->collecting()) {
        inst->close_window();
        ctx_.set_timer(first_timer + index, inst->deadline());   // next window end, or the CP
        return;
    }
    const compression_result cp = inst->result();
    inst.reset();
    ++(event == cm_event::compressed_in ? stats_.compressions_in : stats_.compressions_ca);
    handle(compressed_input(event, cp));
}

cm_input cm_base::compressed_input(cm_event event, const compression_result& cp) const {
    cm_input in = cm_input::of(event);
    in.cp = cp;
    in.popcount = popcount(cp.membership);
    if (event == cm_event::compressed_in) {
        // The CP is judged like a PCF permanent at the compressed pit (as6802.md §3.6).
        permanent_pcf as_pcf;
        as_pcf.fields.integration_cycle = cp.integration_cycle;
        as_pcf.permanence_pit = cp.compressed_pit;
        in.deviation = schedule_deviation(as_pcf, p_.cm_scheduled_pit, p_);
    }
    return in;
}

// ---- dispatch -----------------------------------------------------------------------------

pcf_fields cm_base::own_pcf(pcf_type t, std::uint32_t integration_cycle, std::uint32_t membership) const {
    pcf_fields f;
    f.type = static_cast<std::uint8_t>(t);
    f.integration_cycle = integration_cycle;
    f.membership_new = membership;
    f.sync_domain = p_.sync_domain;
    f.sync_priority = p_.sync_priority;
    f.transparent_clock = 0;
    return f;
}

// The CM's own latency is part of compression_master_delay, which the SMs' scheduled
// receive pit assumes; so it is waited here, not left to the device.
ps_t cm_base::dispatch_at(const compression_result& cp) const {
    return cp.compressed_pit + p_.dispatch_delay + p_.cm_hardware_delay;
}

void cm_base::queue_dispatch(ps_t at, const pcf_fields& f) {
    const auto pos = std::upper_bound(pending_.begin(), pending_.end(), at,
                                      [](ps_t t, const pending_dispatch& d) { return t < d.at; });
    pending_.insert(pos, pending_dispatch{at, f});
    arm_dispatch_timer();
}

void cm_base::drop_pending(pcf_type t) {
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [t](const pending_dispatch& d) {
                                      return d.fields.type == static_cast<std::uint8_t>(t);
                                  }),
                   pending_.end());
    arm_dispatch_timer();
}

void cm_base::arm_dispatch_timer() {
    if (pending_.empty()) ctx_.cancel_timer(dispatch_timer);
    else ctx_.set_timer(dispatch_timer, pending_.front().at);
}

void cm_base::dispatch_due() {
    const ps_t now = ctx_.local_now();
    while (!pending_.empty() && pending_.front().at <= now) {
        const pcf_fields f = pending_.front().fields;
        pending_.erase(pending_.begin());
        ++(f.type == static_cast<std::uint8_t>(pcf_type::integration) ? stats_.in_dispatched : stats_.ca_dispatched);
        ctx_.dispatch_pcf(f);
    }
    arm_dispatch_timer();
}

void cm_base::relay(const permanent_pcf& pcf) {
    pcf_fields f = own_pcf(static_cast<pcf_type>(pcf.fields.type), pcf.fields.integration_cycle,
                           pcf.fields.membership_new);
    ++(pcf.fields.type == static_cast<std::uint8_t>(pcf_type::coldstart) ? stats_.cs_relayed : stats_.ca_relayed);
    ctx_.dispatch_pcf(f);
}

void cm_base::compress_ca(const permanent_pcf& pcf) { feed(ca_slots_, first_ca_slot_timer, pcf); }

void cm_base::dispatch_compressed_ca(const compression_result& cp) {
    queue_dispatch(dispatch_at(cp), own_pcf(pcf_type::coldstart_ack, cp.integration_cycle, cp.membership));
}

// ---- clock --------------------------------------------------------------------------------

void cm_base::step_clock(ps_t delta, const char* why) {
    if (delta == 0) return;
    ctx_.step_clock(delta, why);
    auto shift = [&](auto& s, std::uint32_t first_timer) {
        for (std::uint32_t i = 0; i < s.size(); ++i) {
            if (!s[i]) continue;
            s[i]->shift(delta);
            ctx_.set_timer(first_timer + i, s[i]->deadline());
        }
    };
    shift(in_slots_, first_in_slot_timer);
    shift(ca_slots_, first_ca_slot_timer);
    for (pending_dispatch& d : pending_) d.at += delta;
    arm_dispatch_timer();
}

// ---- state actions ------------------------------------------------------------------------

void cm_base::arm_state_timer(ps_t duration, const char* name) {
    state_timer_name_ = name;
    ctx_.set_timer(state_timer, ctx_.local_now() + duration);
}

void cm_base::reset() {
    stop_cycles();
    drop_pending(pcf_type::integration);
    ctx_.cancel_timer(state_timer);
    round_ = round_best{};
    async_.clear();
    sync_membership_ = 0;
    stable_counter_ = 0;
}

void cm_base::restart() {
    reset();
    ++stats_.restarts;
    arm_state_timer(p_.cm_restart_timeout, "restart timeout");
}

// The part of integration both adoptions share: dispatch the CP, align the clock.
void cm_base::integrate(const compression_result& cp) {
    reset();
    // Queue the dispatch before the step, so that the step keeps it dispatch_delay after
    // the compressed pit in real time.
    queue_dispatch(dispatch_at(cp), own_pcf(pcf_type::integration, cp.integration_cycle, cp.membership));
    step_clock(alignment_step(cp.compressed_pit, cp.integration_cycle, p_.cm_scheduled_pit, p_),
               "integrate: local_clock := cm_scheduled_pit");
    adopted_cycle_ = cycle_of(ctx_.local_now(), p_);
}

void cm_base::adopt(const compression_result& cp) {
    integrate(cp);
    round_ = round_best{true, adopted_cycle_, cp.membership, 0};   // the best CP of this round
    sync_membership_ = cp.membership;
    start_cycles();
}

void cm_base::adopt_and_wait(const compression_result& cp) {
    integrate(cp);
    // The sync membership counts only the confirming CPs of the following cycle.
    arm_state_timer(p_.int_cycle_duration + p_.acceptance_window / 2, "cycle start timeout");
}

void cm_base::realign(const compression_result& cp, ps_t deviation) {
    queue_dispatch(dispatch_at(cp), own_pcf(pcf_type::integration, cp.integration_cycle, cp.membership));
    step_clock(-deviation, "realign: local_clock -= CP - cm_scheduled_pit");
    sync_membership_ = cp.membership;
}

bool cm_base::better(std::uint32_t membership, ps_t deviation, const round_best& than) {
    const std::uint32_t bits = popcount(membership), than_bits = popcount(than.membership);
    return bits > than_bits || (bits == than_bits && deviation > than.deviation);
}

void cm_base::keep_best(const compression_result& cp, ps_t deviation) {
    const std::uint32_t cycle = cycle_of(cp.compressed_pit, p_);
    if (round_.valid && round_.cycle == cycle && !better(cp.membership, deviation, round_)) return;
    round_ = round_best{true, cycle, cp.membership, deviation};
    // Only the best CP of a round goes out: it replaces one still waiting for its dispatch.
    drop_pending(pcf_type::integration);
    queue_dispatch(dispatch_at(cp), own_pcf(pcf_type::integration, cp.integration_cycle, cp.membership));
}

void cm_base::correct_clock() {
    if (!round_.valid) return;
    const ps_t corr = round_.deviation;
    round_ = round_best{};
    last_clock_corr_ = corr;
    if (corr == 0) return;
    ++stats_.clock_corrections;
    step_clock(-corr, "clock correction");
}

bool cm_base::waiting_confirms(const cm_input& in) const {
    return in.deviation.has_value() && cycle_of(in.cp.compressed_pit, p_) != adopted_cycle_;
}

// ---- cyclic schedule ----------------------------------------------------------------------

// Position in the integration cycle of the cyclic event behind timer `id`.
ps_t cm_base::cycle_pit(std::uint32_t id) const {
    switch (id) {
    case sync_eval_timer: return p_.cm_sync_eval_pit;
    case clock_corr_timer: return p_.cm_clock_corr_pit;
    default: return p_.int_cycle_duration - p_.acceptance_window;   // async rotation (§5.2)
    }
}

void cm_base::start_cycles() {
    const ps_t now = ctx_.local_now();
    const ps_t cycle_start = now - position_in_cycle(now, p_);
    for (std::uint32_t id = sync_eval_timer; id <= async_rotate_timer; ++id) {
        ps_t at = cycle_start + cycle_pit(id);
        if (at <= now) at += p_.int_cycle_duration;   // its pit of this cycle has passed
        cycle_at_[id] = at;
        ctx_.set_timer(id, at);
    }
    cycles_running_ = true;
}

void cm_base::stop_cycles() {
    for (std::uint32_t id = sync_eval_timer; id <= async_rotate_timer; ++id) ctx_.cancel_timer(id);
    cycles_running_ = false;
}

void cm_base::on_cycle_timer(std::uint32_t id) {
    if (!cycles_running_) return;
    cycle_at_[id] += p_.int_cycle_duration;
    ctx_.set_timer(id, cycle_at_[id]);
    switch (id) {
    case sync_eval_timer: {
        // local_sync_membership := the best in-schedule CP of the round (§5.1); the async
        // membership covers the last int_cycle_duration + AW (§5.2).
        const bool this_round = round_.valid && round_.cycle == cycle_of(ctx_.local_now(), p_);
        sync_membership_ = this_round ? round_.membership : 0;
        cm_input in = cm_input::of(cm_event::sync_eval);
        in.popcount = popcount(sync_membership_);
        in.async_popcount = popcount(async_.current());
        handle(in);
        break;
    }
    case clock_corr_timer: handle(cm_input::of(cm_event::clock_corr)); break;
    case async_rotate_timer: async_.rotate(); break;
    default: break;
    }
}

} // namespace tte
