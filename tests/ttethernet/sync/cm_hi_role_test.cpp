// The high-integrity compression master (as6802.md §4.4) driven by hand.
//
// CoRE4INET's HighIntegrity_small numbers: 3 SMs, mtd = 261 t, f = 0, so CP = FT + 85,
// cm_scheduled_pit = 346, cm_sync_eval_pit = 426, cm_clock_corr_pit = 507, thresholds 3
// (sync) / 1 (tentative, wait, async). PCFs are injected at the real time they become
// permanent at the CM (dispatch + 261). Times in ticks `t` of 80 ns.
#include <gtest/gtest.h>

#include <iostream>

#include "cm_test_helpers.h"
#include "ttethernet/sync/cm_hi_role.h"

namespace tte::test {
namespace {

struct hi_bench {
    sync_params p;
    fake_context ctx;
    cm_hi_role cm;
    explicit hi_bench(const sync_params& configured = c4_hi_small())
        : p(derive_sync_params(configured)), cm(p, ctx) {
        EXPECT_TRUE(check_sync_params(p).empty()) << check_sync_params(p).front();
        ctx.attach(cm);
        cm.power_on();
    }
    // Cycle k starts at real `start + k*12500` on the SMs' clocks, IC first_ic + k.
    void in_rounds(ps_t start, std::uint32_t first_ic, std::uint32_t from_k, std::uint32_t to_k,
                   const std::vector<std::uint32_t>& sms, const std::vector<ps_t>& offsets) {
        for (std::uint32_t k = from_k; k <= to_k; ++k)
            inject_round(ctx, pcf_type::integration, start + k * 12500 * t + 261 * t, first_ic + k, sms, offsets);
    }
};

const std::vector<ps_t> three_offsets = {0, 2 * t, 4 * t};

void expect_change(const fake_context::state_change& c, ps_t real, sync_state from, sync_state to,
                   const std::string& reason) {
    EXPECT_EQ(c.real, real) << to_string(from) << " -> " << to_string(to);
    EXPECT_EQ(c.from, from);
    EXPECT_EQ(c.to, to);
    EXPECT_EQ(c.reason, reason);
}

TEST(cm_hi_role, startup_relays_cs_and_ca_then_synchronises) {
    hi_bench b;
    fake_context& ctx = b.ctx;
    // UNSYNC from 12500 (listen timeout). Two SMs' CSs and three CAs: each relayed at once,
    // regenerated with TC 0.
    ctx.inject_at_real(12761 * t, make_pcf(pcf_type::coldstart, 0, 1u << 0));
    ctx.inject_at_real(12770 * t, make_pcf(pcf_type::coldstart, 0, 1u << 1));
    inject_round(ctx, pcf_type::coldstart_ack, 14000 * t, 0, sm_range(0, 2), {0, 1 * t, 2 * t});
    // Cycle 0 starts at 16000 on the SMs: INs permanent at 16261 + 0, 2, 4; FT = p2 = 16263,
    // CP = 16348 -> SYNC. local := 346 there: the CM's cycles start at 16002.
    b.in_rounds(16000 * t, 0, 0, 4, sm_range(0, 2), three_offsets);
    // In SYNC/STABLE CS and CA are not relayed.
    ctx.inject_at_real(30000 * t, make_pcf(pcf_type::coldstart_ack, 0, 1u << 2));
    ctx.inject_at_real(40000 * t, make_pcf(pcf_type::coldstart, 0, 1u << 2));
    ctx.run_until_real(70000 * t);

    ASSERT_EQ(ctx.states.size(), 4u) << ctx.state_log();
    expect_change(ctx.states[1], 12500 * t, sync_state::integrate, sync_state::unsync, "listen timeout");
    expect_change(ctx.states[2], 16348 * t, sync_state::unsync, sync_state::sync,
                  "compressed IN popcount 3 >= cm_unsync_to_sync 3");
    // Evaluations at local 426 = real S + 428; the 4th (cycle 3): 16000 + 37500 + 428.
    expect_change(ctx.states[3], 53928 * t, sync_state::sync, sync_state::stable,
                  "stable cycles 3 >= num_stable_cycles 3");

    const auto cs = ctx.sent_of(pcf_type::coldstart);
    ASSERT_EQ(cs.size(), 2u);
    EXPECT_EQ(cs[0].real, 12761 * t);
    EXPECT_EQ(cs[1].fields.membership_new, 1u << 1);
    const auto ca = ctx.sent_of(pcf_type::coldstart_ack);
    ASSERT_EQ(ca.size(), 3u);   // relayed one by one, not compressed
    for (std::uint32_t i = 0; i < 3; ++i) {
        EXPECT_EQ(ca[i].real, (14000 + i) * t);
        EXPECT_EQ(ca[i].fields.membership_new, 1u << i);
        EXPECT_EQ(ca[i].fields.transparent_clock, 0u);
        EXPECT_EQ(ca[i].fields.sync_domain, 2);
        EXPECT_EQ(ca[i].fields.sync_priority, 4);
    }
    // Compressed INs dispatch_delay after each CP: 16348 + 161 + k*12500.
    const auto ins = ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 5u);
    for (std::uint32_t k = 0; k < 5; ++k) {
        EXPECT_EQ(ins[k].real, (16509 + k * 12500) * t);
        EXPECT_EQ(ins[k].fields.membership_new, 0x7u);
        EXPECT_EQ(ins[k].fields.integration_cycle, k);
    }
    EXPECT_EQ(b.cm.stats().compressions_ca, 0u);
}

TEST(cm_hi_role, unsync_to_tentative_then_sync_when_the_third_sm_comes) {
    hi_bench b;
    // SMs 0, 1 from cycle 0 (S = 16000): FT = (p1+p2)/2 = S + 262, CP = S + 347: 2 bits ->
    // TENTATIVE_SYNC; local := 346, so the CM's cycles start at S + 1.
    b.in_rounds(16000 * t, 0, 0, 1, {0, 1}, {0, 2 * t});
    // SM 2 joins in cycle 2: FT = p2 = S + 263, CP = S + 348 = local 347: deviation +1.
    b.in_rounds(16000 * t, 0, 2, 3, sm_range(0, 2), three_offsets);
    b.ctx.run_until_real(45000 * t);

    ASSERT_EQ(b.ctx.states.size(), 4u) << b.ctx.state_log();
    expect_change(b.ctx.states[2], 16347 * t, sync_state::unsync, sync_state::tentative_sync,
                  "compressed IN popcount 2 >= cm_unsync_to_tentative 1");
    // Cycles 0 and 1: 1 <= 2 < 3, stay. Cycle 2's evaluation (local 25426 = real 41427): 3 bits.
    expect_change(b.ctx.states[3], 41427 * t, sync_state::tentative_sync, sync_state::sync,
                  "sync eval: popcount 3 >= cm_tentative_to_sync 3");
    // TENTATIVE_SYNC corrects the clock too: cycle 2 at cm_clock_corr_pit (real 41508).
    ASSERT_EQ(b.ctx.steps.size(), 2u);
    EXPECT_EQ(b.ctx.steps[1].real, 41508 * t);
    EXPECT_EQ(b.ctx.steps[1].delta, -1 * t);
    EXPECT_EQ(b.ctx.sent_of(pcf_type::integration).size(), 3u);   // cycles 0..2, every one dispatched
}

TEST(cm_hi_role, integrate_waits_for_a_confirming_cycle) {
    hi_bench b;
    // A running two-SM cluster, cycle k at 1000 + k*12500, IC 5 + k; CP = S + 347.
    // Cycle 0 (CP 1347, 2 < 3 bits): WAIT_4_CYCLE_START; local := 5*12500 + 346 = 62846,
    // step +61499; timer := 12500 + AW/2 = 12580 -> local 75426 = real 13927.
    b.in_rounds(1000 * t, 5, 0, 2, {0, 1}, {0, 2 * t});
    b.ctx.run_until_real(30000 * t);

    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    expect_change(b.ctx.states[1], 1347 * t, sync_state::integrate, sync_state::wait_4_cycle_start,
                  "compressed IN popcount 2 >= cm_integrate_to_wait 1");
    // Cycle 1's CP (13847 = local 75346 = cycle 6 at 346) confirms, without a step; the
    // timeout then starts scheduled operation.
    expect_change(b.ctx.states[2], 13927 * t, sync_state::wait_4_cycle_start, sync_state::tentative_sync,
                  "cycle start timeout: sync membership popcount 2 >= 1");
    EXPECT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.ctx.steps[0].delta, 61499 * t);
    // Every CP is dispatched, the waiting ones included: 1508, 14008, 26508.
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 3u);
    EXPECT_EQ(ins[0].real, 1508 * t);
    EXPECT_EQ(ins[1].real, 14008 * t);
    EXPECT_EQ(ins[2].real, 26508 * t);
    EXPECT_EQ(ins[2].fields.integration_cycle, 7u);
}

