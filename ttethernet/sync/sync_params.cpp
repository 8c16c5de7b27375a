#include "ttethernet/sync/sync_params.h"

#include <algorithm>
#include <initializer_list>
#include <utility>

namespace tte {
namespace {

template <class T>
void default_to(T& field, T value) {
    if (field == 0) field = value;
}

void derive_timing_chain(sync_params& p) {
    const ps_t P = p.precision;
    default_to(p.observation_window, P);
    default_to(p.acceptance_window, p.faulty_sms >= 2 ? 3 * P : 2 * P);
    default_to(p.clock_corr_delay, p.acceptance_window + p.tick);
    default_to(p.dispatch_delay, 2 * P + p.tick);

    const ps_t collection = static_cast<ps_t>(p.max_observation_windows()) * p.observation_window;
    default_to(p.compression_master_delay,
               collection + p.calculation_overhead + p.dispatch_delay + p.cm_hardware_delay);

    // The SMs' INs of a cycle leave at sm_dispatch_pit and are permanent at the CM mtd later;
    // the compressed pit of perfectly aligned inputs follows after the collection and the
    // calculation (as6802.md §3.5 writes it for sm_dispatch_pit = 0).
    default_to(p.cm_scheduled_pit, p.sm_dispatch_pit + p.max_transmission_delay + collection + p.calculation_overhead);
    default_to(p.cm_clock_corr_pit, p.cm_scheduled_pit + p.dispatch_delay);
    default_to(p.cm_sync_eval_pit, p.cm_scheduled_pit + p.acceptance_window / 2);

    default_to(p.smc_scheduled_receive_pit,
               p.sm_dispatch_pit + 2 * p.max_transmission_delay + p.compression_master_delay);
    default_to(p.smc_sync_eval_pit, p.smc_scheduled_receive_pit + p.acceptance_window / 2);
    default_to(p.smc_clock_corr_pit, p.smc_scheduled_receive_pit + p.clock_corr_delay);
}

void derive_timeouts(sync_params& p, std::uint64_t link_rate_bps, std::uint32_t num_channels) {
    const ps_t cycle = p.int_cycle_duration;
    for (ps_t* t : {&p.sm_listen_timeout, &p.sm_coldstart_timeout, &p.sm_restart_timeout_sync,
                    &p.sm_restart_timeout_async, &p.sm_restart_timeout, &p.cm_listen_timeout, &p.cm_restart_timeout})
        default_to(*t, cycle);

    const ps_t mtd2 = 2 * p.max_transmission_delay;
    const ps_t cmd = p.compression_master_delay;
    const ps_t drift_error = p.precision;
    // A CS/CA is a minimum-size frame: 8 bytes preamble/SFD + 64 bytes + 12 bytes IFG.
    default_to(p.cs_offset, mtd2 + cmd + frame_slot_time(min_frame_bytes, link_rate_bps));
    // The compressed CA returns 2 mtd + cmd (+ hw) after the median CA's dispatch, and an SM's
    // own CA lies within +-P of the median: centre the window there. (as6802.md §4.1 writes
    // "+ P"; with the window +-ca_acceptance_window/2 = +-P that puts the expected return on
    // the window's early edge, and an SM whose CA was later than the median misses it.)
    // A high-integrity CM relays CAs instead of compressing them (as6802.md §4.4): no cmd.
    default_to(p.ca_round_trip, mtd2 + (p.mode == integrity::high ? 0 : cmd) + p.cm_hardware_delay);
    default_to(p.ca_acceptance_window, 2 * p.precision);
    default_to(p.cm_ca_enabled_timeout,
               static_cast<ps_t>(num_channels) * (mtd2 + p.cs_offset + cmd) + drift_error);
    default_to(p.ca_offset, p.cm_ca_enabled_timeout);
    default_to(p.cm_wait_4_in_timeout, mtd2 + p.ca_offset + cmd + drift_error);
}

} // namespace

sync_thresholds derive_sync_thresholds(sync_thresholds t, std::uint32_t n, std::uint32_t f) {
    const std::uint32_t strong = n > f ? n - f : 1;
    const std::uint32_t weak = std::min(f + 1, strong);
    const std::uint32_t async = n > 0 ? std::min(f + 1, n) : f + 1;

    for (std::uint32_t* v : {&t.sm_integrate_to_sync, &t.sm_unsync_to_sync, &t.sm_tentative_to_sync, &t.sm_sync_sync,
                             &t.sm_stable_sync, &t.cm_integrate_to_sync, &t.cm_unsync_to_sync,
                             &t.cm_tentative_to_sync, &t.cm_sync_sync, &t.cm_stable_sync, &t.sc_integrate_to_sync,
                             &t.sc_sync_sync, &t.sc_stable_sync})
        default_to(*v, strong);
    for (std::uint32_t* v : {&t.sm_integrate_to_wait, &t.sm_unsync_to_tentative, &t.sm_tentative_sync_sync,
                             &t.sm_wait_async, &t.cm_integrate_to_wait, &t.cm_unsync_to_tentative, &t.cm_wait_sync,
                             &t.cm_tentative_sync_sync})
        default_to(*v, weak);
    for (std::uint32_t* v : {&t.sm_tentative_sync_async, &t.sm_sync_async, &t.sm_stable_async,
                             &t.cm_tentative_sync_async, &t.cm_sync_async, &t.cm_stable_async, &t.sc_sync_async,
                             &t.sc_stable_async})
        default_to(*v, async);
    return t;
}

sync_params derive_sync_params(sync_params p, std::uint64_t link_rate_bps, std::uint32_t num_channels) {
    derive_timing_chain(p);
    derive_timeouts(p, link_rate_bps, num_channels);
    p.thresholds = derive_sync_thresholds(p.thresholds, p.max_pcf_membership, p.faulty_sms);
    return p;
}

// --- checking ------------------------------------------------------------------------------

namespace {

class problems {
  public:
    void add(std::string s) { list_.push_back(std::move(s)); }
    std::vector<std::string> take() { return std::move(list_); }

