#pragma once
// Hand-filled AS6802 parameters for the SM/SC/round tests (not derive_sync_params, so the
// expected times below stay fixed). The timing chain is CoRE4INET's SI "medium" example
// (as6802.md §3.5, §7) in ticks of 80 ns:
//
//   P = 80 t = 6.4 us, mtd = 609 t = 48.72 us, OW = P, f = 0 (one OW), calc = 5 t = 0.4 us
//   dispatch_delay = 2P + 1 t = 161 t = 12.88 us
//   cmd = OW + calc + dispatch_delay = 246 t = 19.68 us
//   AW = 2P = 12.8 us                       clock_corr_delay = 2P + 1 t = 12.88 us
//   sm_dispatch_pit = smc_async_eval_pit = 0
//   smc_scheduled_receive_pit = 2 mtd + cmd = 1464 t = 117.12 us  (window 110.72 .. 123.52 us)
//   smc_sync_eval_pit = 117.12 + 6.4       = 1544 t = 123.52 us
//   smc_clock_corr_pit = 117.12 + 12.88    = 1625 t = 130.00 us
//   async rotate pit = 1 ms - AW           = 987.2 us
//   int cycle = 1 ms, 4 cycles (cluster 4 ms)
//   listen = coldstart = restart timeouts = 1 ms
//   cs_offset = 2 mtd + cmd + 84 t = 1548 t = 123.84 us
//   ca_round_trip = 2 mtd + cmd + hw (0) + P = 1544 t = 123.52 us, ca_acceptance_window = 2P:
//       a CA is accepted 117.12 .. 129.92 us after the own CA
//   ca_offset = 3400 t = 272 us
// Six SMs (bits 0..5); thresholds chosen distinct so each guard is visible:
//   integrate/unsync -> sync 4, -> wait/tentative 2; tentative: to_sync 4, sync 2, async 3;
//   sync: sync 3, async 3; stable: sync 3, async 3; wait async 2; SC: integrate 4, 3/3, 3/3.
// num_stable_cycles 3, num_unstable_cycles 0; sync domain 2, priority 4.
#include "ttethernet/sync/sync_types.h"

namespace tte::test {

constexpr ps_t us = ps_per_us;
constexpr ps_t ms = ps_per_ms;
constexpr ps_t tick = 80 * ps_per_ns;

constexpr ps_t sched_pit = 1464 * tick;       // 117.12 us
constexpr ps_t sync_eval_pit = 1544 * tick;   // 123.52 us
constexpr ps_t corr_pit = 1625 * tick;        // 130 us
constexpr ps_t half_aw = 80 * tick;           // 6.4 us

inline sync_params smc_test_params() {
    sync_params p;
    p.int_cycle_duration = 1 * ms;
    p.max_integration_cycles = 4;
    p.precision = 80 * tick;
    p.max_transmission_delay = 609 * tick;
    p.observation_window = 80 * tick;
    p.faulty_sms = 0;
    p.calculation_overhead = 5 * tick;
    p.cm_hardware_delay = 0;
    p.max_pcf_membership = 6;
    p.num_stable_cycles = 3;
    p.num_unstable_cycles = 0;
    p.sync_domain = 2;
    p.sync_priority = 4;

    p.dispatch_delay = 161 * tick;
    p.compression_master_delay = 246 * tick;
    p.acceptance_window = 160 * tick;
    p.clock_corr_delay = 161 * tick;
    p.sm_dispatch_pit = 0;
    p.smc_scheduled_receive_pit = sched_pit;
    p.smc_sync_eval_pit = sync_eval_pit;
    p.smc_clock_corr_pit = corr_pit;
    p.cm_scheduled_pit = 694 * tick;
    p.cm_sync_eval_pit = 774 * tick;
    p.cm_clock_corr_pit = 855 * tick;

    p.sm_listen_timeout = 1 * ms;
    p.sm_coldstart_timeout = 1 * ms;
    p.sm_restart_timeout_sync = 1 * ms;
    p.sm_restart_timeout_async = 1 * ms;
    p.sm_restart_timeout = 1 * ms;
    p.cs_offset = 1548 * tick;
    p.ca_round_trip = 1544 * tick;
    p.ca_acceptance_window = 160 * tick;
    p.ca_offset = 3400 * tick;
    p.tick = tick;

    sync_thresholds& t = p.thresholds;
    t.sm_integrate_to_sync = 4;
    t.sm_integrate_to_wait = 2;
    t.sm_unsync_to_sync = 4;
    t.sm_unsync_to_tentative = 2;
    t.sm_tentative_to_sync = 4;
    t.sm_tentative_sync_sync = 2;
    t.sm_tentative_sync_async = 3;
    t.sm_sync_sync = 3;
    t.sm_sync_async = 3;
    t.sm_stable_sync = 3;
    t.sm_stable_async = 3;
    t.sm_wait_async = 2;
    t.sc_integrate_to_sync = 4;
    t.sc_sync_sync = 3;
    t.sc_sync_async = 3;
    t.sc_stable_sync = 3;
    t.sc_stable_async = 3;
    return p;
}

} // namespace tte::test
