#include "ttethernet/sync/cm_hi_role.h"

#include <iterator>

namespace tte {

using S = sync_state;
using E = cm_event;
using row = cm_transition<cm_hi_role>;

// as6802.md §4.4: the guards, the actions and the table. Guards that decide a state change
// write its reason into `why`.
struct cm_hi_role::rules {
    using R = cm_hi_role;

    // ---- guards ----
    static bool popcount_at_least(const cm_input& in, const char* name, std::uint32_t threshold, std::string& why) {
        return at_least(why, "compressed IN popcount", in.popcount, name, threshold);
    }
    static bool integrate_to_sync(const R& r, const cm_input& in, std::string& why) {
        return popcount_at_least(in, "cm_integrate_to_sync", r.th().cm_integrate_to_sync, why);
    }
    static bool integrate_to_wait(const R& r, const cm_input& in, std::string& why) {
        return popcount_at_least(in, "cm_integrate_to_wait", r.th().cm_integrate_to_wait, why);
    }
    static bool unsync_to_sync(const R& r, const cm_input& in, std::string& why) {
        return popcount_at_least(in, "cm_unsync_to_sync", r.th().cm_unsync_to_sync, why);
    }
    static bool unsync_to_tentative(const R& r, const cm_input& in, std::string& why) {
        return popcount_at_least(in, "cm_unsync_to_tentative", r.th().cm_unsync_to_tentative, why);
    }
    static bool wait_confirmed(const R& r, const cm_input& in, std::string& why) {
        return r.waiting_confirms(in) && popcount_at_least(in, "cm_wait_sync", r.th().cm_wait_sync, why);
    }
    static bool wait_unconfirmed(const R& r, const cm_input&, std::string& why) {
        return below(why, "sync membership popcount", popcount(r.sync_membership_bits()), "", 1);
    }
    static bool wait_confirmed_by_then(const R& r, const cm_input&, std::string& why) {
        return at_least(why, "sync membership popcount", popcount(r.sync_membership_bits()), "", 1);
    }
    static bool in_schedule(const R&, const cm_input& in, std::string&) { return in.deviation.has_value(); }
    static bool tentative_clique(const R& r, const cm_input& in, std::string& why) {
        return clique_guard(why, in.async_popcount, "cm_tentative_sync_async", r.th().cm_tentative_sync_async,
                            in.popcount, false);
    }
    static bool tentative_lost(const R& r, const cm_input& in, std::string& why) {
        return below(why, "sync clique: popcount", in.popcount, "cm_tentative_sync_sync",
                     r.th().cm_tentative_sync_sync);
    }
    static bool tentative_to_sync(const R& r, const cm_input& in, std::string& why) {
        return at_least(why, "sync eval: popcount", in.popcount, "cm_tentative_to_sync", r.th().cm_tentative_to_sync);
    }
    static bool sync_clique(const R& r, const cm_input& in, std::string& why) {
        return clique_guard(why, in.async_popcount, "cm_sync_async", r.th().cm_sync_async, in.popcount, false);
    }
    static bool sync_weak(const R& r, const cm_input& in, std::string& why) {
        return below(why, "sync clique: popcount", in.popcount, "cm_sync_sync", r.th().cm_sync_sync);
    }
    static bool sync_to_stable(const R& r, const cm_input&, std::string& why) {
        return r.p_.cm_sync_to_stable_enabled &&
               at_least(why, "stable cycles", r.stable_cycle_counter(), "num_stable_cycles", r.p_.num_stable_cycles);
    }
    static bool stable_clique(const R& r, const cm_input& in, std::string& why) {
        return clique_guard(why, in.async_popcount, "cm_stable_async", r.th().cm_stable_async, in.popcount, false);
    }
    static bool stable_weak(const R& r, const cm_input& in, std::string& why) {
        return below(why, "sync clique: popcount", in.popcount, "cm_stable_sync", r.th().cm_stable_sync);
    }
    static bool stable_lost(const R& r, const cm_input& in, std::string& why) {
        return unstable_too_long(why, stable_weak(r, in, why), r.stable_cycle_counter(), r.p_.num_unstable_cycles);
    }