    void positive(const char* name, ps_t v) {
        if (v <= 0) add(std::string(name) + " must be > 0 (is " + std::to_string(v) + " ps)");
    }
    // A pit must lie inside the integration cycle.
    void in_cycle(const char* name, ps_t v, ps_t cycle) {
        if (v < 0 || v >= cycle)
            add(std::string(name) + " (" + std::to_string(v) + " ps) lies outside the integration cycle [0, " +
                std::to_string(cycle) + " ps)");
    }
    // The acceptance window around `centre` must not reach into the neighbouring cycles.
    void window_in_cycle(const char* name, ps_t centre, ps_t half, ps_t cycle) {
        if (centre - half < 0 || centre + half >= cycle)
            add(std::string("acceptance window ") + name + " +/- AW/2 = [" + std::to_string(centre - half) + ", " +
                std::to_string(centre + half) + "] ps overlaps the neighbouring integration cycle (cycle " +
                std::to_string(cycle) + " ps)");
    }
    void threshold(const char* name, std::uint32_t v, std::uint32_t n) {
        if (v == 0) add(std::string("threshold ") + name + " is 0 (not derived?)");
        else if (n > 0 && v > n)
            add(std::string("threshold ") + name + " = " + std::to_string(v) + " exceeds max_pcf_membership = " +
                std::to_string(n) + ": the guard can never hold");
    }
    // `lower` gates a weaker transition taken only below `upper`: it must not exceed it.
    void ordered(const char* lower_name, std::uint32_t lower, const char* upper_name, std::uint32_t upper) {
        if (lower > upper)
            add(std::string(lower_name) + " = " + std::to_string(lower) + " > " + upper_name + " = " +
                std::to_string(upper) + ": the transition it gates is unreachable");
    }

