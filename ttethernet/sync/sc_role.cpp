#include "ttethernet/sync/sc_role.h"

#include "ttethernet/sync/state_table.h"

namespace tte {

using S = sync_state;
using E = smc_event;
using row = transition<sc_role, smc_event, sc_role::input>;

// as6802.md §4.5, written like the SM's rules (sm_role.cpp).
struct sc_role::rules {
    using in_t = sc_role::input;
    static const sync_thresholds& th(const sc_role& r) { return r.p_.thresholds; }

    // ---- guards ----
    static bool integrate_to_sync(const sc_role& r, const in_t& in, std::string& why) {
        return at_least(why, "IN popcount", in.popcount, "sc_integrate_to_sync", th(r).sc_integrate_to_sync);
    }
    static bool in_schedule(const sc_role&, const in_t& in, std::string&) { return in.deviation.has_value(); }
    static bool sync_clique(const sc_role& r, const in_t& in, std::string& why) {
        return clique_guard(why, in.popcount, "sc_sync_async", th(r).sc_sync_async, r.local_sync_membership(),
                            r.p_.relative_clique_detection);
    }
    static bool sync_lost(const sc_role& r, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "sc_sync_sync", th(r).sc_sync_sync);
    }
    static bool sync_to_stable(const sc_role& r, const in_t&, std::string& why) {
        return r.p_.sc_sync_to_stable_enabled &&
               at_least(why, "sync eval: stable cycles", r.stable_counter_, "num_stable_cycles", r.p_.num_stable_cycles);
    }
    static bool stable_clique(const sc_role& r, const in_t& in, std::string& why) {
        return clique_guard(why, in.popcount, "sc_stable_async", th(r).sc_stable_async, r.local_sync_membership(),
                            r.p_.relative_clique_detection);
    }
    static bool stable_lost(const sc_role& r, const in_t& in, std::string& why) {
        return unstable_too_long(why, below(why, "sync eval: popcount", in.popcount, "sc_stable_sync", th(r).sc_stable_sync),
                                 r.stable_counter_, r.p_.num_unstable_cycles);
    }
    static bool stable_weak(const sc_role& r, const in_t& in, std::string& why) {
        return below(why, "sync eval: popcount", in.popcount, "sc_stable_sync", th(r).sc_stable_sync);
    }

    // ---- actions ----
    static void adopt_and_run(sc_role& r, const in_t& in) {
        r.rounds_.reset();
        // local_clock := smc_scheduled_receive_pit; local_integration_cycle := pcf IC (§3.7).
        const ps_t step =
            alignment_step(r.ctx_.local_now(), in.pcf->fields.integration_cycle, r.p_.smc_scheduled_receive_pit, r.p_);
        if (step != 0) r.ctx_.step_clock(step, "integrate");
        r.sync_membership_ = in.pcf->fields.membership_new;
        r.rounds_.accept(in.pcf->port, in.pcf->fields.membership_new, 0);   // this round's PCF, as in the SM
        r.rounds_.start_cycles(r.ctx_.local_now() + 1);
    }
    static void collect(sc_role& r, const in_t& in) {
        r.rounds_.accept(in.pcf->port, in.pcf->fields.membership_new, *in.deviation);
    }
    static void accumulate_async(sc_role& r, const in_t& in) {
        r.rounds_.accept_out_of_schedule(in.pcf->fields.membership_new, in.pcf->permanence_pit);
    }
    static void count_cycle(sc_role& r, const in_t&) { ++r.stable_counter_; }
    static void zero_counter(sc_role& r, const in_t&) { r.stable_counter_ = 0; }
    static void correct_clock(sc_role& r, const in_t&) {
        const bool any = !r.rounds_.round().empty();
        const ps_t clock_corr = r.rounds_.correct_clock();
        if (!any) return;
        r.last_clock_corr_ = clock_corr;
        ++r.stats_.clock_corrections;
    }
    static void rotate_async(sc_role& r, const in_t&) { r.rounds_.rotate_async(); }
    static void restart(sc_role& r, const in_t&) {
        ++r.stats_.restarts;
        r.reset();
    }

