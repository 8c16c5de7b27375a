// The standard-integrity compression master (as6802.md §4.3, §4.6, §5) driven by hand.
//
// Conventions: all times in ticks `t` of 80 ns; "real" is the test's reference time, the
// CM's local clock starts equal to it and is stepped only by the CM. The SMs are not
// simulated: their PCFs are injected at the real time they become permanent at the CM,
// i.e. dispatch + mtd (609 t). Offsets model SMs whose clocks differ within P = 80 t.
#include <gtest/gtest.h>

#include <iostream>

#include "cm_test_helpers.h"
#include "ttethernet/sync/cm_si_role.h"

namespace tte::test {
namespace {

const std::vector<ps_t> six_offsets = {0, 2 * t, 4 * t, 6 * t, 8 * t, 10 * t};

struct si_bench {
    sync_params p;
    fake_context ctx;
    cm_si_role cm;
    explicit si_bench(const sync_params& configured) : p(derive_sync_params(configured)), cm(p, ctx) {
        EXPECT_TRUE(check_sync_params(p).empty()) << check_sync_params(p).front();
        ctx.attach(cm);
        cm.power_on();
    }
    // IN rounds of a running cluster: cycle k starts at real `start + k*12500 t` on the SMs'
    // clocks and carries integration cycle first_ic + k.
    void in_rounds(ps_t start, std::uint32_t first_ic, std::uint32_t from_k, std::uint32_t to_k,
                   const std::vector<std::uint32_t>& sms, const std::vector<ps_t>& offsets) {
        for (std::uint32_t k = from_k; k <= to_k; ++k)
            inject_round(ctx, pcf_type::integration, start + k * 12500 * t + 609 * t, first_ic + k, sms, offsets);
    }
};

void expect_change(const fake_context::state_change& c, ps_t real, sync_state from, sync_state to,
                   const std::string& reason) {
    EXPECT_EQ(c.real, real) << to_string(from) << " -> " << to_string(to);
    EXPECT_EQ(c.from, from);
    EXPECT_EQ(c.to, to);
    EXPECT_EQ(c.reason, reason);
}

// ---- §4.6 coldstart as the CM sees it ----

TEST(cm_si_role, coldstart) {
    si_bench b(c4_medium());   // 6 SMs, f = 0: sync thresholds 6
    fake_context& ctx = b.ctx;
    // SMs and CM power on at 0; SM 2's listen timeout (12500) sends the first CS, which is
    // permanent at the CM at 12500 + 609 = 13109; SM 4's CS is a little later.
    ctx.inject_at_real(13109 * t, make_pcf(pcf_type::coldstart, 0, 1u << 2));
    ctx.inject_at_real(13200 * t, make_pcf(pcf_type::coldstart, 0, 1u << 4));
    // The relayed CS is permanent at the SMs at 13109 + 609 = 13718; after cs_offset (1548)
    // each sends its CA at 15266 (+ its offset), permanent here at 15266 + 609 = 15875.
    inject_round(ctx, pcf_type::coldstart_ack, 15875 * t, 0, sm_range(0, 5), six_offsets);
    // The SMs see the compressed CA (dispatched at 16126, below) permanent at 16735 - within
    // ca_round_trip +- P of their own CA (15266 + 1544 +- 80 = 16730 +- 80) - wait ca_offset
    // (3400) and start cycle 0 at 20135 (SM clocks 20130 .. 20140). IN of cycle k permanent
    // here at 20739 + k*12500 (+ offset).
    b.in_rounds(20130 * t, 0, 0, 4, sm_range(0, 5), six_offsets);

    ctx.run_until_real(72000 * t);

    ASSERT_EQ(ctx.states.size(), 6u) << ctx.state_log();
    expect_change(ctx.states[0], 0, sync_state::init, sync_state::integrate, "power-on");
    // cm_listen_timeout = 12500
    expect_change(ctx.states[1], 12500 * t, sync_state::integrate, sync_state::unsync, "listen timeout");
    expect_change(ctx.states[2], 13109 * t, sync_state::unsync, sync_state::ca_enabled, "CS permanent");
    // cm_ca_enabled_timeout = 3092: 13109 + 3092 = 16201
    expect_change(ctx.states[3], 16201 * t, sync_state::ca_enabled, sync_state::wait_4_in, "CA enabled timeout");
    // Cycle-0 INs at 20739 + 0..10: six inputs, one window; FT = (p2+p5)/2 = 20739 + (2+8)/2
    // = 20744; CP = FT + OW + calc = 20744 + 85 = 20829 -> SYNC.
    expect_change(ctx.states[4], 20829 * t, sync_state::wait_4_in, sync_state::sync,
                  "compressed IN popcount 6 >= cm_sync_sync 6");
    // Evaluations at cm_sync_eval_pit = CP + 80: counter 0, 1, 2 after cycles 0..2; the 4th
    // (cycle 3) finds counter 3 >= num_stable_cycles: 20829 + 80 + 3*12500 = 58409.
    expect_change(ctx.states[5], 58409 * t, sync_state::sync, sync_state::stable,
                  "stable cycles 3 >= num_stable_cycles 3");

    // Relays and dispatches.
    const auto cs = ctx.sent_of(pcf_type::coldstart);
    ASSERT_EQ(cs.size(), 1u);   // only the first CS
    EXPECT_EQ(cs[0].real, 13109 * t);
    EXPECT_EQ(cs[0].fields.membership_new, 1u << 2);
    EXPECT_EQ(cs[0].fields.transparent_clock, 0u);
    EXPECT_EQ(cs[0].fields.sync_domain, 2);
    EXPECT_EQ(cs[0].fields.sync_priority, 4);
    // CAs at 15875 + 0..10: FT = 15880, compressed CA pit 15965, relayed dispatch_delay (161)
    // later: 16126.
    const auto ca = ctx.sent_of(pcf_type::coldstart_ack);
    ASSERT_EQ(ca.size(), 1u);
    EXPECT_EQ(ca[0].real, 16126 * t);
    EXPECT_EQ(ca[0].fields.membership_new, 0x3Fu);
    EXPECT_EQ(ca[0].fields.integration_cycle, 0u);
    // Compressed INs: CP + 161 = 20990 + k*12500, membership = OR of all six, IC = k.
    const auto ins = ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 5u);
    for (std::uint32_t k = 0; k < 5; ++k) {
        EXPECT_EQ(ins[k].real, (20990 + k * 12500) * t) << "cycle " << k;
        EXPECT_EQ(ins[k].local, (855 + k * 12500) * t) << "cm_clock_corr_pit of cycle " << k;
        EXPECT_EQ(ins[k].fields.integration_cycle, k);
        EXPECT_EQ(ins[k].fields.membership_new, 0x3Fu);
        EXPECT_EQ(ins[k].fields.transparent_clock, 0u);
        EXPECT_EQ(ins[k].fields.type, static_cast<std::uint8_t>(pcf_type::integration));
    }
    // One clock step: at the CP local_clock := cm_scheduled_pit (694) of cycle 0, from 20829.
    ASSERT_EQ(ctx.steps.size(), 1u);
    EXPECT_EQ(ctx.steps[0].real, 20829 * t);
    EXPECT_EQ(ctx.steps[0].delta, (694 - 20829) * t);
    EXPECT_EQ(b.cm.local_sync_membership(), 6u);
    EXPECT_EQ(b.cm.local_integration_cycle(), 4u);   // at real 72000 = local 51865
    EXPECT_EQ(b.cm.stats().restarts, 0u);
}

// ---- timeouts of the coldstart states ----

TEST(cm_si_role, coldstart_without_ins_falls_back_to_unsync) {
    si_bench b(c4_medium());
    b.ctx.inject_at_real(13109 * t, make_pcf(pcf_type::coldstart, 0, 1));
    b.ctx.run_until_real(30000 * t);
    ASSERT_EQ(b.ctx.states.size(), 5u) << b.ctx.state_log();
    expect_change(b.ctx.states[3], 16201 * t, sync_state::ca_enabled, sync_state::wait_4_in, "CA enabled timeout");
    // cm_wait_4_in_timeout = 2*609 + 3400 + 246 + 80 = 4944: 16201 + 4944 = 21145
    expect_change(b.ctx.states[4], 21145 * t, sync_state::wait_4_in, sync_state::unsync, "wait 4 IN timeout");
}

TEST(cm_si_role, integrate_blocks_coldstart_frames) {
    si_bench b(c4_medium());
    b.ctx.inject_at_real(100 * t, make_pcf(pcf_type::coldstart, 0, 1));
    inject_round(b.ctx, pcf_type::coldstart_ack, 200 * t, 0, sm_range(0, 5), six_offsets);
    b.ctx.run_until_real(12000 * t);
    EXPECT_EQ(b.cm.state(), sync_state::integrate);
    EXPECT_TRUE(b.ctx.sent.empty());
    EXPECT_EQ(b.cm.stats().compressions_ca, 0u);
}

TEST(cm_si_role, ignores_foreign_sync_domain_and_priority) {
    si_bench b(c4_medium());
    b.ctx.inject_at_real(13000 * t, make_pcf(pcf_type::coldstart, 0, 1, /*domain*/ 3, 4));
    b.ctx.inject_at_real(13001 * t, make_pcf(pcf_type::coldstart, 0, 1, 2, /*priority*/ 5));
    for (std::uint32_t i = 0; i < 6; ++i)
        b.ctx.inject_at_real(14000 * t, make_pcf(pcf_type::integration, 0, 1u << i, 2, 5));
    b.ctx.run_until_real(16000 * t);
    EXPECT_EQ(b.cm.state(), sync_state::unsync);
    EXPECT_TRUE(b.ctx.sent.empty());
    EXPECT_EQ(b.cm.stats().compressions_in, 0u);
}

TEST(cm_si_role, unsync_joins_a_coldstart_whose_cs_it_missed) {
    // f = 1: cm_sync_sync = 5, so a compressed CA of six SMs (6 > 5) enables CA relaying.
    si_bench b(c4_medium(6, 1));
    // In UNSYNC from 12500. Six CAs at 13000 + 0..10: two windows (max_OW = 2), the second
    // empty; FT = (p2+p5)/2 = 13005; compressed CA pit = FT + 2*80 + 5 = 13170.
    inject_round(b.ctx, pcf_type::coldstart_ack, 13000 * t, 0, sm_range(0, 5), six_offsets);
    b.ctx.run_until_real(13500 * t);
    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    expect_change(b.ctx.states[2], 13170 * t, sync_state::unsync, sync_state::ca_enabled,
                  "compressed CA popcount 6 >= cm_sync_sync + 1 6");
    EXPECT_TRUE(b.ctx.sent.empty());   // UNSYNC does not relay the compressed CA

    // Five CAs are not enough: 5 is not > 5.
    si_bench five(c4_medium(6, 1));
    inject_round(five.ctx, pcf_type::coldstart_ack, 13000 * t, 0, sm_range(0, 4), six_offsets);
    five.ctx.run_until_real(13500 * t);
    EXPECT_EQ(five.cm.state(), sync_state::unsync);
    EXPECT_EQ(five.cm.stats().compressions_ca, 1u);
}

// ---- synchronised operation ----

TEST(cm_si_role, clock_correction_follows_the_sms) {
    si_bench b(c4_medium());
    // A running cluster: cycle k starts at 1000 + k*12500 on the SMs, IC 10 + k. Cycle 0:
    // INs at 1609 + 0..10, FT 1614, CP 1699 -> INTEGRATE -> SYNC; local := IC 10 at 694,
    // i.e. 10*12500 + 694 = 125694: step +123995 (the CM's cycle starts 5 after the SMs').
    b.in_rounds(1000 * t, 10, 0, 1, sm_range(0, 5), six_offsets);
    // From cycle 2 all SMs are 20 later: CP at 26699 + 20 = 26719, local 150714 = cycle 12
    // at 714: deviation +20, in schedule (|20| <= 80).
    std::vector<ps_t> late = six_offsets;
    for (ps_t& o : late) o += 20 * t;
    b.in_rounds(1000 * t, 10, 2, 3, sm_range(0, 5), late);
    b.ctx.run_until_real(40000 * t);

    ASSERT_GE(b.ctx.states.size(), 2u);
    expect_change(b.ctx.states[1], 1699 * t, sync_state::integrate, sync_state::sync,
                  "compressed IN popcount 6 >= cm_integrate_to_sync 6");
    ASSERT_EQ(b.ctx.steps.size(), 2u);
    EXPECT_EQ(b.ctx.steps[0].delta, 123995 * t);
    // At cm_clock_corr_pit of cycle 12 (local 150855 = real 26860): local -= 20.
    EXPECT_EQ(b.ctx.steps[1].real, 26860 * t);
    EXPECT_EQ(b.ctx.steps[1].delta, -20 * t);
    EXPECT_EQ(b.ctx.steps[1].why, "clock correction");
    // The dispatch stays dispatch_delay after the CP in real time across the step:
    // 1699 + 161, 14199 + 161, 26719 + 161, 39219 + 161.
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 4u);
    EXPECT_EQ(ins[0].real, 1860 * t);
    EXPECT_EQ(ins[1].real, 14360 * t);
    EXPECT_EQ(ins[2].real, 26880 * t);
    EXPECT_EQ(ins[3].real, 39380 * t);
    EXPECT_EQ(ins[3].fields.integration_cycle, 13u);
    // Cycle 13: CP at 39219, local 39219 + 123975 = 163194 = 13*12500 + 694: no correction.
    EXPECT_EQ(b.cm.last_clock_corr(), 0);
    EXPECT_EQ(b.cm.stats().clock_corrections, 1u);
}

