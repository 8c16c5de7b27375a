#pragma once
// Derivation and checking of the AS6802 parameters of one synchronisation domain
// (as6802.md §3.4, §3.5, §4.1, §7).
//
// derive_sync_params() fills every derived field of sync_params that was left at 0 and
// keeps every value that was configured. Symbols: P = precision, f = faulty_sms,
// mtd = max_transmission_delay, OW = observation_window, max_OW = f + 1,
// calc = calculation_overhead, hw = cm_hardware_delay, cmd = compression_master_delay,
// AW = acceptance_window, tick = the "+1" granule, N = max_pcf_membership.
//
// Timing chain                      default
//   observation_window              P
//   acceptance_window               2P (f <= 1), 3P (f = 2)
//   clock_corr_delay                AW + tick          (2P+1 / 3P+1 ticks; > AW, Eq. 20)
//   dispatch_delay                  2P + tick
//   compression_master_delay        max_OW*OW + calc + dispatch_delay + hw
//   sm_dispatch_pit                 0
//   cm_scheduled_pit                sm_dispatch_pit + mtd + max_OW*OW + calc
//   cm_clock_corr_pit               cm_scheduled_pit + dispatch_delay
//   cm_sync_eval_pit                cm_scheduled_pit + AW/2
//   smc_scheduled_receive_pit       sm_dispatch_pit + 2*mtd + cmd
//   smc_sync_eval_pit               smc_scheduled_receive_pit + AW/2
//   smc_clock_corr_pit              smc_scheduled_receive_pit + clock_corr_delay
// Timeouts
//   sm_listen/coldstart/restart*,   int_cycle_duration (C4 examples: 12500 ticks = 1 cycle)
//   cm_listen/restart_timeout
//   cs_offset                       2*mtd + cmd + one 64-byte PCF on the wire incl. preamble
//                                   and IFG (84 byte times at link_rate_bps)
//   ca_round_trip                   2*mtd + cmd + hw (centre of the CA acceptance window; §4.1 adds P)
//   ca_acceptance_window            2P
//   cm_ca_enabled_timeout           num_channels*(2*mtd + cs_offset + cmd) + drift_error
//   ca_offset                       cm_ca_enabled_timeout (the least value the C4 constraint
//                                   ca_offset >= cm_ca_enabled_timeout allows)
//   cm_wait_4_in_timeout            2*mtd + ca_offset + cmd + drift_error
//   with drift_error = P.
// Thresholds (popcounts; the C4 examples set all of them to N; see sync_thresholds)
//   "stay/enter synchronised"       N - f (at least 1): f silent or faulty SMs neither block
//                                   integration nor force a restart
//   "tentative/wait" entry          f + 1 (at most N - f): at least one correct SM vouches
//   async (clique detection)        f + 1 (at most N): f faulty SMs alone cannot make a
//                                   correct device restart
#include <cstdint>
#include <string>
#include <vector>

#include "ttethernet/sync/sync_types.h"

namespace tte {

constexpr std::uint64_t default_sync_link_rate_bps = 100'000'000;

// `link_rate_bps` sets the frame time in cs_offset; `num_channels` (independent CMs an SM
// is connected to) scales cm_ca_enabled_timeout as in the C4 formula (its examples use 1).
sync_params derive_sync_params(sync_params configured, std::uint64_t link_rate_bps = default_sync_link_rate_bps,
                               std::uint32_t num_channels = 1);

// The thresholds alone (used by derive_sync_params): every 0 field gets its default.
sync_thresholds derive_sync_thresholds(sync_thresholds configured, std::uint32_t max_pcf_membership,
                                       std::uint32_t faulty_sms);

// Human-readable problems of a (derived) parameter set; empty = usable.
std::vector<std::string> check_sync_params(const sync_params& p);

} // namespace tte