    // ---- the table ----
    static constexpr row table[] = {
        {S::init, E::power_on, "", nullptr, S::integrate, "listen (no timer: an SC never coldstarts)", nullptr},

        {S::integrate, E::in_permanent, "popc >= sc_integrate_to_sync", integrate_to_sync, S::sync,
         "adopt clock/IC; start cycles", adopt_and_run},

        // SYNC
        {S::sync, E::async_eval, "clique: async >= sc_sync_async, or relative", sync_clique, S::integrate, "reset",
         restart},
        {S::sync, E::sync_eval, "popc < sc_sync_sync", sync_lost, S::integrate, "reset", restart},
        {S::sync, E::sync_eval, "else counter >= num_stable_cycles and sc_sync_to_stable_enabled", sync_to_stable,
         S::stable, "counter := 0", nullptr},
        {S::sync, E::sync_eval, "else", nullptr, S::sync, "counter++", count_cycle},
        {S::sync, E::in_permanent, "in schedule", in_schedule, S::sync, "keep best per channel", collect},
        {S::sync, E::in_permanent, "else", nullptr, S::sync, "OR membership into async membership", accumulate_async},
        {S::sync, E::clock_corr, "", nullptr, S::sync,
         "local_clock -= mean over channels (pit - smc_scheduled_receive_pit)", correct_clock},
        {S::sync, E::async_rotate, "", nullptr, S::sync, "clear the async accumulator just read", rotate_async},

        // STABLE
        {S::stable, E::async_eval, "clique: async >= sc_stable_async, or relative", stable_clique, S::integrate,
         "reset", restart},
        {S::stable, E::sync_eval, "popc < sc_stable_sync and counter >= num_unstable_cycles", stable_lost,
         S::integrate, "reset", restart},
        {S::stable, E::sync_eval, "else popc < sc_stable_sync", stable_weak, S::stable, "counter++", count_cycle},
        {S::stable, E::sync_eval, "else", nullptr, S::stable, "counter := 0", zero_counter},
        {S::stable, E::in_permanent, "in schedule", in_schedule, S::stable, "keep best per channel", collect},
        {S::stable, E::in_permanent, "else", nullptr, S::stable, "OR membership into async membership", accumulate_async},
        {S::stable, E::clock_corr, "", nullptr, S::stable,
         "local_clock -= mean over channels (pit - smc_scheduled_receive_pit)", correct_clock},
        {S::stable, E::async_rotate, "", nullptr, S::stable, "clear the async accumulator just read", rotate_async},
    };
};

namespace {
// Lazy arming only where it changes nothing: with a threshold of 0 (never derived so; the
// parameter check rejects it) an empty async membership would already be a clique.
async_events arming_for(const sync_params& p, async_events wanted) {
    const bool empty_is_no_clique = p.thresholds.sc_sync_async > 0 && p.thresholds.sc_stable_async > 0;
    return wanted == async_events::lazy && !empty_is_no_clique ? async_events::ranked_every_cycle : wanted;
}
} // namespace

sc_role::sc_role(const sync_params& p, sync_context& ctx, async_events arming)
    : p_(p), ctx_(ctx), rounds_(p, ctx, arming_for(p, arming)) {}

std::string sc_role::transition_table_markdown() {
    return tte::transition_table_markdown(rules::table, +[](smc_event e) { return to_string(e); });
}

void sc_role::power_on() { handle(input{E::power_on}); }

void sc_role::on_permanent(const permanent_pcf& pcf) {
    if (pcf.fields.sync_domain != p_.sync_domain || pcf.fields.sync_priority != p_.sync_priority) return;
    // Only IN PCFs concern an SC; CS and CA belong to the masters' startup.
    if (static_cast<pcf_type>(pcf.fields.type) != pcf_type::integration) return;
    handle(input{E::in_permanent, &pcf, popcount(pcf.fields.membership_new), rounds_.in_schedule(pcf)});
}

void sc_role::on_timer(std::uint32_t id) {
    const std::optional<smc_event> e = rounds_.on_timer(id);
    if (!e) return;
    input in{*e};
    if (*e == E::sync_eval) {
        sync_membership_ = rounds_.best_membership();
        in.popcount = local_sync_membership();
    } else if (*e == E::async_eval) {
        in.popcount = popcount(rounds_.async_current());
    }
    handle(in);
}

void sc_role::handle(const input& in) {
    std::string why;
    const row* t = find_transition(rules::table, *this, state_, in.event, in, why);
    if (t == nullptr) return;
    if (t->to != state_) {
        if (why.empty()) why = to_string(in.event);
        const sync_state from = state_;
        state_ = t->to;
        stable_counter_ = 0;   // the counter counts cycles of the state it is in
        ctx_.state_changed(from, state_, why.c_str());
    }
    if (t->action != nullptr) t->action(*this, in);
}

std::uint32_t sc_role::local_integration_cycle() const { return cycle_of(ctx_.local_now(), p_); }

// Reset (as6802.md §5.3): cycles stopped, round and memberships forgotten. The clock keeps
// running: an SC has no coldstart to align to, and its next adoption steps it anyway.
void sc_role::reset() {
    rounds_.reset();
    sync_membership_ = 0;
    stable_counter_ = 0;
}

} // namespace tte