TEST(cm_si_role, a_better_compressed_pit_replaces_the_pending_one) {
    sync_params c = c4_medium();
    c.thresholds.cm_sync_sync = 4;
    si_bench b(c);
    // Cycle 0 (IC 0) at 609 + 0..10: CP 699 -> SYNC, step 694 - 699 = -5: local = real - 5.
    b.in_rounds(0, 0, 0, 0, sm_range(0, 5), six_offsets);
    // Cycle 1: SMs 0, 1 permanent at 13109 (one instance: n = 2, FT 13109, CP 13194 = local
    // 12500 + 689, deviation -5); SMs 2..5 at 13190, after that instance's window (13189)
    // closed: a second instance, FT 13190, CP 13275 = local 12500 + 770, deviation +76.
    inject_round(b.ctx, pcf_type::integration, 13109 * t, 1, {0, 1}, {0, 0});
    inject_round(b.ctx, pcf_type::integration, 13190 * t, 1, {2, 3, 4, 5}, {0, 0, 0, 0});
    b.ctx.run_until_real(14000 * t);

    // 4 bits beat 2: only the second CP goes out, 13275 + 161 = 13436.
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 2u);
    EXPECT_EQ(ins[0].real, 860 * t);
    EXPECT_EQ(ins[1].real, 13436 * t);
    EXPECT_EQ(ins[1].fields.membership_new, 0x3Cu);
    // Eval (local 12500 + 774 = real 13279): popcount 4 >= 4, no restart.
    EXPECT_EQ(b.cm.state(), sync_state::sync);
    EXPECT_EQ(b.cm.local_sync_membership(), 4u);
    // Correction with the kept CP at local 12500 + 855 (real 13360): local -= 76.
    ASSERT_EQ(b.ctx.steps.size(), 2u);
    EXPECT_EQ(b.ctx.steps[1].real, 13360 * t);
    EXPECT_EQ(b.ctx.steps[1].delta, -76 * t);
}