TEST(cm_hi_role, unconfirmed_wait_falls_back_to_unsync) {
    hi_bench b;
    b.in_rounds(1000 * t, 5, 0, 0, {0, 1}, {0, 2 * t});   // one CP only
    b.ctx.run_until_real(20000 * t);
    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    expect_change(b.ctx.states[2], 13927 * t, sync_state::wait_4_cycle_start, sync_state::unsync,
                  "cycle start timeout: sync membership popcount 0 < 1");
}

TEST(cm_hi_role, sync_with_too_few_bits_falls_back_to_tentative_keeping_the_schedule) {
    hi_bench b;
    // Three SMs, cycle k at 1000 + k*12500, IC k: CP 1348 -> SYNC (local 346: CM cycles
    // start at 1002). Cycle 1: only SMs 0, 1: CP at S + 347 = local 345, deviation -1.
    b.in_rounds(1000 * t, 0, 0, 0, sm_range(0, 2), three_offsets);
    b.in_rounds(1000 * t, 0, 1, 1, {0, 1}, {0, 2 * t});
    b.in_rounds(1000 * t, 0, 2, 2, sm_range(0, 2), three_offsets);
    b.ctx.run_until_real(27000 * t);

    ASSERT_EQ(b.ctx.states.size(), 4u) << b.ctx.state_log();
    expect_change(b.ctx.states[1], 1348 * t, sync_state::integrate, sync_state::sync,
                  "compressed IN popcount 3 >= cm_integrate_to_sync 3");
    // Cycle 1's evaluation (local 12926 = real 13928): 2 < 3.
    expect_change(b.ctx.states[2], 13928 * t, sync_state::sync, sync_state::tentative_sync,
                  "sync clique: popcount 2 < cm_sync_sync 3");
    // No reset: cycle 1's CP is still dispatched (13847 + 161) and corrects the clock at
    // local 13007 (real 14009): local += 1. Cycle 2: CP at 26348 = local 25347 (+1); its
    // evaluation (local 25426 = real 26427) finds 3 bits again.
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 3u);
    EXPECT_EQ(ins[1].real, 14008 * t);
    ASSERT_EQ(b.ctx.steps.size(), 3u);
    EXPECT_EQ(b.ctx.steps[1].real, 14009 * t);
    EXPECT_EQ(b.ctx.steps[1].delta, 1 * t);
    EXPECT_EQ(b.ctx.steps[2].real, 26508 * t);   // cycle 2: local 25507, back by the +1
    EXPECT_EQ(b.ctx.steps[2].delta, -1 * t);
    expect_change(b.ctx.states[3], 26427 * t, sync_state::tentative_sync, sync_state::sync,
                  "sync eval: popcount 3 >= cm_tentative_to_sync 3");
    EXPECT_EQ(b.cm.stats().restarts, 0u);
}

