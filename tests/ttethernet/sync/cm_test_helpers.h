#pragma once
// Parameters and stimulus for the compression-master tests. Times are in ticks of 80 ns
// (C4), written `n * t`. The CM sees only permanent PCFs: a PCF an SM dispatches at real
// time d is injected at d + mtd (as6802.md §3.3), so the tests inject at real times.
#include <cstdint>
#include <vector>

#include "fake_context.h"
#include "ttethernet/sync/sync_params.h"

namespace tte::test {

constexpr ps_t t = 80 * ps_per_ns;

// CoRE4INET's StandardIntegrity_medium (as6802.md §7), derived (sync_params_test checks
// every number): P = OW = 80, mtd = 609, calc = 5, dispatch_delay = 161, AW = 160; for f = 0
// cm_scheduled_pit = 694, cm_sync_eval_pit = 774, cm_clock_corr_pit = 855, async rotation
// at 12500 - 160 = 12340; listen/restart 12500, cm_ca_enabled 3092, cm_wait_4_in 4944
// (ca_offset 3400). 1000 integration cycles per cluster cycle, so that cycle numbers are
// visible. Thresholds from derive_sync_thresholds(N, f).
inline sync_params c4_medium(std::uint32_t sms = 6, std::uint32_t faulty = 0) {
    sync_params p;
    p.int_cycle_duration = 12500 * t;
    p.max_integration_cycles = 1000;
    p.precision = 80 * t;
    p.max_transmission_delay = 609 * t;
    p.calculation_overhead = 5 * t;
    p.max_pcf_membership = sms;
    p.faulty_sms = faulty;
    p.ca_offset = 3400 * t;
    p.num_stable_cycles = 3;
    p.num_unstable_cycles = 0;
    return p;
}

// CoRE4INET's HighIntegrity_small: 3 SMs, mtd = 261, so cm_scheduled_pit = 346,
// cm_sync_eval_pit = 426, cm_clock_corr_pit = 507 (f = 0).
inline sync_params c4_hi_small() {
    sync_params p = c4_medium(3, 0);
    p.max_transmission_delay = 261 * t;
    p.ca_offset = 1800 * t;
    p.mode = integrity::high;
    return p;
}

// The PCFs of one round: SM `sms[i]` becomes permanent at real `first + offsets[i]`.
inline void inject_round(fake_context& ctx, pcf_type type, ps_t first, std::uint32_t ic,
                         const std::vector<std::uint32_t>& sms, const std::vector<ps_t>& offsets) {
    for (std::size_t i = 0; i < sms.size(); ++i)
        ctx.inject_at_real(first + offsets.at(i), make_pcf(type, ic, 1u << sms[i]));
}

inline std::vector<std::uint32_t> sm_range(std::uint32_t from, std::uint32_t to_inclusive) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = from; i <= to_inclusive; ++i) v.push_back(i);
    return v;
}

} // namespace tte::test