TEST(cm_si_role, late_sm_integrates_without_a_coldstart) {
    // f = 1: thresholds 5 (sync) / 2 (async); two observation windows: CP = FT + 165, and
    // cm_scheduled_pit = 609 + 160 + 5 = 774, cm_sync_eval_pit = 854, cm_clock_corr_pit = 935.
    si_bench b(c4_medium(6, 1));
    // SMs 0..4 run a cluster whose cycle k starts at 5000 + k*12500 (IC 7 + k); INs
    // permanent at 5609 + k*12500 + {0,2,4,6,8}. FT = (p2+p4)/2 = +4: CP = S + 609 + 4 + 165
    // = S + 778.
    b.in_rounds(5000 * t, 7, 0, 4, sm_range(0, 4), {0, 2 * t, 4 * t, 6 * t, 8 * t});
    // SM 5 joins in cycle 5 (10 later than SM 0): six inputs, FT = (p2+p5)/2 = +5, CP S + 779.
    b.in_rounds(5000 * t, 7, 5, 8, sm_range(0, 5), six_offsets);
    b.ctx.run_until_real(110000 * t);

    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    // Still in INTEGRATE (listen timeout 12500) when the first CP comes at 5778.
    expect_change(b.ctx.states[1], 5778 * t, sync_state::integrate, sync_state::sync,
                  "compressed IN popcount 5 >= cm_integrate_to_sync 5");
    // STABLE at the 4th evaluation: 5778 + 80 + 3*12500 = 43358.
    expect_change(b.ctx.states[2], 43358 * t, sync_state::sync, sync_state::stable,
                  "stable cycles 3 >= num_stable_cycles 3");
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::coldstart).empty());
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::coldstart_ack).empty());
    // local := 7*12500 + 774 = 88274 at 5778: step +82496.
    ASSERT_EQ(b.ctx.steps.size(), 2u);
    EXPECT_EQ(b.ctx.steps[0].delta, 82496 * t);
    // Cycle 5: CP at 68279 = local 150775 = cycle 12 at 775: deviation +1, corrected at
    // cm_clock_corr_pit (local 150935 = real 68439).
    EXPECT_EQ(b.ctx.steps[1].real, 68439 * t);
    EXPECT_EQ(b.ctx.steps[1].delta, -1 * t);
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 9u);
    for (std::uint32_t k = 0; k < 9; ++k) {
        EXPECT_EQ(ins[k].fields.integration_cycle, 7 + k);
        EXPECT_EQ(ins[k].fields.membership_new, k < 5 ? 0x1Fu : 0x3Fu) << "cycle " << k;
    }
    EXPECT_EQ(ins[5].real, 68440 * t);   // 68279 + 161
    EXPECT_EQ(b.cm.local_sync_membership(), 6u);
}

