#include "ttethernet/sync/sm_role.h"

#include <stdexcept>

#include "ttethernet/sync/state_table.h"

namespace tte {

using S = sync_state;
using E = smc_event;
using row = transition<sm_role, smc_event, sm_role::input>;

// as6802.md §4.2: the guards, the actions and the table. Guards that decide a state change
// write its reason into `why`.
struct sm_role::rules {
    using in_t = sm_role::input;
    static const sync_thresholds& th(const sm_role& r) { return r.p_.thresholds; }

    // ---- guards ----
    static bool cs_acceptable(const sm_role& r, const in_t& in, std::string& why) {
        // High integrity: the SM's own CS, relayed back by the CM, does not start a FLOOD.
        if (r.p_.mode == integrity::high && in.pcf->fields.membership_new == r.own_mask()) return false;
        why = "CS permanent";
        return true;
    }
    static bool integrate_to_sync(const sm_role& r, const in_t& in, std::string& why) {
        return at_least(why, "IN popcount", in.popcount, "sm_integrate_to_sync", th(r).sm_integrate_to_sync);
    }
    static bool integrate_to_wait(const sm_role& r, const in_t& in, std::string& why) {
        return at_least(why, "IN popcount", in.popcount, "sm_integrate_to_wait", th(r).sm_integrate_to_wait);
    }
    static bool unsync_to_sync(const sm_role& r, const in_t& in, std::string& why) {
        return at_least(why, "IN popcount", in.popcount, "sm_unsync_to_sync", th(r).sm_unsync_to_sync);
    }
    static bool unsync_to_tentative(const sm_role& r, const in_t& in, std::string& why) {
        return at_least(why, "IN popcount", in.popcount, "sm_unsync_to_tentative", th(r).sm_unsync_to_tentative);
    }
    static bool ca_not_sent(const sm_role& r, const in_t&, std::string&) { return !r.ca_sent_at_.has_value(); }
    static bool ca_in_window(const sm_role& r, const in_t& in, std::string& why) {
        if (!r.ca_sent_at_) return false;   // still waiting for cs_offset: not our round
        const ps_t error = in.pcf->permanence_pit - *r.ca_sent_at_ - r.p_.ca_round_trip;
        const ps_t half = r.p_.ca_acceptance_window / 2;
        if (error < -half || error > half) return false;
        why = "CA round trip - ca_round_trip = " + format_us(error) + ", within +-ca_acceptance_window/2 " +
              format_us(half);
        return true;
    }
    static bool in_schedule(const sm_role&, const in_t& in, std::string&) { return in.deviation.has_value(); }
    static bool wait_readopt(const sm_role& r, const in_t& in, std::string& why) {
        return !in.deviation &&
               at_least(why, "out-of-schedule IN popcount", in.popcount, "sm_wait_async", th(r).sm_wait_async);
    }
    static bool wait_no_membership(const sm_role& r, const in_t&, std::string& why) {
        return below(why, "in-schedule popcount", popcount(r.rounds_.best_membership()), "", 1);
    }
    static bool tentative_clique(const sm_role& r, const in_t& in, std::string& why) {
        return clique_guard(why, in.popcount, "sm_tentative_sync_async", th(r).sm_tentative_sync_async,
                            r.local_sync_membership(), r.p_.relative_clique_detection);
    }
    static bool tentative_lost(const sm_role& r, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "sm_tentative_sync_sync", th(r).sm_tentative_sync_sync);
    }
    static bool tentative_to_sync(const sm_role& r, const in_t& in, std::string& why) {
        return at_least(why, "sync eval: popcount", in.popcount, "sm_tentative_to_sync", th(r).sm_tentative_to_sync);
    }
    static bool tentative_to_stable(const sm_role& r, const in_t&, std::string& why) {
        return r.p_.sm_tent_to_stable_enabled &&
               at_least(why, "sync eval: stable cycles", r.stable_counter_, "num_stable_cycles", r.p_.num_stable_cycles);
    }
    static bool sync_clique(const sm_role& r, const in_t& in, std::string& why) {
        return clique_guard(why, in.popcount, "sm_sync_async", th(r).sm_sync_async, r.local_sync_membership(),
                            r.p_.relative_clique_detection);
    }
    static bool sync_empty(const sm_role&, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "", 1);
    }
    static bool sync_lost(const sm_role& r, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "sm_sync_sync", th(r).sm_sync_sync);
    }
    static bool sync_to_stable(const sm_role& r, const in_t&, std::string& why) {
        return r.p_.sm_sync_to_stable_enabled &&
               at_least(why, "sync eval: stable cycles", r.stable_counter_, "num_stable_cycles", r.p_.num_stable_cycles);
    }
    static bool stable_clique(const sm_role& r, const in_t& in, std::string& why) {
        return clique_guard(why, in.popcount, "sm_stable_async", th(r).sm_stable_async, r.local_sync_membership(),
                            r.p_.relative_clique_detection);
    }
    static bool stable_lost(const sm_role& r, const in_t& in, std::string& why) {
        return unstable_too_long(why, below(why, "sync eval: popcount", in.popcount, "sm_stable_sync", th(r).sm_stable_sync),
                                 r.stable_counter_, r.p_.num_unstable_cycles);
    }
    static bool stable_weak(const sm_role& r, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "sm_stable_sync", th(r).sm_stable_sync);
    }
    static bool stable_ca_enabled(const sm_role& r, const in_t&, std::string& why) {
        why = "CA permanent (stable_ca_enabled)";
        return r.p_.stable_ca_enabled;
    }

    // ---- actions ----
    static void listen(sm_role& r, const in_t&) { r.arm_state_timer(r.p_.sm_listen_timeout, "listen timeout"); }
    static void coldstart(sm_role& r, const in_t&) {
        r.reset();
        r.send(pcf_type::coldstart);
        r.arm_state_timer(r.p_.sm_coldstart_timeout, "coldstart timeout");
    }
    static void flood(sm_role& r, const in_t&) {
        r.reset();   // local_clock := 0 at the CS: every SM that saw it is now roughly aligned
        r.arm_state_timer(r.p_.cs_offset, "cs_offset");
    }
    static void send_ca(sm_role& r, const in_t&) {
        r.align_clock(0, 0, "CA dispatch");
        r.ca_sent_at_ = r.ctx_.local_now();
        r.send(pcf_type::coldstart_ack);
        // One ps after the window, so that a CA at exactly its end is still accepted
        // whichever of the two the device delivers first.
        r.arm_state_timer(r.p_.ca_round_trip + r.p_.ca_acceptance_window / 2 + 1, "CA acceptance window closed");
    }
    static void wait_cycle_start_cs(sm_role& r, const in_t&) {
        r.reset();   // also stops the cycles of a synchronised SM
        r.sync_membership_ = r.own_mask();
        r.arm_state_timer(r.p_.ca_offset, "ca_offset");
    }
    static void start_cycle_zero(sm_role& r, const in_t&) {
        r.align_clock(r.p_.cv_local_integration_cycle, 0, "cycle start");
        r.sync_membership_ = r.own_mask();
        r.rounds_.start_cycles(r.ctx_.local_now());   // the dispatch pit of this first cycle included
    }
    static void adopt_and_run(sm_role& r, const in_t& in) {
        r.rounds_.reset();
        r.cancel_state_timer();
        r.adopt(*in.pcf);
        // The adopted PCF is this round's in-schedule PCF (deviation 0 by construction), so
        // the sync eval of this cycle sees it instead of an empty round.
        r.rounds_.accept(in.pcf->port, in.pcf->fields.membership_new, 0);
        r.rounds_.start_cycles(r.ctx_.local_now() + 1);
    }
    static void adopt_and_wait(sm_role& r, const in_t& in) {
        r.rounds_.reset();
        r.adopt(*in.pcf);
        // Expires at the next cycle's sync eval pit: by then that round's PCFs are in.
        r.arm_state_timer(r.p_.int_cycle_duration + r.p_.acceptance_window / 2, "cycle start timeout");
    }
    static void start_after_wait(sm_role& r, const in_t&) {
        // The timer expired at this cycle's sync eval pit and stood in for the eval: keep the
        // round so that its clock correction still applies; start with the next event.
        r.sync_membership_ = r.rounds_.best_membership();
        r.rounds_.start_cycles(r.ctx_.local_now() + 1);
    }
    static void collect(sm_role& r, const in_t& in) {
        r.rounds_.accept(in.pcf->port, in.pcf->fields.membership_new, *in.deviation);
    }
    static void accumulate_async(sm_role& r, const in_t& in) {
        r.rounds_.accept_out_of_schedule(in.pcf->fields.membership_new, in.pcf->permanence_pit);
    }
    static void dispatch_in(sm_role& r, const in_t&) { r.send(pcf_type::integration); }
    static void count_cycle(sm_role& r, const in_t&) { ++r.stable_counter_; }
    static void zero_counter(sm_role& r, const in_t&) { r.stable_counter_ = 0; }
    static void correct_clock(sm_role& r, const in_t&) {
        const bool any = !r.rounds_.round().empty();
        const ps_t clock_corr = r.rounds_.correct_clock();
        if (!any) return;   // no in-schedule PCF this round: nothing to correct with
        r.last_clock_corr_ = clock_corr;
        ++r.stats_.clock_corrections;
    }
    static void rotate_async(sm_role& r, const in_t&) { r.rounds_.rotate_async(); }
    static void restart_unsync(sm_role& r, const in_t&) { r.restart(r.p_.sm_coldstart_timeout, "coldstart timeout", true); }
    static void restart_unsync_sync(sm_role& r, const in_t&) {
        r.restart(r.p_.sm_restart_timeout_sync, "restart timeout (sync)", true);
    }
    static void restart_unsync_async(sm_role& r, const in_t&) {
        r.restart(r.p_.sm_restart_timeout_async, "restart timeout (async)", true);
    }
    static void restart_integrate_sync(sm_role& r, const in_t&) {
        r.restart(r.p_.sm_restart_timeout_sync, "restart timeout (sync)", false);
    }
    static void restart_integrate(sm_role& r, const in_t&) { r.restart(r.p_.sm_restart_timeout, "restart timeout", false); }

    // ---- the table ----
    // One row per transition of as6802.md §4.2, searched in order for (state, event); rows
    // of one (state, event) are ordered so that a later guard may assume the earlier ones
    // failed ("else" in the guard text).
    static constexpr row table[] = {
        {S::init, E::power_on, "", nullptr, S::integrate, "timer := sm_listen_timeout", listen},

        // INTEGRATE: listen for a running cluster before coldstarting.
        {S::integrate, E::in_permanent, "popc >= sm_integrate_to_sync", integrate_to_sync, S::sync,
         "adopt clock/IC; start cycles", adopt_and_run},
        {S::integrate, E::in_permanent, "else popc >= sm_integrate_to_wait", integrate_to_wait, S::wait_4_cycle_start,
         "adopt clock/IC; timer := int_cycle_duration + AW/2", adopt_and_wait},
        {S::integrate, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "local_clock := 0; IC := 0; sync membership := own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::integrate, E::timeout, "", nullptr, S::unsync, "reset; send CS; timer := sm_coldstart_timeout", coldstart},

        // UNSYNC: coldstart, or integrate into a cluster that appears meanwhile.
        {S::unsync, E::timeout, "", nullptr, S::unsync, "reset; send CS; timer := sm_coldstart_timeout", coldstart},
        {S::unsync, E::cs_permanent, "SI: any CS; HI: membership != own bit", cs_acceptable, S::flood,
         "reset; timer := cs_offset", flood},
        {S::unsync, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "local_clock := 0; IC := 0; sync membership := own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::unsync, E::in_permanent, "popc >= sm_unsync_to_sync", unsync_to_sync, S::sync,
         "adopt clock/IC; start cycles", adopt_and_run},
        {S::unsync, E::in_permanent, "else popc >= sm_unsync_to_tentative", unsync_to_tentative, S::tentative_sync,
         "adopt clock/IC; start cycles", adopt_and_run},

        // FLOOD: wait cs_offset, send CA, expect it back compressed in the acceptance window.
        {S::flood, E::timeout, "cs_offset (CA not sent yet)", ca_not_sent, S::flood,
         "local_clock := 0; send CA; timer := ca_round_trip + ca_acceptance_window/2", send_ca},
        {S::flood, E::timeout, "else: CA window elapsed", nullptr, S::unsync,
         "reset; send CS; timer := sm_coldstart_timeout", coldstart},
        {S::flood, E::ca_permanent, "abs(pit - own CA - ca_round_trip) <= ca_acceptance_window/2", ca_in_window,
         S::wait_4_cycle_start_cs, "local_clock := 0; IC := 0; sync membership := own bit; timer := ca_offset",
         wait_cycle_start_cs},
        {S::flood, E::cs_permanent, "SI: any CS; HI: membership != own bit", cs_acceptable, S::flood,
         "reset; timer := cs_offset (re-align to the newest CS)", flood},

        // WAIT_4_CYCLE_START_CS: the coldstart succeeded; start cycle 0 after ca_offset.
        {S::wait_4_cycle_start_cs, E::timeout, "", nullptr, S::tentative_sync,
         "local_clock := 0; IC := cv_local_integration_cycle; sync membership := own bit; start cycles",
         start_cycle_zero},
        {S::wait_4_cycle_start_cs, E::cs_permanent, "SI: any CS; HI: membership != own bit", cs_acceptable, S::flood,
         "reset; timer := cs_offset", flood},
        {S::wait_4_cycle_start_cs, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "local_clock := 0; IC := 0; timer := ca_offset (re-align to the newest CA)", wait_cycle_start_cs},

        // WAIT_4_CYCLE_START: integrated on too few bits; wait one cycle for confirmation.
        {S::wait_4_cycle_start, E::in_permanent, "in schedule", in_schedule, S::wait_4_cycle_start,
         "keep best per channel", collect},
        {S::wait_4_cycle_start, E::in_permanent, "else popc >= sm_wait_async", wait_readopt, S::wait_4_cycle_start,
         "re-adopt clock/IC; timer := int_cycle_duration + AW/2", adopt_and_wait},
        {S::wait_4_cycle_start, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "local_clock := 0; IC := 0; sync membership := own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::wait_4_cycle_start, E::timeout, "no in-schedule IN (sync membership 0)", wait_no_membership, S::unsync,
         "reset; send CS; timer := sm_restart_timeout_sync", restart_unsync_sync},
        {S::wait_4_cycle_start, E::timeout, "else (sync membership > 0)", nullptr, S::tentative_sync,
         "sync membership := best; start cycles (this round is still corrected)", start_after_wait},

        // TENTATIVE_SYNC
        {S::tentative_sync, E::async_eval, "clique: async >= sm_tentative_sync_async, or relative", tentative_clique,
         S::unsync, "reset; send CS; timer := sm_restart_timeout_async", restart_unsync_async},
        {S::tentative_sync, E::async_eval, "else", nullptr, S::tentative_sync, "send IN (IC = local cycle, own bit)",
         dispatch_in},
        {S::tentative_sync, E::sync_eval, "popc < sm_tentative_sync_sync", tentative_lost, S::unsync,
         "reset; send CS; timer := sm_coldstart_timeout", restart_unsync},
        {S::tentative_sync, E::sync_eval, "popc >= sm_tentative_to_sync", tentative_to_sync, S::sync, "counter := 0",
         nullptr},
        {S::tentative_sync, E::sync_eval, "else counter >= num_stable_cycles and sm_tent_to_stable_enabled",
         tentative_to_stable, S::stable, "counter := 0", nullptr},
        {S::tentative_sync, E::sync_eval, "else", nullptr, S::tentative_sync, "counter++", count_cycle},
        {S::tentative_sync, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "stop cycles; local_clock := 0; IC := 0; own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::tentative_sync, E::in_permanent, "in schedule", in_schedule, S::tentative_sync, "keep best per channel",
         collect},
        {S::tentative_sync, E::in_permanent, "else", nullptr, S::tentative_sync, "OR membership into async membership",
         accumulate_async},
        {S::tentative_sync, E::clock_corr, "", nullptr, S::tentative_sync,
         "local_clock -= mean over channels (pit - smc_scheduled_receive_pit)", correct_clock},
        {S::tentative_sync, E::async_rotate, "", nullptr, S::tentative_sync, "clear the async accumulator just read",
         rotate_async},

        // SYNC
        {S::sync, E::async_eval, "clique: async >= sm_sync_async, or relative", sync_clique, S::unsync,
         "reset; send CS; timer := sm_restart_timeout_async", restart_unsync_async},
        {S::sync, E::async_eval, "else", nullptr, S::sync, "send IN (IC = local cycle, own bit)", dispatch_in},
        {S::sync, E::sync_eval, "popc = 0", sync_empty, S::integrate, "reset; timer := sm_restart_timeout_sync",
         restart_integrate_sync},
        {S::sync, E::sync_eval, "popc < sm_sync_sync", sync_lost, S::unsync,
         "reset; send CS; timer := sm_restart_timeout_sync", restart_unsync_sync},
        {S::sync, E::sync_eval, "else counter >= num_stable_cycles and sm_sync_to_stable_enabled", sync_to_stable,
         S::stable, "counter := 0", nullptr},
        {S::sync, E::sync_eval, "else", nullptr, S::sync, "counter++", count_cycle},
        {S::sync, E::ca_permanent, "", nullptr, S::wait_4_cycle_start_cs,
         "stop cycles; local_clock := 0; IC := 0; own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::sync, E::in_permanent, "in schedule", in_schedule, S::sync, "keep best per channel", collect},
        {S::sync, E::in_permanent, "else", nullptr, S::sync, "OR membership into async membership", accumulate_async},
        {S::sync, E::clock_corr, "", nullptr, S::sync,
         "local_clock -= mean over channels (pit - smc_scheduled_receive_pit)", correct_clock},
        {S::sync, E::async_rotate, "", nullptr, S::sync, "clear the async accumulator just read", rotate_async},

        // STABLE
        {S::stable, E::async_eval, "clique: async >= sm_stable_async, or relative", stable_clique, S::integrate,
         "reset; timer := sm_restart_timeout", restart_integrate},
        {S::stable, E::async_eval, "else", nullptr, S::stable, "send IN (IC = local cycle, own bit)", dispatch_in},
        {S::stable, E::sync_eval, "popc < sm_stable_sync and counter >= num_unstable_cycles", stable_lost,
         S::integrate, "reset; timer := sm_restart_timeout", restart_integrate},
        {S::stable, E::sync_eval, "else popc < sm_stable_sync", stable_weak, S::stable, "counter++", count_cycle},
        {S::stable, E::sync_eval, "else", nullptr, S::stable, "counter := 0", zero_counter},
        {S::stable, E::ca_permanent, "stable_ca_enabled", stable_ca_enabled, S::wait_4_cycle_start_cs,
         "stop cycles; local_clock := 0; IC := 0; own bit; timer := ca_offset", wait_cycle_start_cs},
        {S::stable, E::in_permanent, "in schedule", in_schedule, S::stable, "keep best per channel", collect},
        {S::stable, E::in_permanent, "else", nullptr, S::stable, "OR membership into async membership", accumulate_async},
        {S::stable, E::clock_corr, "", nullptr, S::stable,
         "local_clock -= mean over channels (pit - smc_scheduled_receive_pit)", correct_clock},
        {S::stable, E::async_rotate, "", nullptr, S::stable, "clear the async accumulator just read", rotate_async},
    };
};

sm_role::sm_role(const sync_params& p, sync_context& ctx, std::uint32_t own_bit_index, async_events arming)
    : p_(p), ctx_(ctx), own_bit_(own_bit_index), rounds_(p, ctx, arming) {
    // pcf_membership_new has 32 bits, one per SM (as6802.md §3.8).
    if (own_bit_index >= 32)
        throw std::invalid_argument("sm_role: bit index " + std::to_string(own_bit_index) + " >= 32");
}

std::string sm_role::transition_table_markdown() {
    return tte::transition_table_markdown(rules::table, +[](smc_event e) { return to_string(e); });
}

// ---- events ----

void sm_role::power_on() { handle(input{E::power_on}); }

void sm_role::on_permanent(const permanent_pcf& pcf) {
    // Different sync domains never synchronise; a foreign priority is not ours either (§3.1).
    if (pcf.fields.sync_domain != p_.sync_domain || pcf.fields.sync_priority != p_.sync_priority) return;
    input in{E::in_permanent, &pcf, popcount(pcf.fields.membership_new)};
    switch (static_cast<pcf_type>(pcf.fields.type)) {
    case pcf_type::integration: in.deviation = rounds_.in_schedule(pcf); break;
    case pcf_type::coldstart: in.event = E::cs_permanent; break;
    case pcf_type::coldstart_ack: in.event = E::ca_permanent; break;
    default: return;   // not a PCF type we know
    }
    handle(in);
}

void sm_role::on_timer(std::uint32_t id) {
    if (id == state_timer_id) {
        handle(input{E::timeout});
        return;
    }
    const std::optional<smc_event> e = rounds_.on_timer(id);
    if (!e) return;
    input in{*e};
    if (*e == E::sync_eval) {
        // local_sync_membership := the best in-schedule PCF of the round (§5.1).
        sync_membership_ = rounds_.best_membership();
        in.popcount = local_sync_membership();
    } else if (*e == E::async_eval) {
        in.popcount = popcount(rounds_.async_current());
    }
    handle(in);
}

void sm_role::handle(const input& in) {
    std::string why;
    const row* t = find_transition(rules::table, *this, state_, in.event, in, why);
    if (t == nullptr) return;   // nothing to do with this event in this state
    if (t->to != state_) {
        // Timer expiries are named after the timer; an unexplained event after itself.
        if (in.event == E::timeout)
            why = t->guard != nullptr ? std::string(state_timer_name_) + ": " + why : state_timer_name_;
        else if (why.empty())
            why = to_string(in.event);
        const sync_state from = state_;
        state_ = t->to;
        stable_counter_ = 0;   // the counter counts cycles of the state it is in
        ctx_.state_changed(from, state_, why.c_str());
    }
    if (t->action != nullptr) t->action(*this, in);
}

std::uint32_t sm_role::local_integration_cycle() const { return cycle_of(ctx_.local_now(), p_); }

// ---- helpers ----

void sm_role::reset() {
    rounds_.reset();
    cancel_state_timer();
    align_clock(0, 0, "reset");
    sync_membership_ = 0;
    stable_counter_ = 0;
    ca_sent_at_.reset();
}

void sm_role::restart(ps_t timeout, const char* timer_name, bool send_cs) {
    ++stats_.restarts;
    reset();
    // Entering UNSYNC sends CS (as6802.md §4.2, UNSYNC "on entry"); in INTEGRATE the SM
    // first listens for the surviving clique (§5.3).
    if (send_cs) send(pcf_type::coldstart);
    arm_state_timer(timeout, timer_name);
}

void sm_role::align_clock(std::uint32_t cycle, ps_t pit, const char* why) {
    const ps_t step = alignment_step(ctx_.local_now(), cycle, pit, p_);
    if (step != 0) ctx_.step_clock(step, why);
}

void sm_role::adopt(const permanent_pcf& pcf) {
    // local_clock := smc_scheduled_receive_pit; local_integration_cycle := pcf IC (§3.7).
    align_clock(pcf.fields.integration_cycle, p_.smc_scheduled_receive_pit, "integrate");
    sync_membership_ = pcf.fields.membership_new;
}

void sm_role::arm_state_timer(ps_t duration, const char* name) {
    state_timer_name_ = name;
    ctx_.set_timer(state_timer_id, ctx_.local_now() + duration);
}

void sm_role::cancel_state_timer() { ctx_.cancel_timer(state_timer_id); }

void sm_role::send(pcf_type type) {
    pcf_fields f;
    // CS and CA follow a reset, so the clock reads cycle 0; IN carries the cycle it starts.
    f.integration_cycle = cycle_of(ctx_.local_now(), p_);
    f.membership_new = own_mask();
    f.sync_priority = p_.sync_priority;
    f.sync_domain = p_.sync_domain;
    f.type = static_cast<std::uint8_t>(type);
    f.transparent_clock = 0;
    switch (type) {
    case pcf_type::coldstart: ++stats_.cs_sent; break;
    case pcf_type::coldstart_ack: ++stats_.ca_sent; break;
    case pcf_type::integration: ++stats_.in_sent; break;
    }
    ctx_.dispatch_pcf(f);
}

} // namespace tte
