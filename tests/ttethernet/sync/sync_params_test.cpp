// derive_sync_params / check_sync_params against the CoRE4INET example numbers
// (as6802.md §3.5, §4.1, §7). All times in ticks of 80 ns.
#include <gtest/gtest.h>

#include <string>

#include "ttethernet/sync/sync_params.h"

namespace tte {
namespace {

constexpr ps_t t = 80 * ps_per_ns;   // one tick = one byte time at 100 Mbit/s

// What a scenario configures for the C4 SI examples: everything else is derived.
sync_params c4_configured(ps_t mtd_ticks, ps_t ca_offset_ticks, std::uint32_t sms) {
    sync_params p;
    p.int_cycle_duration = 12500 * t;   // 1 ms
    p.max_integration_cycles = 1000;
    p.precision = 80 * t;
    p.max_transmission_delay = mtd_ticks * t;
    p.calculation_overhead = 5 * t;
    p.max_pcf_membership = sms;
    p.ca_offset = ca_offset_ticks * t;   // C4 configures it (>= cm_ca_enabled_timeout)
    return p;
}

struct c4_column {
    const char* name;
    ps_t mtd, ca_offset;
    std::uint32_t sms;
    // expected (as6802.md §7)
    ps_t smc_scheduled_receive_pit, cm_scheduled_pit, cs_offset, cm_ca_enabled, cm_wait_4_in;
};

class c4_examples : public ::testing::TestWithParam<c4_column> {};

TEST_P(c4_examples, derived_timing_chain_matches_the_c4_tables) {
    const c4_column& c = GetParam();
    const sync_params p = derive_sync_params(c4_configured(c.mtd, c.ca_offset, c.sms));
    // cmd = max_OW*OW + calc + dispatch_delay + hw = 1*80 + 5 + (2*80 + 1) + 0 = 246
    EXPECT_EQ(p.compression_master_delay, 246 * t);
    // smc_scheduled_receive_pit = 0 + 2*mtd + 246;  cm_scheduled_pit = mtd + 80 + 5
    EXPECT_EQ(p.smc_scheduled_receive_pit, c.smc_scheduled_receive_pit * t);
    EXPECT_EQ(p.cm_scheduled_pit, c.cm_scheduled_pit * t);
    // cs_offset = 2*mtd + 246 + 84 (8 preamble + 64 frame + 12 IFG byte times)
    EXPECT_EQ(p.cs_offset, c.cs_offset * t);
    // cm_ca_enabled_timeout = 1*(2*mtd + cs_offset + 246) + P(80)
    EXPECT_EQ(p.cm_ca_enabled_timeout, c.cm_ca_enabled * t);
    // cm_wait_4_in_timeout = 2*mtd + ca_offset + 246 + 80
    EXPECT_EQ(p.cm_wait_4_in_timeout, c.cm_wait_4_in * t);
    EXPECT_GE(p.ca_offset, p.cm_ca_enabled_timeout);
    EXPECT_TRUE(check_sync_params(p).empty()) << check_sync_params(p).front();
}

INSTANTIATE_TEST_SUITE_P(as6802_section_7, c4_examples,
                         ::testing::Values(
                             // medium: 2*609 + 246 = 1464; 609 + 85 = 694; 1218 + 246 + 84 = 1548;
                             //         1218 + 1548 + 246 + 80 = 3092; 1218 + 3400 + 246 + 80 = 4944
                             c4_column{"SI_medium", 609, 3400, 6, 1464, 694, 1548, 3092, 4944},
                             // large: 1914 + 246 = 2160; 957 + 85 = 1042; 1914 + 246 + 84 = 2244;
                             //        1914 + 2244 + 246 + 80 = 4484; 1914 + 4700 + 246 + 80 = 6940
                             c4_column{"SI_large", 957, 4700, 20, 2160, 1042, 2244, 4484, 6940},
                             // HI small: 522 + 246 = 768; 261 + 85 = 346; 522 + 246 + 84 = 852;
                             //           522 + 852 + 246 + 80 = 1700; 522 + 1800 + 246 + 80 = 2648
                             c4_column{"HI_small", 261, 1800, 3, 768, 346, 852, 1700, 2648}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(derive_sync_params, medium_example_every_derived_field) {
    const sync_params p = derive_sync_params(c4_configured(609, 3400, 6));
    EXPECT_EQ(p.observation_window, 80 * t);         // P
    EXPECT_EQ(p.acceptance_window, 160 * t);         // 2P (f = 0)
    EXPECT_EQ(p.clock_corr_delay, 161 * t);          // AW + 1 tick
    EXPECT_EQ(p.dispatch_delay, 161 * t);            // 2P + 1 tick
    EXPECT_EQ(p.sm_dispatch_pit, 0);
    EXPECT_EQ(p.cm_clock_corr_pit, 855 * t);         // 694 + 161
    EXPECT_EQ(p.cm_sync_eval_pit, 774 * t);          // 694 + 80
    EXPECT_EQ(p.smc_sync_eval_pit, 1544 * t);        // 1464 + 80
    EXPECT_EQ(p.smc_clock_corr_pit, 1625 * t);       // 1464 + 161
    EXPECT_EQ(p.ca_round_trip, 1464 * t);            // 1218 + 246 + 0: the window's centre
    EXPECT_EQ(p.ca_acceptance_window, 160 * t);      // 2P
    for (ps_t v : {p.sm_listen_timeout, p.sm_coldstart_timeout, p.sm_restart_timeout, p.sm_restart_timeout_sync,
                   p.sm_restart_timeout_async, p.cm_listen_timeout, p.cm_restart_timeout})
        EXPECT_EQ(v, 12500 * t);                     // one integration cycle, as in every C4 example
}

TEST(derive_sync_params, ca_offset_defaults_to_the_least_allowed_value) {
    sync_params c = c4_configured(609, 0, 6);
    const sync_params p = derive_sync_params(c);
    EXPECT_EQ(p.ca_offset, 3092 * t);                // = cm_ca_enabled_timeout
    EXPECT_EQ(p.cm_wait_4_in_timeout, 4636 * t);     // 1218 + 3092 + 246 + 80
    EXPECT_TRUE(check_sync_params(p).empty());
}

TEST(derive_sync_params, two_faulty_sms_widen_windows_and_collection) {
    sync_params c = c4_configured(609, 0, 6);
    c.faulty_sms = 2;
    c.rule5 = five_input_rule::median_p3;
    const sync_params p = derive_sync_params(c);
    EXPECT_EQ(p.acceptance_window, 240 * t);                // 3P
    EXPECT_EQ(p.clock_corr_delay, 241 * t);                 // 3P + 1 tick
    EXPECT_EQ(p.dispatch_delay, 161 * t);                   // 2P + 1 tick, still > AW/2 = 120
    EXPECT_EQ(p.compression_master_delay, 406 * t);         // 3*80 + 5 + 161
    EXPECT_EQ(p.cm_scheduled_pit, 854 * t);                 // 609 + 240 + 5
    EXPECT_EQ(p.cm_sync_eval_pit, 974 * t);                 // 854 + 120
    EXPECT_EQ(p.smc_scheduled_receive_pit, 1624 * t);       // 1218 + 406
    EXPECT_EQ(p.smc_clock_corr_pit, 1865 * t);              // 1624 + 241
    EXPECT_TRUE(check_sync_params(p).empty());
}

TEST(derive_sync_params, link_rate_sets_the_frame_time_of_cs_offset) {
    // 84 byte times at 1 Gbit/s = 672 ns (instead of 84 ticks = 6.72 us).
    const sync_params p = derive_sync_params(c4_configured(609, 3400, 6), 1'000'000'000);
    EXPECT_EQ(p.cs_offset, (1218 + 246) * t + 672 * ps_per_ns);
}

TEST(derive_sync_params, hardware_delay_and_channels_enter_their_formulas) {
    sync_params c = c4_configured(609, 0, 6);
    c.cm_hardware_delay = 100 * t;
    const sync_params p = derive_sync_params(c, default_sync_link_rate_bps, 2);
    EXPECT_EQ(p.compression_master_delay, 346 * t);             // 80 + 5 + 161 + 100
    EXPECT_EQ(p.smc_scheduled_receive_pit, 1564 * t);           // 1218 + 346
    EXPECT_EQ(p.cm_scheduled_pit, 694 * t);                     // no hw delay before the CP
    EXPECT_EQ(p.ca_round_trip, (1218 + 346 + 100) * t);   // 2 mtd + cmd + hw: the window's centre
    EXPECT_EQ(p.cs_offset, (1218 + 346 + 84) * t);
    EXPECT_EQ(p.cm_ca_enabled_timeout, (2 * (1218 + 1648 + 346) + 80) * t);
}

TEST(derive_sync_params, configured_values_are_kept) {
    sync_params c = c4_configured(609, 3400, 6);
    c.dispatch_delay = 200 * t;
    c.acceptance_window = 150 * t;
    c.cm_restart_timeout = 5 * t;
    c.thresholds.cm_sync_sync = 4;
    const sync_params p = derive_sync_params(c);
    EXPECT_EQ(p.dispatch_delay, 200 * t);
    EXPECT_EQ(p.compression_master_delay, 285 * t);   // 80 + 5 + 200: derived from the configured delay
    EXPECT_EQ(p.acceptance_window, 150 * t);
    EXPECT_EQ(p.cm_sync_eval_pit, 769 * t);           // 694 + 75
    EXPECT_EQ(p.cm_restart_timeout, 5 * t);
    EXPECT_EQ(p.thresholds.cm_sync_sync, 4u);
    EXPECT_EQ(p.thresholds.cm_stable_sync, 6u);
}

TEST(derive_sync_thresholds, defaults_tolerate_f_faulty_sms) {
    // N = 6, f = 0: every "synchronised" threshold 6, tentative and async 1.
    sync_thresholds t0 = derive_sync_thresholds({}, 6, 0);
    EXPECT_EQ(t0.cm_sync_sync, 6u);
    EXPECT_EQ(t0.sm_integrate_to_sync, 6u);
    EXPECT_EQ(t0.sc_stable_sync, 6u);
    EXPECT_EQ(t0.cm_unsync_to_tentative, 1u);
    EXPECT_EQ(t0.cm_sync_async, 1u);
    // N = 6, f = 1: 5 / 2 / 2.
    sync_thresholds t1 = derive_sync_thresholds({}, 6, 1);
    EXPECT_EQ(t1.cm_stable_sync, 5u);
    EXPECT_EQ(t1.sm_tentative_to_sync, 5u);
    EXPECT_EQ(t1.cm_integrate_to_wait, 2u);
    EXPECT_EQ(t1.sm_wait_async, 2u);
    EXPECT_EQ(t1.cm_stable_async, 2u);
    EXPECT_EQ(t1.sc_sync_async, 2u);
    // Degenerate N = 1, f = 1: everything 1, never above N.
    sync_thresholds t2 = derive_sync_thresholds({}, 1, 1);
    EXPECT_EQ(t2.cm_sync_sync, 1u);
    EXPECT_EQ(t2.cm_unsync_to_tentative, 1u);
    EXPECT_EQ(t2.cm_sync_async, 1u);
}

// ---- check_sync_params ----

bool mentions(const std::vector<std::string>& problems, const std::string& word) {
    for (const auto& s : problems)
        if (s.find(word) != std::string::npos) return true;
    return false;
}

sync_params medium() { return derive_sync_params(c4_configured(609, 3400, 6)); }

TEST(check_sync_params, reports_each_kind_of_problem) {
    {
        sync_params p = medium();
        p.int_cycle_duration = 0;
        EXPECT_TRUE(mentions(check_sync_params(p), "int_cycle_duration must be > 0"));
    }
    {
        sync_params c = c4_configured(609, 3400, 6);
        c.precision = 0;
        EXPECT_TRUE(mentions(check_sync_params(derive_sync_params(c)), "precision (P) must be > 0"));
    }
    {
        sync_params p = medium();
        p.faulty_sms = 3;
        EXPECT_TRUE(mentions(check_sync_params(p), "at most 2 faulty SMs"));
    }
    {
        sync_params p = medium();
        p.faulty_sms = 2;   // with the default (p2+p4)/2 rule
        EXPECT_TRUE(mentions(check_sync_params(p), "median_p3"));
    }
    {
        sync_params p = medium();
        p.max_pcf_membership = 33;
        EXPECT_TRUE(mentions(check_sync_params(p), "at most 32 SMs"));
    }
    {
        sync_params p = medium();
        p.thresholds.cm_stable_sync = 7;
        EXPECT_TRUE(mentions(check_sync_params(p), "cm_stable_sync = 7 exceeds max_pcf_membership = 6"));
    }
    {
        sync_params p = medium();
        p.ca_offset = 3000 * t;
        EXPECT_TRUE(mentions(check_sync_params(p), "< cm_ca_enabled_timeout"));
    }
    {
        // A 1500-tick cycle: the SM window 1384..1544 reaches into the next cycle.
        sync_params c = c4_configured(609, 3400, 6);
        c.int_cycle_duration = 1500 * t;
        EXPECT_TRUE(mentions(check_sync_params(derive_sync_params(c)), "smc_scheduled_receive_pit +/- AW/2"));
    }
    {
        sync_params p = medium();
        p.clock_corr_delay = p.acceptance_window;
        EXPECT_TRUE(mentions(check_sync_params(p), "Eq. 20"));
    }
    {
        sync_params p = medium();
        p.thresholds.cm_integrate_to_wait = 6;
        p.thresholds.cm_integrate_to_sync = 5;
        EXPECT_TRUE(mentions(check_sync_params(p), "unreachable"));
    }
    {
        sync_params p;   // nothing configured, nothing derived
        const auto problems = check_sync_params(p);
        EXPECT_TRUE(mentions(problems, "threshold sm_integrate_to_sync is 0"));
        EXPECT_GE(problems.size(), 10u);
    }
}

} // namespace
} // namespace tte