TEST(cm_si_role, silent_sm_within_the_thresholds_causes_no_restart) {
    // f = 1 tolerates one SM: stable threshold 5. Cycle k at 5000 + k*12500, IC 7 + k;
    // SM 3 falls silent from cycle 4 (after STABLE at cycle 3). The remaining five keep FT
    // at +5 ((p2+p4)/2 of 0, 2, 4, 8, 10): no correction either.
    si_bench b(c4_medium(6, 1));
    b.in_rounds(5000 * t, 7, 0, 3, sm_range(0, 5), six_offsets);
    b.in_rounds(5000 * t, 7, 4, 12, {0, 1, 2, 4, 5}, {0, 2 * t, 4 * t, 8 * t, 10 * t});
    // Until cycle 12's evaluation has passed (5000 + 150000 + 859 = 155859), before the
    // missing cycle 13 would be noticed.
    b.ctx.run_until_real(160000 * t);
    EXPECT_EQ(b.cm.state(), sync_state::stable) << b.ctx.state_log();
    EXPECT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    EXPECT_EQ(b.cm.stats().restarts, 0u);
    EXPECT_EQ(b.cm.local_sync_membership(), 5u);
    EXPECT_EQ(b.ctx.sent.back().fields.membership_new, 0x37u);
    EXPECT_EQ(b.ctx.steps.size(), 1u);   // the integration only
}