TEST(cm_hi_role, out_of_schedule_in_is_an_async_clique_when_nothing_is_tolerated) {
    hi_bench b;   // f = 0: async threshold 1
    b.in_rounds(1000 * t, 0, 0, 2, sm_range(0, 2), three_offsets);
    // A stray IN of SM 2 with a cycle number nobody is in: its CP is out of schedule.
    b.ctx.inject_at_real(5000 * t, make_pcf(pcf_type::integration, 99, 1u << 2));
    b.ctx.run_until_real(20000 * t);
    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    // Read at cycle 1's evaluation (13928).
    expect_change(b.ctx.states[2], 13928 * t, sync_state::sync, sync_state::integrate,
                  "async clique: popcount 1 >= cm_sync_async 1");
    EXPECT_EQ(b.cm.stats().restarts, 1u);
}

TEST(cm_hi_role, transition_table_prints_every_row) {
    const std::string md = cm_hi_role::transition_table_markdown();
    std::cout << "\nHI CM transitions (as6802.md §4.4):\n" << md << "\n";
    std::size_t lines = 0;
    for (char ch : md) lines += ch == '\n';
    EXPECT_EQ(lines, cm_hi_role::transition_count() + 2);
    for (const char* row : {
             "| INTEGRATE | compressed IN (CP) | popc >= cm_integrate_to_sync | SYNC |",
             "| INTEGRATE | compressed IN (CP) | else popc >= cm_integrate_to_wait | WAIT_4_CYCLE_START |",
             "| INTEGRATE | timer expires | – | UNSYNC |",
             "| UNSYNC | compressed IN (CP) | popc >= cm_unsync_to_sync | SYNC |",
             "| UNSYNC | compressed IN (CP) | else popc >= cm_unsync_to_tentative | TENTATIVE_SYNC |",
             "| WAIT_4_CYCLE_START | compressed IN (CP) | in schedule, later cycle, popc >= cm_wait_sync | (stay) |",
             "| WAIT_4_CYCLE_START | timer expires | sync membership = 0 | UNSYNC |",
             "| WAIT_4_CYCLE_START | timer expires | else (sync membership > 0) | TENTATIVE_SYNC |",
             "| TENTATIVE_SYNC | sync eval | async clique: popc(async) >= cm_tentative_sync_async | UNSYNC |",
             "| TENTATIVE_SYNC | sync eval | else popc(sync) < cm_tentative_sync_sync | UNSYNC |",
             "| TENTATIVE_SYNC | sync eval | else popc(sync) >= cm_tentative_to_sync | SYNC |",
             "| SYNC | sync eval | async clique: popc(async) >= cm_sync_async | INTEGRATE |",
             "| SYNC | sync eval | else popc(sync) < cm_sync_sync | TENTATIVE_SYNC |",
             "| SYNC | sync eval | else counter >= num_stable_cycles and cm_sync_to_stable_enabled | STABLE |",
             "| STABLE | sync eval | async clique: popc(async) >= cm_stable_async | INTEGRATE |",
             "| UNSYNC | CS permanent | – | (stay) | relay CS (TC 0) |",
         })
        EXPECT_NE(md.find(row), std::string::npos) << row;
}

} // namespace
} // namespace tte::test
