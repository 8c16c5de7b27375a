#include "ttethernet/sync/cm_si_role.h"

#include <iterator>

namespace tte {

using S = sync_state;
using E = cm_event;
using row = cm_transition<cm_si_role>;

// as6802.md §4.3: the guards, the actions and the table. Guards that decide a state change
// write its reason into `why`.
struct cm_si_role::rules {
    using R = cm_si_role;

    // ---- guards ----
    static bool integrate_to_sync(const R& r, const cm_input& in, std::string& why) {
        return at_least(why, "compressed IN popcount", in.popcount, "cm_integrate_to_sync",
                        r.th().cm_integrate_to_sync);
    }
    static bool unsync_to_sync(const R& r, const cm_input& in, std::string& why) {
        return at_least(why, "compressed IN popcount", in.popcount, "cm_unsync_to_sync", r.th().cm_unsync_to_sync);
    }
    static bool ca_shows_coldstart(const R& r, const cm_input& in, std::string& why) {
        // Strictly more than the sync threshold (§4.3).
        return at_least(why, "compressed CA popcount", in.popcount, "cm_sync_sync + 1", r.th().cm_sync_sync + 1);
    }
    static bool wait_4_in_to_sync(const R& r, const cm_input& in, std::string& why) {
        return at_least(why, "compressed IN popcount", in.popcount, "cm_sync_sync", r.th().cm_sync_sync);
    }
    static bool in_schedule(const R&, const cm_input& in, std::string&) { return in.deviation.has_value(); }
    static bool sync_clique(const R& r, const cm_input& in, std::string& why) {
        return clique_guard(why, in.async_popcount, "cm_sync_async", r.th().cm_sync_async, in.popcount, false);
    }
    static bool sync_lost(const R& r, const cm_input& in, std::string& why) {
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
    static void relay_cs_enable_ca(R& r, const cm_input& in) {
        r.relay(*in.pcf);
        enable_ca(r, in);
    }
    static void enable_ca(R& r, const cm_input&) {
        r.reset();
        r.arm_state_timer(r.p_.cm_ca_enabled_timeout, "CA enabled timeout");
    }
    static void compress_ca(R& r, const cm_input& in) { r.compress_ca(*in.pcf); }
    static void relay_compressed_ca(R& r, const cm_input& in) { r.dispatch_compressed_ca(in.cp); }
    static void wait_for_in(R& r, const cm_input&) {
        r.reset();
        r.arm_state_timer(r.p_.cm_wait_4_in_timeout, "wait 4 IN timeout");
    }
    static void keep_best(R& r, const cm_input& in) { r.keep_best(in.cp, *in.deviation); }
    static void note_async(R& r, const cm_input& in) { r.note_async(in.cp.membership); }
    static void correct_clock(R& r, const cm_input&) { r.correct_clock(); }
    static void count_cycle(R& r, const cm_input&) { r.count_cycle(); }
    static void zero_counter(R& r, const cm_input&) { r.zero_counter(); }

    // One row per transition of as6802.md §4.3, searched in order for (state, event); rows
    // of one (state, event) are ordered so that a later guard may assume the earlier ones
    // failed ("else" in the guard text). Events without a row are ignored in that state.
    static constexpr row table[] = {
        {S::init, E::power_on, "", nullptr, S::integrate, "timer := cm_listen_timeout", listen},

        // INTEGRATE: listen for a running cluster; no coldstart traffic gets through.
        {S::integrate, E::compressed_in, "popc >= cm_integrate_to_sync", integrate_to_sync, S::sync,
         "local_clock := cm_scheduled_pit; IC := CP's IC; dispatch CP after dispatch_delay; start cycles", adopt},
        {S::integrate, E::cs_permanent, "", nullptr, S::integrate, "blocked (not relayed)", nullptr},
        {S::integrate, E::ca_permanent, "", nullptr, S::integrate, "blocked (not compressed)", nullptr},
        {S::integrate, E::timeout, "", nullptr, S::unsync, "reset", reset},

        // UNSYNC: take part in a coldstart, or integrate into a cluster that appears.
        {S::unsync, E::cs_permanent, "", nullptr, S::ca_enabled,
         "relay CS to all ports; reset; timer := cm_ca_enabled_timeout", relay_cs_enable_ca},
        {S::unsync, E::ca_permanent, "", nullptr, S::unsync, "compress", compress_ca},
        {S::unsync, E::compressed_ca, "popc > cm_sync_sync", ca_shows_coldstart, S::ca_enabled,
         "reset; timer := cm_ca_enabled_timeout", enable_ca},
        {S::unsync, E::compressed_in, "popc >= cm_unsync_to_sync", unsync_to_sync, S::sync,
         "adopt (as INTEGRATE -> SYNC)", adopt},

        // CA_ENABLED: compress the SMs' CAs and relay the compressed CA.
        {S::ca_enabled, E::ca_permanent, "", nullptr, S::ca_enabled, "compress", compress_ca},
        {S::ca_enabled, E::compressed_ca, "", nullptr, S::ca_enabled, "dispatch compressed CA after dispatch_delay",
         relay_compressed_ca},
        {S::ca_enabled, E::timeout, "", nullptr, S::wait_4_in, "reset; timer := cm_wait_4_in_timeout", wait_for_in},

        // WAIT_4_IN: the SMs start cycle 0 ca_offset after the CA; wait for their INs.
        {S::wait_4_in, E::compressed_in, "popc >= cm_sync_sync", wait_4_in_to_sync, S::sync,
         "adopt (as INTEGRATE -> SYNC)", adopt},
        {S::wait_4_in, E::timeout, "", nullptr, S::unsync, "reset", reset},

        // SYNC
        {S::sync, E::compressed_in, "in schedule (same cycle, |CP - cm_scheduled_pit| <= AW/2)", in_schedule, S::sync,
         "keep if best of round (more bits, or equal and later); dispatch it after dispatch_delay", keep_best},
        {S::sync, E::compressed_in, "else", nullptr, S::sync, "async membership |= CP membership", note_async},
        {S::sync, E::clock_corr, "", nullptr, S::sync, "local_clock -= best CP - cm_scheduled_pit", correct_clock},
        {S::sync, E::sync_eval, "async clique: popc(async) >= cm_sync_async", sync_clique, S::integrate,
         "reset; timer := cm_restart_timeout", restart},
        {S::sync, E::sync_eval, "else popc(sync) < cm_sync_sync", sync_lost, S::integrate,
         "reset; timer := cm_restart_timeout", restart},
        {S::sync, E::sync_eval, "else counter >= num_stable_cycles and cm_sync_to_stable_enabled", sync_to_stable,
         S::stable, "counter := 0", nullptr},
        {S::sync, E::sync_eval, "else", nullptr, S::sync, "counter++", count_cycle},

        // STABLE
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

std::string cm_si_role::transition_table_markdown() {
    return tte::transition_table_markdown(rules::table, +[](cm_event e) { return to_string(e); });
}

std::size_t cm_si_role::transition_count() { return std::size(rules::table); }

void cm_si_role::handle(const cm_input& in) {
    std::string why;
    const row* t = find_transition(rules::table, *this, state_, in.event, in, why);
    if (t == nullptr) return;   // nothing to do with this event in this state
    change_state(t->to, in.event, std::move(why));
    if (t->action != nullptr) t->action(*this, in);
}

} // namespace tte