TEST(cm_si_role, silent_sm_beyond_the_thresholds_restarts) {
    // f = 0: stable threshold 6. Cycle k at 5000 + k*12500; CP at S + 609 + 5 + 85 = S + 699,
    // evaluation at S + 779. SM 3 silent from cycle 4: 5 bits at the evaluation of cycle 4,
    // 5000 + 50000 + 779 = 55779.
    si_bench b(c4_medium());
    b.in_rounds(5000 * t, 7, 0, 3, sm_range(0, 5), six_offsets);
    b.in_rounds(5000 * t, 7, 4, 6, {0, 1, 2, 4, 5}, {0, 2 * t, 4 * t, 8 * t, 10 * t});
    b.ctx.run_until_real(80000 * t);
    ASSERT_EQ(b.ctx.states.size(), 5u) << b.ctx.state_log();
    expect_change(b.ctx.states[3], 55779 * t, sync_state::stable, sync_state::integrate,
                  "sync clique: popcount 5 < cm_stable_sync 6, unstable cycles 0 >= num_unstable_cycles 0");
    // INTEGRATE needs 6 bits too; cm_restart_timeout (12500) later: UNSYNC, where 5 bits are
    // still not enough.
    expect_change(b.ctx.states[4], 68279 * t, sync_state::integrate, sync_state::unsync, "restart timeout");
    EXPECT_EQ(b.cm.stats().restarts, 1u);
    // Cycles 0..3 are dispatched; cycle 4's CP (55704) is still waiting for its dispatch
    // (55865) when the evaluation restarts the CM: the reset drops it. Nothing after.
    EXPECT_EQ(b.ctx.sent_of(pcf_type::integration).size(), 4u);
}