  private:
    std::vector<std::string> list_;
};

void check_thresholds(problems& out, const sync_thresholds& t, std::uint32_t n) {
#define TTE_CHECK_THRESHOLD(field) out.threshold(#field, t.field, n)
    TTE_CHECK_THRESHOLD(sm_integrate_to_sync);
    TTE_CHECK_THRESHOLD(sm_integrate_to_wait);
    TTE_CHECK_THRESHOLD(sm_unsync_to_sync);
    TTE_CHECK_THRESHOLD(sm_unsync_to_tentative);
    TTE_CHECK_THRESHOLD(sm_tentative_to_sync);
    TTE_CHECK_THRESHOLD(sm_tentative_sync_sync);
    TTE_CHECK_THRESHOLD(sm_tentative_sync_async);
    TTE_CHECK_THRESHOLD(sm_sync_sync);
    TTE_CHECK_THRESHOLD(sm_sync_async);
    TTE_CHECK_THRESHOLD(sm_stable_sync);
    TTE_CHECK_THRESHOLD(sm_stable_async);
    TTE_CHECK_THRESHOLD(sm_wait_async);
    TTE_CHECK_THRESHOLD(cm_integrate_to_sync);
    TTE_CHECK_THRESHOLD(cm_integrate_to_wait);
    TTE_CHECK_THRESHOLD(cm_unsync_to_sync);
    TTE_CHECK_THRESHOLD(cm_unsync_to_tentative);
    TTE_CHECK_THRESHOLD(cm_wait_sync);
    TTE_CHECK_THRESHOLD(cm_tentative_to_sync);
    TTE_CHECK_THRESHOLD(cm_tentative_sync_sync);
    TTE_CHECK_THRESHOLD(cm_tentative_sync_async);
    TTE_CHECK_THRESHOLD(cm_sync_sync);
    TTE_CHECK_THRESHOLD(cm_sync_async);
    TTE_CHECK_THRESHOLD(cm_stable_sync);
    TTE_CHECK_THRESHOLD(cm_stable_async);
    TTE_CHECK_THRESHOLD(sc_integrate_to_sync);
    TTE_CHECK_THRESHOLD(sc_sync_sync);
    TTE_CHECK_THRESHOLD(sc_sync_async);
    TTE_CHECK_THRESHOLD(sc_stable_sync);
    TTE_CHECK_THRESHOLD(sc_stable_async);
#undef TTE_CHECK_THRESHOLD
    out.ordered("sm_integrate_to_wait", t.sm_integrate_to_wait, "sm_integrate_to_sync", t.sm_integrate_to_sync);
    out.ordered("sm_unsync_to_tentative", t.sm_unsync_to_tentative, "sm_unsync_to_sync", t.sm_unsync_to_sync);
    out.ordered("cm_integrate_to_wait", t.cm_integrate_to_wait, "cm_integrate_to_sync", t.cm_integrate_to_sync);
    out.ordered("cm_unsync_to_tentative", t.cm_unsync_to_tentative, "cm_unsync_to_sync", t.cm_unsync_to_sync);
}

} // namespace

std::vector<std::string> check_sync_params(const sync_params& p) {
    problems out;
    const ps_t cycle = p.int_cycle_duration;
    out.positive("int_cycle_duration", cycle);
    if (p.max_integration_cycles == 0) out.add("max_integration_cycles must be >= 1");
    out.positive("precision (P)", p.precision);
    out.positive("max_transmission_delay", p.max_transmission_delay);
    out.positive("observation_window", p.observation_window);
    out.positive("acceptance_window", p.acceptance_window);
    out.positive("tick", p.tick);
    if (p.faulty_sms > 2)
        out.add("faulty_sms = " + std::to_string(p.faulty_sms) + ": AS6802 tolerates at most 2 faulty SMs");
    if (p.faulty_sms == 2 && p.rule5 == five_input_rule::midpoint_p2_p4)
        out.add("faulty_sms = 2 with the (p2+p4)/2 five-input rule: two faulty inputs among five can pull the "
                "compressed pit outside the correct ones (use median_p3)");
    if (p.max_pcf_membership == 0) out.add("max_pcf_membership (number of SMs) must be >= 1");
    if (p.max_pcf_membership > 32)
        out.add("max_pcf_membership = " + std::to_string(p.max_pcf_membership) +
                ": the membership vector holds at most 32 SMs");
    if (p.acceptance_window > 0 && p.acceptance_window < 2 * p.precision)
        out.add("acceptance_window < 2P: correct PCFs may fall outside it");
    if (p.clock_corr_delay <= p.acceptance_window)
        out.add("clock_corr_delay must exceed acceptance_window (Eq. 20): correct only after the window closed");
    if (p.dispatch_delay <= p.acceptance_window / 2)
        out.add("dispatch_delay <= AW/2: the CM would correct its clock before its acceptance window closed");
    if (cycle > 0) {
        const ps_t half = p.acceptance_window / 2;
        out.window_in_cycle("cm_scheduled_pit", p.cm_scheduled_pit, half, cycle);
        out.window_in_cycle("smc_scheduled_receive_pit", p.smc_scheduled_receive_pit, half, cycle);
        out.in_cycle("cm_clock_corr_pit", p.cm_clock_corr_pit, cycle);
        out.in_cycle("smc_clock_corr_pit", p.smc_clock_corr_pit, cycle);
        out.in_cycle("sm_dispatch_pit", p.sm_dispatch_pit, cycle);
        // The async accumulators are cleared at int_cycle_duration - AW (as6802.md §5.2);
        // the evaluations must come before that in the cycle.
        if (p.cm_sync_eval_pit >= cycle - p.acceptance_window || p.smc_sync_eval_pit >= cycle - p.acceptance_window)
            out.add("sync evaluation pits must lie before int_cycle_duration - acceptance_window");
    }
    if (p.ca_offset < p.cm_ca_enabled_timeout)
        out.add("ca_offset (" + std::to_string(p.ca_offset) + " ps) < cm_ca_enabled_timeout (" +
                std::to_string(p.cm_ca_enabled_timeout) + " ps): SMs would start before the CM leaves CA_ENABLED");
    using named_time = std::pair<const char*, ps_t>;
    for (auto [name, v] : std::initializer_list<named_time>{{"sm_listen_timeout", p.sm_listen_timeout},
                           {"sm_coldstart_timeout", p.sm_coldstart_timeout},
                           {"sm_restart_timeout", p.sm_restart_timeout},
                           {"sm_restart_timeout_sync", p.sm_restart_timeout_sync},
                           {"sm_restart_timeout_async", p.sm_restart_timeout_async},
                           {"cm_listen_timeout", p.cm_listen_timeout},
                           {"cm_restart_timeout", p.cm_restart_timeout},
                           {"cm_ca_enabled_timeout", p.cm_ca_enabled_timeout},
                           {"cm_wait_4_in_timeout", p.cm_wait_4_in_timeout},
                           {"cs_offset", p.cs_offset},
                           {"ca_offset", p.ca_offset}})
        out.positive(name, v);
    check_thresholds(out, p.thresholds, p.max_pcf_membership);
    return out.take();
}

} // namespace tte