    // ---- actions ----
    static void listen(R& r, const cm_input&) { r.arm_state_timer(r.p_.cm_listen_timeout, "listen timeout"); }
    static void reset(R& r, const cm_input&) { r.reset(); }
    static void restart(R& r, const cm_input&) { r.restart(); }
    static void adopt(R& r, const cm_input& in) { r.adopt(in.cp); }
    static void adopt_and_wait(R& r, const cm_input& in) { r.adopt_and_wait(in.cp); }
    static void realign(R& r, const cm_input& in) { r.realign(in.cp, *in.deviation); }
    static void start_cycles(R& r, const cm_input&) { r.start_cycles(); }
    static void relay(R& r, const cm_input& in) { r.relay(*in.pcf); }
    static void keep_best(R& r, const cm_input& in) { r.keep_best(in.cp, *in.deviation); }
    static void note_async(R& r, const cm_input& in) { r.note_async(in.cp.membership); }
    static void correct_clock(R& r, const cm_input&) { r.correct_clock(); }
    static void count_cycle(R& r, const cm_input&) { r.count_cycle(); }
    static void zero_counter(R& r, const cm_input&) { r.zero_counter(); }

    // One row per transition of as6802.md §4.4, searched in order for (state, event); rows
    // of one (state, event) are ordered so that a later guard may assume the earlier ones
    // failed ("else" in the guard text). Events without a row are ignored in that state.
    static constexpr row table[] = {
        {S::init, E::power_on, "", nullptr, S::integrate, "timer := cm_listen_timeout", listen},

        // INTEGRATE: listen for a running cluster.
        {S::integrate, E::compressed_in, "popc >= cm_integrate_to_sync", integrate_to_sync, S::sync,
         "local_clock := cm_scheduled_pit; IC := CP's IC; dispatch CP after dispatch_delay; start cycles", adopt},
        {S::integrate, E::compressed_in, "else popc >= cm_integrate_to_wait", integrate_to_wait,
         S::wait_4_cycle_start, "adopt clock/IC; dispatch CP; timer := int_cycle_duration + AW/2", adopt_and_wait},
        {S::integrate, E::cs_permanent, "", nullptr, S::integrate, "blocked (not relayed)", nullptr},
        {S::integrate, E::ca_permanent, "", nullptr, S::integrate, "relay CA (TC 0)", relay},
        {S::integrate, E::timeout, "", nullptr, S::unsync, "reset", reset},

        // UNSYNC: relay the coldstart; integrate when compressed INs appear.
        {S::unsync, E::compressed_in, "popc >= cm_unsync_to_sync", unsync_to_sync, S::sync,
         "adopt (as INTEGRATE -> SYNC)", adopt},
        {S::unsync, E::compressed_in, "else popc >= cm_unsync_to_tentative", unsync_to_tentative, S::tentative_sync,
         "adopt (as INTEGRATE -> SYNC)", adopt},
        {S::unsync, E::cs_permanent, "", nullptr, S::unsync, "relay CS (TC 0)", relay},
        {S::unsync, E::ca_permanent, "", nullptr, S::unsync, "relay CA (TC 0)", relay},

        // WAIT_4_CYCLE_START: confirm the adopted schedule one cycle later.
        {S::wait_4_cycle_start, E::compressed_in, "in schedule, later cycle, popc >= cm_wait_sync", wait_confirmed,
         S::wait_4_cycle_start, "local_clock -= CP - cm_scheduled_pit; sync membership := CP's; dispatch CP",
         realign},
        {S::wait_4_cycle_start, E::ca_permanent, "", nullptr, S::wait_4_cycle_start, "relay CA (TC 0)", relay},
        {S::wait_4_cycle_start, E::timeout, "sync membership = 0", wait_unconfirmed, S::unsync, "reset", reset},
        {S::wait_4_cycle_start, E::timeout, "else (sync membership > 0)", wait_confirmed_by_then, S::tentative_sync,
         "start cycles", start_cycles},

        // TENTATIVE_SYNC: scheduled operation on probation.
        {S::tentative_sync, E::compressed_in, "in schedule", in_schedule, S::tentative_sync,
         "keep if best of round; dispatch it", keep_best},
        {S::tentative_sync, E::compressed_in, "else", nullptr, S::tentative_sync, "async membership |= CP membership",
         note_async},
        {S::tentative_sync, E::ca_permanent, "", nullptr, S::tentative_sync, "relay CA (TC 0)", relay},
        {S::tentative_sync, E::clock_corr, "", nullptr, S::tentative_sync,
         "local_clock -= best CP - cm_scheduled_pit", correct_clock},
        {S::tentative_sync, E::sync_eval, "async clique: popc(async) >= cm_tentative_sync_async", tentative_clique,
         S::unsync, "reset", reset},
        {S::tentative_sync, E::sync_eval, "else popc(sync) < cm_tentative_sync_sync", tentative_lost, S::unsync,
         "reset", reset},
        {S::tentative_sync, E::sync_eval, "else popc(sync) >= cm_tentative_to_sync", tentative_to_sync, S::sync, "",
         nullptr},

        // SYNC
        {S::sync, E::compressed_in, "in schedule (same cycle, |CP - cm_scheduled_pit| <= AW/2)", in_schedule, S::sync,
         "keep if best of round (more bits, or equal and later); dispatch it after dispatch_delay", keep_best},
        {S::sync, E::compressed_in, "else", nullptr, S::sync, "async membership |= CP membership", note_async},
        {S::sync, E::clock_corr, "", nullptr, S::sync, "local_clock -= best CP - cm_scheduled_pit", correct_clock},
        {S::sync, E::sync_eval, "async clique: popc(async) >= cm_sync_async", sync_clique, S::integrate,
         "reset; timer := cm_restart_timeout", restart},
        {S::sync, E::sync_eval, "else popc(sync) < cm_sync_sync", sync_weak, S::tentative_sync,
         "keep the schedule", nullptr},
        {S::sync, E::sync_eval, "else counter >= num_stable_cycles and cm_sync_to_stable_enabled", sync_to_stable,
         S::stable, "counter := 0", nullptr},
        {S::sync, E::sync_eval, "else", nullptr, S::sync, "counter++", count_cycle},

        // STABLE (as SI)
        {S::stable, E::compressed_in, "in schedule", in_schedule, S::stable, "keep if best of round; dispatch it",
         keep_best},
        {S::stable, E::compressed_in, "else", nullptr, S::stable, "async membership |= CP membership", note_async},
        {S::stable, E::clock_corr, "", nullptr, S::stable, "local_clock -= best CP - cm_scheduled_pit",
         correct_clock},
        {S::stable, E::sync_eval, "async clique: popc(async) >= cm_stable_async", stable_clique, S::integrate,
         "reset; timer := cm_restart_timeout", restart},
        {S::stable, E::sync_eval, "else popc(sync) < cm_stable_sync and counter >= num_unstable_cycles", stable_lost,
         S::integrate, "reset; timer := cm_restart_timeout", restart},
        {S::stable, E::sync_eval, "else popc(sync) < cm_stable_sync", stable_weak, S::stable, "counter++",
         count_cycle},
        {S::stable, E::sync_eval, "else", nullptr, S::stable, "counter := 0", zero_counter},
    };
};

std::string cm_hi_role::transition_table_markdown() {
    return tte::transition_table_markdown(rules::table, +[](cm_event e) { return to_string(e); });
}

std::size_t cm_hi_role::transition_count() { return std::size(rules::table); }

void cm_hi_role::handle(const cm_input& in) {
    std::string why;
    const row* t = find_transition(rules::table, *this, state_, in.event, in, why);
    if (t == nullptr) return;   // nothing to do with this event in this state
    change_state(t->to, in.event, std::move(why));
    if (t->action != nullptr) t->action(*this, in);
}

} // namespace tte