TEST(cm_si_role, unstable_cycles_are_tolerated_up_to_num_unstable_cycles) {
    sync_params c = c4_medium();
    c.num_unstable_cycles = 1;
    si_bench b(c);
    b.in_rounds(5000 * t, 7, 0, 3, sm_range(0, 5), six_offsets);
    b.in_rounds(5000 * t, 7, 4, 6, {0, 1, 2, 4, 5}, {0, 2 * t, 4 * t, 8 * t, 10 * t});
    b.ctx.run_until_real(70000 * t);
    // Cycle 4's evaluation (55779) counts one unstable cycle; cycle 5's (68279) restarts.
    ASSERT_EQ(b.ctx.states.size(), 4u) << b.ctx.state_log();
    expect_change(b.ctx.states[3], 68279 * t, sync_state::stable, sync_state::integrate,
                  "sync clique: popcount 5 < cm_stable_sync 6, unstable cycles 1 >= num_unstable_cycles 1");
}

TEST(cm_si_role, asynchronous_clique_restarts_and_reintegrates) {
    // f = 1 (async threshold 2); clique A = SMs 0..3 is enough for this CM (thresholds 4).
    sync_params c = c4_medium(6, 1);
    c.thresholds.cm_integrate_to_sync = c.thresholds.cm_unsync_to_sync = 4;
    c.thresholds.cm_sync_sync = c.thresholds.cm_stable_sync = 4;
    si_bench b(c);
    // A: cycle k at 5000 + k*12500, IC 7 + k, offsets 0, 2, 4, 6: FT = (p2+p3)/2 = +3,
    // CP = S + 609 + 3 + 165 = S + 777 = local cm_scheduled_pit (774): the CM's cycle
    // starts at S + 3; evaluations at S + 857.
    b.in_rounds(5000 * t, 7, 0, 10, sm_range(0, 3), {0, 2 * t, 4 * t, 6 * t});
    // B runs the same cycle numbers 6000 later: permanent at S + 6609, CP at S + 6774 (one
    // PCF) or S + 6775 (two, FT +1): local 6771..6772 into the cycle, out of schedule.
    // Cycles 4, 5: SM 4 alone; cycles 6, 7: SMs 4 and 5; then B is gone (it restarted).
    for (std::uint32_t k = 4; k <= 7; ++k) {
        const ps_t at = 5000 * t + k * 12500 * t + 6609 * t;
        b.ctx.inject_at_real(at, make_pcf(pcf_type::integration, 7 + k, 1u << 4));
        if (k >= 6) b.ctx.inject_at_real(at + 2 * t, make_pcf(pcf_type::integration, 7 + k, 1u << 5));
    }
    b.ctx.run_until_real(140000 * t);

    ASSERT_EQ(b.ctx.states.size(), 5u) << b.ctx.state_log();
    // STABLE at the 4th evaluation: 42500 + 857 = 43357.
    expect_change(b.ctx.states[2], 43357 * t, sync_state::sync, sync_state::stable,
                  "stable cycles 3 >= num_stable_cycles 3");
    // The async membership read at an evaluation covers the last cycle + AW: it holds SM 4
    // at cycles 5 and 6 (1 < 2, a single SM is tolerated) and SMs 4, 5 of cycle 6 at the
    // evaluation of cycle 7: 5000 + 87500 + 857 = 93357.
    expect_change(b.ctx.states[3], 93357 * t, sync_state::stable, sync_state::integrate,
                  "async clique: popcount 2 >= cm_stable_async 2");
    // B's CP of cycle 7 (99275, 2 bits) is ignored in INTEGRATE; A's of cycle 8
    // (105000 + 777 = 105777) re-integrates - on the same schedule, so without a step.
    expect_change(b.ctx.states[4], 105777 * t, sync_state::integrate, sync_state::sync,
                  "compressed IN popcount 4 >= cm_integrate_to_sync 4");
    EXPECT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.cm.stats().restarts, 1u);
}

TEST(cm_si_role, sync_clique_from_sync_restarts) {
    // Two SMs stop in SYNC (before STABLE): 4 < 6 at the evaluation of cycle 1 (S + 779).
    si_bench b(c4_medium());
    b.in_rounds(5000 * t, 7, 0, 0, sm_range(0, 5), six_offsets);
    b.in_rounds(5000 * t, 7, 1, 1, sm_range(0, 3), {0, 2 * t, 4 * t, 6 * t});
    b.ctx.run_until_real(20000 * t);
    ASSERT_EQ(b.ctx.states.size(), 3u) << b.ctx.state_log();
    expect_change(b.ctx.states[2], 18279 * t, sync_state::sync, sync_state::integrate,
                  "sync clique: popcount 4 < cm_sync_sync 6");
}

// ---- the table ----

TEST(cm_si_role, transition_table_prints_every_row) {
    const std::string md = cm_si_role::transition_table_markdown();
    std::cout << "\nSI CM transitions (as6802.md §4.3):\n" << md << "\n";
    std::size_t lines = 0;
    for (char ch : md) lines += ch == '\n';
    EXPECT_EQ(lines, cm_si_role::transition_count() + 2);   // header, separator, one per row
    // Every transition of as6802.md §4.3 has its row.
    for (const char* row : {
             "| INIT | power-on | – | INTEGRATE |",
             "| INTEGRATE | compressed IN (CP) | popc >= cm_integrate_to_sync | SYNC |",
             "| INTEGRATE | CS permanent | – | (stay) | blocked (not relayed) |",
             "| INTEGRATE | timer expires | – | UNSYNC |",
             "| UNSYNC | CS permanent | – | CA_ENABLED | relay CS to all ports;",
             "| UNSYNC | compressed CA | popc > cm_sync_sync | CA_ENABLED |",
             "| UNSYNC | compressed IN (CP) | popc >= cm_unsync_to_sync | SYNC |",
             "| CA_ENABLED | compressed CA | – | (stay) | dispatch compressed CA after dispatch_delay |",
             "| CA_ENABLED | timer expires | – | WAIT_4_IN |",
             "| WAIT_4_IN | compressed IN (CP) | popc >= cm_sync_sync | SYNC |",
             "| WAIT_4_IN | timer expires | – | UNSYNC |",
             "| SYNC | sync eval | async clique: popc(async) >= cm_sync_async | INTEGRATE |",
             "| SYNC | sync eval | else popc(sync) < cm_sync_sync | INTEGRATE |",
             "| SYNC | sync eval | else counter >= num_stable_cycles and cm_sync_to_stable_enabled | STABLE |",
             "| STABLE | sync eval | async clique: popc(async) >= cm_stable_async | INTEGRATE |",
             "| STABLE | sync eval | else popc(sync) < cm_stable_sync and counter >= num_unstable_cycles | INTEGRATE |",
         })
        EXPECT_NE(md.find(row), std::string::npos) << row;
}

} // namespace
} // namespace tte::test
