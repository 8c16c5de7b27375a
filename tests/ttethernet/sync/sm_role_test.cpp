// The synchronisation master (as6802.md §4.2, §5) driven by hand through fake_context:
// the compression master is not simulated, its PCFs are injected at the times it would
// make them permanent. Parameters and the timing chain: smc_test_params.h. "real" is the
// fake's reference time, "local" the SM's clock (local = real + offset, moved only by
// the SM's clock steps).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>
#include <stdexcept>

#include "tests/ttethernet/sync/fake_context.h"
#include "tests/ttethernet/sync/same_history.h"
#include "tests/ttethernet/sync/smc_test_params.h"
#include "ttethernet/sync/sm_role.h"

namespace tte {
namespace {

using namespace tte::test;
constexpr ps_t ns = ps_per_ns;
constexpr std::uint32_t all6 = 0b111111;

struct sm_bench {
    sync_params p;
    fake_context ctx;
    sm_role sm;
    explicit sm_bench(sync_params params = smc_test_params(), std::uint32_t own_bit = 0, ps_t local_at_zero = 0,
                      async_events arming = async_events::lazy_rotation)
        : p(params), ctx(local_at_zero), sm(p, ctx, own_bit, arming) {
        ctx.attach(sm);
    }
};

pcf_fields in_pcf(std::uint32_t cycle, std::uint32_t membership) {
    return make_pcf(pcf_type::integration, cycle, membership);
}

void expect_change(const fake_context& ctx, std::size_t i, sync_state from, sync_state to, ps_t real,
                   const std::string& reason) {
    ASSERT_LT(i, ctx.states.size()) << ctx.state_log();
    EXPECT_EQ(ctx.states[i].from, from) << ctx.state_log();
    EXPECT_EQ(ctx.states[i].to, to) << ctx.state_log();
    EXPECT_EQ(ctx.states[i].real, real) << ctx.state_log();
    EXPECT_EQ(ctx.states[i].reason, reason);
}

// Integration without coldstart, used by most tests: power-on at real 0 (local 0), and a
// compressed IN of cycle 0 with `membership` permanent at real 500 us. The SM sets
// local := 117.12 us there (step 117.12 - 500 = -382.88 us), so local = real - 382.88 us
// and cycle k starts at real 382.88 us + k ms.
constexpr ps_t cycle0_real = 500 * us - sched_pit;   // 382.88 us
constexpr ps_t cycle_real(int k) { return cycle0_real + k * ms; }

void integrate(sm_bench& b, std::uint32_t membership = all6) {
    b.sm.power_on();
    b.ctx.inject_at_real(500 * us, in_pcf(0, membership));
    b.ctx.run_until_real(500 * us);
    ASSERT_EQ(b.sm.state(), sync_state::sync) << b.ctx.state_log();
}

// The CM's compressed IN of cycles first..last, on time (local k ms + 117.12 us) + `late`.
void feed(sm_bench& b, int first, int last, std::uint32_t membership = all6, ps_t late = 0, std::uint16_t port = 0) {
    for (int k = first; k <= last; ++k)
        b.ctx.inject_at_local(k * ms + sched_pit + late, in_pcf(static_cast<std::uint32_t>(k % 4), membership), port);
}

// ---- coldstart ----

// listen timeout -> UNSYNC sends CS -> relayed CS permanent -> FLOOD -> CA after cs_offset
// -> compressed CA in the window -> WAIT_4_CYCLE_START_CS -> TENTATIVE_SYNC after ca_offset
// -> IN every cycle -> SYNC -> STABLE after num_stable_cycles.
TEST(sm_role, si_coldstart_from_the_sm_view) {
    sm_bench b;
    b.sm.power_on();
    // real 1 ms: listen timeout. Reset steps local 1 ms -> 0 (step -1 ms); CS at local 0.
    // The CM relays the CS when it becomes permanent there (1 ms + mtd); the relay becomes
    // permanent here mtd later: 1 ms + 2 x 48.72 us = 1097.44 us.
    b.ctx.inject_at_real(1097440 * ns, make_pcf(pcf_type::coldstart, 0, 0b000001));
    // FLOOD resets local to 0 at 1097.44 us; cs_offset 123.84 us later (1221.28 us) the CA.
    // The compressed CA comes back 120 us after it (window 117.12 .. 129.92 us): 1341.28 us.
    b.ctx.inject_at_real(1341280 * ns, make_pcf(pcf_type::coldstart_ack, 0, all6));
    // WAIT_4_CYCLE_START_CS resets local to 0 at 1341.28 us; ca_offset 272 us later
    // (1613.28 us) cycle 0 starts: local := 0, so cycle k starts at real 1613.28 us + k ms.
    const ps_t start = 1613280 * ns;
    b.ctx.run_until_real(start);
    feed(b, 0, 4);   // local times: only valid once the SM has set its clock
    b.ctx.run_until_real(start + 4 * ms + 500 * us);

    ASSERT_EQ(b.ctx.states.size(), 7u) << b.ctx.state_log();
    expect_change(b.ctx, 0, sync_state::init, sync_state::integrate, 0, "power-on");
    expect_change(b.ctx, 1, sync_state::integrate, sync_state::unsync, 1 * ms, "listen timeout");
    expect_change(b.ctx, 2, sync_state::unsync, sync_state::flood, 1097440 * ns, "CS permanent");
    expect_change(b.ctx, 3, sync_state::flood, sync_state::wait_4_cycle_start_cs, 1341280 * ns,
                  "CA round trip - ca_round_trip = -3.52 us, within +-ca_acceptance_window/2 6.4 us");
    expect_change(b.ctx, 4, sync_state::wait_4_cycle_start_cs, sync_state::tentative_sync, start, "ca_offset");
    // First sync eval at local 123.52 us: the compressed IN of cycle 0 carried 6 bits.
    expect_change(b.ctx, 5, sync_state::tentative_sync, sync_state::sync, start + sync_eval_pit,
                  "sync eval: popcount 6 >= sm_tentative_to_sync 4");
    // SYNC counts cycles 1, 2, 3 (counter 1..3); at cycle 4's eval 3 >= num_stable_cycles.
    expect_change(b.ctx, 6, sync_state::sync, sync_state::stable, start + 4 * ms + sync_eval_pit,
                  "sync eval: stable cycles 3 >= num_stable_cycles 3");

    // Dispatched: CS at 1 ms, CA at 1221.28 us, then IN at each cycle start, IC = cycle.
    ASSERT_EQ(b.ctx.sent.size(), 7u);
    const auto& cs = b.ctx.sent[0];
    EXPECT_EQ(cs.real, 1 * ms);
    EXPECT_EQ(cs.fields.type, static_cast<std::uint8_t>(pcf_type::coldstart));
    EXPECT_EQ(cs.fields.integration_cycle, 0u);
    EXPECT_EQ(cs.fields.membership_new, 0b1u);
    EXPECT_EQ(cs.fields.transparent_clock, 0u);
    EXPECT_EQ(cs.fields.sync_domain, 2);
    EXPECT_EQ(cs.fields.sync_priority, 4);
    const auto& ca = b.ctx.sent[1];
    EXPECT_EQ(ca.real, 1221280 * ns);
    EXPECT_EQ(ca.local % (4 * ms), 0);
    EXPECT_EQ(ca.fields.type, static_cast<std::uint8_t>(pcf_type::coldstart_ack));
    EXPECT_EQ(ca.fields.integration_cycle, 0u);   // not CoRE4INET's 64
    EXPECT_EQ(ca.fields.membership_new, 0b1u);
    for (int k = 0; k <= 4; ++k) {
        const auto& in = b.ctx.sent[2 + static_cast<std::size_t>(k)];
        EXPECT_EQ(in.real, start + k * ms) << "cycle " << k;
        EXPECT_EQ(in.fields.type, static_cast<std::uint8_t>(pcf_type::integration));
        EXPECT_EQ(in.fields.integration_cycle, static_cast<std::uint32_t>(k % 4));
        EXPECT_EQ(in.fields.membership_new, 0b1u);
    }
    EXPECT_EQ(b.sm.local_sync_membership(), 6u);
    EXPECT_EQ(b.sm.stats().restarts, 0u);
}

// The same startup closed-loop: an ideal CM echoes each PCF as if six SMs had sent it at the
// same instant. CS: relayed when permanent at the CM, permanent here 2 mtd = 97.44 us after
// dispatch. CA and IN: compressed, permanent here 2 mtd + cmd = 117.12 us after dispatch,
// for the CA exactly the early edge of the window (ca_round_trip - ca_acceptance_window/2).
TEST(sm_role, lone_sm_with_an_echoing_cm_starts_up_by_itself_and_stays_stable) {
    sm_bench b;
    b.ctx.on_dispatch = [&](const fake_context::dispatched& d) {
        const bool cs = d.fields.type == static_cast<std::uint8_t>(pcf_type::coldstart);
        pcf_fields echo = d.fields;
        if (!cs) echo.membership_new = all6;
        b.ctx.inject_at_real(d.real + (cs ? 97440 * ns : sched_pit), echo);
    };
    b.sm.power_on();
    b.ctx.run_until_real(100 * ms);
    // CS 1 ms, FLOOD 1097.44 us, CA 1221.28 us, back at 1338.40 us; cycle 0 starts ca_offset
    // later, 1610.40 us; SYNC at its eval (+123.52 us), STABLE four evals later.
    const ps_t start = 1610400 * ns;
    ASSERT_EQ(b.ctx.states.size(), 7u) << b.ctx.state_log();
    expect_change(b.ctx, 3, sync_state::flood, sync_state::wait_4_cycle_start_cs, 1338400 * ns,
                  "CA round trip - ca_round_trip = -6.4 us, within +-ca_acceptance_window/2 6.4 us");
    expect_change(b.ctx, 5, sync_state::tentative_sync, sync_state::sync, start + sync_eval_pit,
                  "sync eval: popcount 6 >= sm_tentative_to_sync 4");
    expect_change(b.ctx, 6, sync_state::sync, sync_state::stable, start + 4 * ms + sync_eval_pit,
                  "sync eval: stable cycles 3 >= num_stable_cycles 3");
    // One IN per cycle from 1610.40 us to 99.61040 ms, no restart, every correction zero.
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 99u);
    EXPECT_EQ(ins.back().real, start + 98 * ms);
    EXPECT_EQ(ins.back().fields.integration_cycle, 98u % 4);
    EXPECT_EQ(b.sm.stats().restarts, 0u);
    // Cycle 98's corr pit is at 99.6104 + 0.13 = 99.7404 ms: corrections of cycles 0 .. 98.
    EXPECT_EQ(b.sm.stats().clock_corrections, 99u);
    for (const auto& st : b.ctx.steps) {
        if (st.why == "clock correction") {
            EXPECT_EQ(st.delta, 0);
        }
    }
}

// Reach FLOOD with the own CA sent at real 1221.28 us (local 0), as in the coldstart test.
constexpr ps_t ca_sent_real = 1221280 * ns;
void flood_with_ca_sent(sm_bench& b) {
    b.sm.power_on();
    b.ctx.inject_at_real(1097440 * ns, make_pcf(pcf_type::coldstart, 0, 0b000001));
    b.ctx.run_until_real(ca_sent_real);
    ASSERT_EQ(b.sm.state(), sync_state::flood);
    ASSERT_EQ(b.sm.stats().ca_sent, 1u);
}

TEST(sm_role, ca_before_the_acceptance_window_is_ignored_and_the_sm_returns_to_unsync) {
    sm_bench b;
    flood_with_ca_sent(b);
    // 100 us after the own CA: the window opens only at 117.12 us.
    b.ctx.inject_at_real(ca_sent_real + 100 * us, make_pcf(pcf_type::coldstart_ack, 0, all6));
    b.ctx.run_until_real(ca_sent_real + 200 * us);
    // The window closes at 123.52 + 6.4 = 129.92 us (the timer fires 1 ps after it).
    ASSERT_EQ(b.ctx.states.size(), 4u) << b.ctx.state_log();
    expect_change(b.ctx, 3, sync_state::flood, sync_state::unsync, ca_sent_real + 129920 * ns + 1,
                  "CA acceptance window closed");
    // UNSYNC sends CS again on entry.
    const auto cs = b.ctx.sent_of(pcf_type::coldstart);
    ASSERT_EQ(cs.size(), 2u);
    EXPECT_EQ(cs[1].real, ca_sent_real + 129920 * ns + 1);
}

TEST(sm_role, ca_acceptance_window_is_inclusive_at_both_ends) {
    for (const ps_t round_trip : {117120 * ns, 129920 * ns}) {   // ca_round_trip -+ ca_acceptance_window/2
        sm_bench b;
        flood_with_ca_sent(b);
        b.ctx.inject_at_real(ca_sent_real + round_trip, make_pcf(pcf_type::coldstart_ack, 0, all6));
        b.ctx.run_until_real(ca_sent_real + round_trip);
        EXPECT_EQ(b.sm.state(), sync_state::wait_4_cycle_start_cs) << format_us(round_trip);
    }
    sm_bench b;
    flood_with_ca_sent(b);
    b.ctx.inject_at_real(ca_sent_real + 117120 * ns - 1, make_pcf(pcf_type::coldstart_ack, 0, all6));
    b.ctx.run_until_real(ca_sent_real + 117120 * ns);
    EXPECT_EQ(b.sm.state(), sync_state::flood);
}

TEST(sm_role, a_newer_cs_in_flood_realigns_and_unsync_repeats_cs_every_coldstart_timeout) {
    sm_bench b;
    b.sm.power_on();
    // UNSYNC from 1 ms: CS at 1, 2, 3 ms (coldstart timeout 1 ms each).
    b.ctx.run_until_real(3 * ms);
    EXPECT_EQ(b.sm.state(), sync_state::unsync);
    const auto cs = b.ctx.sent_of(pcf_type::coldstart);
    ASSERT_EQ(cs.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(cs[static_cast<std::size_t>(i)].real, (i + 1) * ms);
    // Someone's CS at 3.05 ms -> FLOOD; another at 3.1 ms re-aligns: the CA goes out
    // cs_offset after the newest, 3.1 ms + 123.84 us.
    b.ctx.inject_at_real(3050 * us, make_pcf(pcf_type::coldstart, 0, 0b000100));
    b.ctx.inject_at_real(3100 * us, make_pcf(pcf_type::coldstart, 0, 0b001000));
    b.ctx.run_until_real(3300 * us);
    const auto ca = b.ctx.sent_of(pcf_type::coldstart_ack);
    ASSERT_EQ(ca.size(), 1u);
    EXPECT_EQ(ca[0].real, 3100 * us + 123840 * ns);
}

TEST(sm_role, high_integrity_sm_ignores_its_own_cs) {
    sync_params p = smc_test_params();
    p.mode = integrity::high;
    sm_bench b(p, 2);   // own bit 2
    b.sm.power_on();
    b.ctx.inject_at_real(1097440 * ns, make_pcf(pcf_type::coldstart, 0, 0b000100));   // own CS relayed
    b.ctx.run_until_real(1100 * us);
    EXPECT_EQ(b.sm.state(), sync_state::unsync);
    b.ctx.inject_at_real(1200 * us, make_pcf(pcf_type::coldstart, 0, 0b000001));   // SM 0's CS
    b.ctx.run_until_real(1200 * us);
    EXPECT_EQ(b.sm.state(), sync_state::flood);
}

// ---- integration ----

TEST(sm_role, late_sm_integrates_from_a_compressed_in_without_coldstart) {
    // The SM's clock reads 123.456789 us at real 0 (any value will do).
    const ps_t local0 = 123456789;
    sm_bench b(smc_test_params(), 5, local0);
    b.sm.power_on();
    // The running cluster's compressed IN of cycle 2 becomes permanent at real 300 us,
    // local 423.456789 us. Adopting it means local := 2 ms + 117.12 us (cycle 2), a step of
    // 2117.12 - 423.456789 = +1693.663211 us.
    b.ctx.inject_at_real(300 * us, in_pcf(2, all6));
    b.ctx.run_until_real(300 * us);
    expect_change(b.ctx, 1, sync_state::integrate, sync_state::sync, 300 * us,
                  "IN popcount 6 >= sm_integrate_to_sync 4");
    ASSERT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.ctx.steps[0].delta, 1693663211);
    EXPECT_EQ(b.ctx.steps[0].why, "integrate");
    EXPECT_EQ(b.ctx.local_now(), 2 * ms + sched_pit);
    EXPECT_EQ(b.sm.local_integration_cycle(), 2u);
    EXPECT_FALSE(b.ctx.timer_pending(state_timer_id));   // the listen timeout is gone

    // Cycle 3 starts at local 3 ms = real 300 + 882.88 = 1182.88 us; cycle 0 (wrap of the
    // 4-cycle cluster) at 2182.88 us.
    feed(b, 3, 4);
    b.ctx.run_until_real(2500 * us);
    EXPECT_EQ(b.sm.state(), sync_state::sync) << b.ctx.state_log();
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::coldstart).empty());
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 2u);
    EXPECT_EQ(ins[0].real, 1182880 * ns);
    EXPECT_EQ(ins[0].fields.integration_cycle, 3u);
    EXPECT_EQ(ins[0].fields.membership_new, 1u << 5);
    EXPECT_EQ(ins[1].real, 2182880 * ns);
    EXPECT_EQ(ins[1].fields.integration_cycle, 0u);
}

TEST(sm_role, integrate_on_few_bits_waits_one_cycle_then_goes_tentative_and_still_corrects) {
    sm_bench b;
    b.sm.power_on();
    // 2 bits: >= sm_integrate_to_wait 2, < sm_integrate_to_sync 4. Adopted as in integrate():
    // cycle 1 starts at real 1382.88 us; the timer (1 ms + AW/2) expires at local 1123.52 us
    // = cycle 1's sync eval pit, real 1506.40 us.
    b.ctx.inject_at_real(500 * us, in_pcf(0, 0b000011));
    b.ctx.run_until_real(500 * us);
    expect_change(b.ctx, 1, sync_state::integrate, sync_state::wait_4_cycle_start, 500 * us,
                  "IN popcount 2 >= sm_integrate_to_wait 2");
    // Cycle 1's IN, 3 bits, 0.8 us late.
    feed(b, 1, 1, 0b000111, 800 * ns);
    b.ctx.run_until_real(cycle_real(1) + corr_pit);
    expect_change(b.ctx, 2, sync_state::wait_4_cycle_start, sync_state::tentative_sync,
                  cycle_real(1) + sync_eval_pit, "cycle start timeout");
    EXPECT_EQ(b.sm.local_sync_membership(), 3u);
    // The round is still corrected at cycle 1's corr pit (local 1.13 ms): local -= 0.8 us.
    ASSERT_FALSE(b.ctx.steps.empty());
    EXPECT_EQ(b.ctx.steps.back().delta, -800 * ns);
    EXPECT_EQ(b.ctx.steps.back().real, cycle_real(1) + corr_pit);
    // ... so cycle 2 starts 0.8 us later in real time, and the SM sends its IN there.
    b.ctx.run_until_real(cycle_real(2) + 1 * us);
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 1u);
    EXPECT_EQ(ins[0].real, cycle_real(2) + 800 * ns);
    EXPECT_EQ(ins[0].fields.integration_cycle, 2u);
}

TEST(sm_role, wait_4_cycle_start_without_confirmation_restarts_to_unsync) {
    sm_bench b;
    b.sm.power_on();
    b.ctx.inject_at_real(500 * us, in_pcf(0, 0b000011));
    b.ctx.run_until_real(cycle_real(1) + sync_eval_pit);
    // No in-schedule IN in cycle 1: sync membership 0 -> UNSYNC (CoRE4INET had this inverted).
    expect_change(b.ctx, 2, sync_state::wait_4_cycle_start, sync_state::unsync, cycle_real(1) + sync_eval_pit,
                  "cycle start timeout: in-schedule popcount 0 < 1");
    EXPECT_EQ(b.sm.stats().restarts, 1u);
    ASSERT_EQ(b.ctx.sent_of(pcf_type::coldstart).size(), 1u);
    // timer := sm_restart_timeout_sync (1 ms) after the reset to local 0.
    EXPECT_EQ(b.ctx.timer_at(state_timer_id), 1 * ms);
}

TEST(sm_role, wait_4_cycle_start_readopts_an_out_of_schedule_in_with_enough_bits) {
    sm_bench b;
    b.sm.power_on();
    b.ctx.inject_at_real(500 * us, in_pcf(0, 0b000011));
    // At real 800 us (local 417.12 us, outside the window) another 2-bit IN of cycle 0:
    // local := 117.12 us again (step -300 us); the timer restarts: real 800 + 1006.40 us.
    b.ctx.inject_at_real(800 * us, in_pcf(0, 0b110000));
    b.ctx.run_until_real(800 * us);
    EXPECT_EQ(b.sm.state(), sync_state::wait_4_cycle_start);
    ASSERT_EQ(b.ctx.steps.size(), 2u);
    EXPECT_EQ(b.ctx.steps[1].delta, -300 * us);
    EXPECT_EQ(b.ctx.timer_at(state_timer_id) - b.ctx.local_now(), 1 * ms + half_aw);
}

TEST(sm_role, unsync_integrates_into_tentative_or_sync_by_popcount) {
    sm_bench b;
    b.sm.power_on();
    b.ctx.run_until_real(1 * ms);   // UNSYNC
    b.ctx.inject_at_real(1500 * us, in_pcf(0, 0b000111));
    b.ctx.run_until_real(1500 * us);
    expect_change(b.ctx, 2, sync_state::unsync, sync_state::tentative_sync, 1500 * us,
                  "IN popcount 3 >= sm_unsync_to_tentative 2");
    sm_bench c;
    c.sm.power_on();
    c.ctx.run_until_real(1 * ms);
    c.ctx.inject_at_real(1500 * us, in_pcf(0, 0b001111));
    c.ctx.run_until_real(1500 * us);
    expect_change(c.ctx, 2, sync_state::unsync, sync_state::sync, 1500 * us, "IN popcount 4 >= sm_unsync_to_sync 4");
}

TEST(sm_role, foreign_sync_domain_or_priority_is_ignored) {
    sm_bench b;
    b.sm.power_on();
    b.ctx.inject_at_real(300 * us, make_pcf(pcf_type::integration, 0, all6, /*domain*/ 3, 4));
    b.ctx.inject_at_real(400 * us, make_pcf(pcf_type::integration, 0, all6, 2, /*priority*/ 5));
    b.ctx.inject_at_real(500 * us, make_pcf(pcf_type::coldstart_ack, 0, all6, 3, 4));
    b.ctx.run_until_real(999 * us);
    EXPECT_EQ(b.sm.state(), sync_state::integrate);
    EXPECT_TRUE(b.ctx.steps.empty());
    b.ctx.run_until_real(1 * ms);
    EXPECT_EQ(b.sm.state(), sync_state::unsync);   // the listen timeout ran on
    // Our own domain and priority (2, 4) taken from sync_params, not hard-coded.
    sync_params p = smc_test_params();
    p.sync_domain = 7;
    p.sync_priority = 1;
    sm_bench c(p);
    c.sm.power_on();
    // Adopted at real 300 us: cycle 1 starts at real 300 - 117.12 + 1000 = 1182.88 us.
    c.ctx.inject_at_real(300 * us, make_pcf(pcf_type::integration, 0, all6, 7, 1));
    c.ctx.run_until_real(1200 * us);
    ASSERT_EQ(c.sm.state(), sync_state::sync);
    const auto ins = c.ctx.sent_of(pcf_type::integration);
    ASSERT_FALSE(ins.empty());
    EXPECT_EQ(ins[0].fields.sync_domain, 7);
    EXPECT_EQ(ins[0].fields.sync_priority, 1);
}

// ---- clock correction ----

TEST(sm_role, a_pcf_1_2_us_late_makes_the_sm_step_its_clock_back_by_1_2_us) {
    sm_bench b;
    integrate(b);
    // Cycle 1's compressed IN becomes permanent when the SM's clock reads 1 ms + 117.12 us
    // + 1.2 us: the SM's clock is 1.2 us ahead of the cluster. clock_corr = pit - scheduled =
    // +1.2 us, local -= clock_corr: a step of -1.2 us at the corr pit (local 1.13 ms, real
    // 1382.88 + 130 = 1512.88 us).
    feed(b, 1, 1, all6, 1200 * ns);
    b.ctx.run_until_real(cycle_real(1) + corr_pit);
    EXPECT_EQ(b.sm.last_clock_corr(), 1200 * ns);
    ASSERT_FALSE(b.ctx.steps.empty());
    EXPECT_EQ(b.ctx.steps.back().delta, -1200 * ns);
    EXPECT_EQ(b.ctx.steps.back().real, cycle_real(1) + corr_pit);
    EXPECT_EQ(b.ctx.steps.back().why, "clock correction");
    // Cycle 2 starts when the corrected clock reads 2 ms: 1.2 us later in real time.
    b.ctx.run_until_real(cycle_real(2) + 10 * us);
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 2u);
    EXPECT_EQ(ins[0].real, cycle_real(1));
    EXPECT_EQ(ins[1].real, cycle_real(2) + 1200 * ns);
}

TEST(sm_role, correction_is_the_mean_over_channels_of_the_best_pcf_each) {
    sm_bench b;
    integrate(b);
    // Channel 0: 4 bits 1.2 us late, and a 3-bit PCF 3 us late that is not better.
    // Channel 1: 6 bits 0.4 us early. clock_corr = (1.2 - 0.4) / 2 = +0.4 us: step -0.4 us.
    feed(b, 1, 1, 0b001111, 1200 * ns, 0);
    feed(b, 1, 1, 0b000111, 3000 * ns, 0);
    feed(b, 1, 1, all6, -400 * ns, 1);
    b.ctx.run_until_real(cycle_real(1) + corr_pit);
    EXPECT_EQ(b.sm.last_clock_corr(), 400 * ns);
    EXPECT_EQ(b.ctx.steps.back().delta, -400 * ns);
    // The sync eval saw the best PCF over both channels.
    EXPECT_EQ(b.sm.local_sync_membership(), 6u);
}

// ---- synchronous clique detection and restart ----

TEST(sm_role, sync_eval_below_threshold_restarts_to_unsync_with_cs) {
    sm_bench b;
    integrate(b);
    feed(b, 1, 1, 0b000011);   // 2 bits < sm_sync_sync 3
    b.ctx.run_until_real(cycle_real(1) + sync_eval_pit);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::unsync, cycle_real(1) + sync_eval_pit,
                  "sync eval: popcount 2 < sm_sync_sync 3");
    EXPECT_EQ(b.sm.stats().restarts, 1u);
    EXPECT_EQ(b.sm.local_sync_membership(), 0u);
    EXPECT_EQ(b.ctx.sent_of(pcf_type::coldstart).size(), 1u);
    // Cycles stopped: no clock correction at the corr pit, no IN at the next cycle start.
    const std::size_t steps = b.ctx.steps.size();
    b.ctx.run_until_real(cycle_real(2) + 1 * us);
    EXPECT_EQ(b.ctx.steps.size(), steps);
    EXPECT_EQ(b.ctx.sent_of(pcf_type::integration).size(), 1u);   // cycle 1's only
}

TEST(sm_role, empty_round_in_sync_restarts_to_integrate_then_coldstarts_after_the_restart_timeout) {
    sm_bench b;
    integrate(b);
    // Nothing in cycle 1: popcount 0 -> INTEGRATE, timer := sm_restart_timeout_sync (1 ms).
    b.ctx.run_until_real(cycle_real(1) + sync_eval_pit + 1 * ms);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::integrate, cycle_real(1) + sync_eval_pit,
                  "sync eval: popcount 0 < 1");
    expect_change(b.ctx, 3, sync_state::integrate, sync_state::unsync, cycle_real(1) + sync_eval_pit + 1 * ms,
                  "restart timeout (sync)");
    const auto cs = b.ctx.sent_of(pcf_type::coldstart);
    ASSERT_EQ(cs.size(), 1u);   // no CS while listening in INTEGRATE
    EXPECT_EQ(cs[0].real, cycle_real(1) + sync_eval_pit + 1 * ms);
}

TEST(sm_role, after_a_restart_the_sm_reintegrates_into_the_surviving_clique) {
    sm_bench b;
    integrate(b);
    b.ctx.run_until_real(cycle_real(1) + sync_eval_pit);   // -> INTEGRATE (empty round)
    ASSERT_EQ(b.sm.state(), sync_state::integrate);
    b.ctx.inject_at_real(2 * ms, in_pcf(1, all6));
    b.ctx.run_until_real(3 * ms);
    expect_change(b.ctx, 3, sync_state::integrate, sync_state::sync, 2 * ms, "IN popcount 6 >= sm_integrate_to_sync 4");
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::coldstart).empty());
}

// ---- asynchronous clique detection ----

TEST(sm_role, async_clique_at_the_dispatch_pit_restarts_instead_of_sending_in) {
    sm_bench b;
    integrate(b);
    // Cycle 0 (after the adoption): an IN of another clique at real 700 us = local 317.12 us,
    // outside the window, 3 bits; and a wrong-cycle IN at the scheduled pit. The async eval
    // at cycle 1's start (real 1382.88 us) sees 0b111000 | 0b000100: 4 >= sm_sync_async 3.
    b.ctx.inject_at_real(700 * us, in_pcf(0, 0b111000));
    b.ctx.inject_at_real(cycle_real(0) + 1 * ms - 50 * us, in_pcf(3, 0b000100));
    b.ctx.run_until_real(cycle_real(1) + 1 * us);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::unsync, cycle_real(1),
                  "async clique: popcount 4 >= sm_sync_async 3");
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::integration).empty());   // no IN for cycle 1
    EXPECT_EQ(b.ctx.sent_of(pcf_type::coldstart).size(), 1u);
    EXPECT_EQ(b.sm.stats().restarts, 1u);
    EXPECT_EQ(b.ctx.timer_at(state_timer_id), 1 * ms);   // reset to local 0, + sm_restart_timeout_async
}

TEST(sm_role, relative_clique_detection_yields_to_an_async_set_at_least_as_large) {
    sync_params p = smc_test_params();
    p.thresholds.sm_sync_async = 6;   // the absolute rule stays silent
    for (const bool relative : {true, false}) {
        p.relative_clique_detection = relative;
        sm_bench b(p);
        integrate(b);
        // Cycle 1: our clique is 3 SMs (sync eval: 3 >= sm_sync_sync 3, stay SYNC) ...
        feed(b, 1, 1, 0b000111);
        // ... and another 3-SM clique's IN is out of schedule (local 1.5 ms).
        b.ctx.inject_at_local(1500 * us, in_pcf(1, 0b111000));
        b.ctx.run_until_real(cycle_real(2) + 1 * us);
        if (relative) {
            expect_change(b.ctx, 2, sync_state::sync, sync_state::unsync, cycle_real(2),
                          "relative clique: async popcount 3 >= local_sync_membership 3");
        } else {
            EXPECT_EQ(b.sm.state(), sync_state::sync);
            EXPECT_EQ(b.ctx.sent_of(pcf_type::integration).size(), 2u);
        }
    }
}

TEST(sm_role, a_smaller_async_set_is_no_clique) {
    sync_params p = smc_test_params();
    p.thresholds.sm_sync_async = 6;
    sm_bench b(p);
    integrate(b);
    feed(b, 1, 2, 0b000111);
    b.ctx.inject_at_local(1500 * us, in_pcf(1, 0b110000));   // 2 < local_sync_membership 3
    b.ctx.run_until_real(cycle_real(2) + 1 * us);
    EXPECT_EQ(b.sm.state(), sync_state::sync) << b.ctx.state_log();
    EXPECT_EQ(b.sm.local_async_membership(), 0b110000u);
    EXPECT_EQ(b.ctx.sent_of(pcf_type::integration).back().real, cycle_real(2));
}

// ---- stable ----

TEST(sm_role, tentative_sync_reaches_stable_on_in_between_membership) {
    for (const bool enabled : {true, false}) {
        sync_params p = smc_test_params();
        p.sm_tent_to_stable_enabled = enabled;
        sm_bench b(p);
        b.sm.power_on();
        b.ctx.run_until_real(1 * ms);   // UNSYNC, local 0 at real 1 ms
        // 3 bits: UNSYNC -> TENTATIVE_SYNC at real 1.5 ms = local 500 us; adopted: local :=
        // 117.12 us, so cycle k starts at real 1382.88 us + k ms.
        b.ctx.inject_at_real(1500 * us, in_pcf(0, 0b000111));
        feed(b, 1, 4, 0b000111);
        b.ctx.run_until_real(1 * ms + cycle_real(4));
        // Every eval: 3 is >= sm_tentative_sync_sync 2 and < sm_tentative_to_sync 4, "in
        // between": counter 0, 1, 2 -> 1, 2, 3; at cycle 3's eval 3 >= num_stable_cycles.
        if (enabled) {
            expect_change(b.ctx, 3, sync_state::tentative_sync, sync_state::stable,
                          1 * ms + cycle_real(3) + sync_eval_pit, "sync eval: stable cycles 3 >= num_stable_cycles 3");
        } else {
            EXPECT_EQ(b.sm.state(), sync_state::tentative_sync);
            EXPECT_EQ(b.sm.stable_cycle_counter(), 4u);
        }
    }
}

// UNSYNC -> TENTATIVE_SYNC on 3 bits at real 1.5 ms (as above): cycle k at real 1382.88 us + k ms.
constexpr ps_t tentative_cycle_real(int k) { return 1 * ms + cycle_real(k); }
void make_tentative(sm_bench& b) {
    b.sm.power_on();
    b.ctx.run_until_real(1 * ms);
    b.ctx.inject_at_real(1500 * us, in_pcf(0, 0b000111));
    b.ctx.run_until_real(1500 * us);
    ASSERT_EQ(b.sm.state(), sync_state::tentative_sync) << b.ctx.state_log();
}

TEST(sm_role, tentative_sync_restarts_on_too_few_bits_or_a_clique) {
    sm_bench b;
    make_tentative(b);
    feed(b, 1, 1, 0b000001);   // 1 < sm_tentative_sync_sync 2
    b.ctx.run_until_real(tentative_cycle_real(1) + sync_eval_pit);
    expect_change(b.ctx, 3, sync_state::tentative_sync, sync_state::unsync, tentative_cycle_real(1) + sync_eval_pit,
                  "sync eval: popcount 1 < sm_tentative_sync_sync 2");
    EXPECT_EQ(b.ctx.timer_at(state_timer_id), 1 * ms);   // reset to local 0, + sm_coldstart_timeout

    sm_bench c;
    make_tentative(c);
    c.ctx.inject_at_local(600 * us, in_pcf(0, 0b111000));   // out of schedule: 3 >= sm_tentative_sync_async 3
    c.ctx.run_until_real(tentative_cycle_real(1));
    expect_change(c.ctx, 3, sync_state::tentative_sync, sync_state::unsync, tentative_cycle_real(1),
                  "async clique: popcount 3 >= sm_tentative_sync_async 3");
    EXPECT_EQ(c.sm.stats().restarts, 1u);
    EXPECT_EQ(c.ctx.sent_of(pcf_type::coldstart).size(), 2u);   // listen timeout's and the restart's
}

void make_stable(sm_bench& b) {
    integrate(b);
    // SYNC evals at cycles 0, 1, 2 count 1, 2, 3; cycle 3's eval goes STABLE.
    feed(b, 1, 3);
    b.ctx.run_until_real(cycle_real(3) + sync_eval_pit);
    ASSERT_EQ(b.sm.state(), sync_state::stable) << b.ctx.state_log();
}

TEST(sm_role, stable_tolerates_num_unstable_cycles_then_restarts_to_integrate) {
    sync_params p = smc_test_params();
    p.num_unstable_cycles = 1;
    sm_bench b(p);
    make_stable(b);
    feed(b, 4, 5, 0b000011);   // 2 < sm_stable_sync 3 in cycles 4 and 5
    b.ctx.run_until_real(cycle_real(4) + sync_eval_pit);
    EXPECT_EQ(b.sm.state(), sync_state::stable);
    EXPECT_EQ(b.sm.stable_cycle_counter(), 1u);
    b.ctx.run_until_real(cycle_real(5) + sync_eval_pit);
    expect_change(b.ctx, 3, sync_state::stable, sync_state::integrate, cycle_real(5) + sync_eval_pit,
                  "sync eval: popcount 2 < sm_stable_sync 3, unstable cycles 1 >= num_unstable_cycles 1");
    EXPECT_TRUE(b.ctx.sent_of(pcf_type::coldstart).empty());   // INTEGRATE listens first
}

TEST(sm_role, stable_async_clique_restarts_to_integrate) {
    sm_bench b;
    make_stable(b);
    b.ctx.inject_at_local(3500 * us, in_pcf(3, 0b111000));
    b.ctx.run_until_real(cycle_real(4));
    expect_change(b.ctx, 3, sync_state::stable, sync_state::integrate, cycle_real(4),
                  "async clique: popcount 3 >= sm_stable_async 3");
    // Local 4 ms is already cycle 0 of the cluster: the reset does not step; + sm_restart_timeout.
    EXPECT_EQ(b.ctx.timer_at(state_timer_id), 4 * ms + 1 * ms);
}

TEST(sm_role, ca_while_synchronised_joins_the_new_coldstart) {
    sm_bench b;
    integrate(b);
    feed(b, 1, 1);
    // CA at real 2 ms: stop cycles, local := 0, cycle 0 again ca_offset (272 us) later.
    b.ctx.inject_at_real(2 * ms, make_pcf(pcf_type::coldstart_ack, 0, all6));
    b.ctx.run_until_real(2 * ms + 272 * us);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::wait_4_cycle_start_cs, 2 * ms, "CA permanent");
    expect_change(b.ctx, 3, sync_state::wait_4_cycle_start_cs, sync_state::tentative_sync, 2 * ms + 272 * us,
                  "ca_offset");
    const auto ins = b.ctx.sent_of(pcf_type::integration);
    ASSERT_EQ(ins.size(), 2u);   // cycle 1's, then the new cycle 0's
    EXPECT_EQ(ins[1].real, 2 * ms + 272 * us);
    EXPECT_EQ(ins[1].fields.integration_cycle, 0u);
    EXPECT_EQ(b.sm.local_sync_membership(), 1u);   // own bit
}

TEST(sm_role, stable_ignores_ca_unless_stable_ca_enabled) {
    sync_params p = smc_test_params();
    p.stable_ca_enabled = false;
    sm_bench b(p);
    make_stable(b);
    b.ctx.inject_at_local(3500 * us, make_pcf(pcf_type::coldstart_ack, 0, all6));
    b.ctx.run_until_real(cycle_real(3) + 500 * us);
    EXPECT_EQ(b.sm.state(), sync_state::stable);
    sm_bench c;
    make_stable(c);
    c.ctx.inject_at_local(3500 * us, make_pcf(pcf_type::coldstart_ack, 0, all6));
    c.ctx.run_until_real(cycle_real(3) + 500 * us);
    EXPECT_EQ(c.sm.state(), sync_state::wait_4_cycle_start_cs);
}

TEST(sm_role, own_bit_index_must_fit_the_membership_vector) {
    const sync_params p = smc_test_params();
    fake_context ctx;
    EXPECT_NO_THROW(sm_role(p, ctx, 31));
    EXPECT_THROW(sm_role(p, ctx, 32), std::invalid_argument);
}

// ---- the table ----

// ---- the lazy async rotation ----

// 400 cycles of seeded traffic after integration: the CM's compressed IN early or late
// (corrections both ways), now and then too weak (sync lost, restart, coldstart timeouts,
// reintegration), and in one cycle of four out-of-schedule INs at random instants and exactly
// on the rotation pit, sometimes enough for a clique.
// Returns the async membership at the end of every cycle.
std::vector<std::uint32_t> run_random_cluster(sm_bench& b, std::uint32_t seed) {
    std::vector<std::uint32_t> async_at_cycle_end;
    std::mt19937 rng(seed);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto bits = [&](int n) {
        std::uint32_t m = 0;
        while (static_cast<int>(popcount(m)) < n) m |= 1u << pick(1, 5);   // bit 0 is the SM's own
        return m;
    };
    const ps_t rotate_pit = b.p.int_cycle_duration - b.p.acceptance_window;
    integrate(b);
    // The cluster's grid is real time (cycle_real): a restarted SM realigns to it. The SM's
    // own pits are on its local clock (cycle k at local k ms while it is synchronised).
    for (int k = 1; k <= 400; ++k) {
        const auto ic = static_cast<std::uint32_t>(k % 4);
        const ps_t dev = pick(-5000, 5000) * ns;
        b.ctx.inject_at_real(cycle_real(k) + sched_pit + dev, in_pcf(ic, pick(0, 14) == 0 ? bits(2) : all6));
        if (pick(0, 3) == 0) {
            for (int n = pick(1, 2); n > 0; --n) {
                const ps_t at = cycle_real(k) + pick(0, 999) * us + pick(0, 999) * ns;
                if (at > cycle_real(k) + sched_pit - half_aw - us && at < cycle_real(k) + sched_pit + half_aw + us)
                    continue;
                b.ctx.inject_at_real(at, in_pcf(ic, bits(pick(0, 5) == 0 ? 3 : 1)));
            }
            if (pick(0, 2) == 0) b.ctx.inject_at_local(k * ms + rotate_pit, in_pcf(ic, bits(pick(1, 3))));
        }
        b.ctx.run_until_real(cycle_real(k) + 1 * ms - 1);
        async_at_cycle_end.push_back(b.sm.local_async_membership());
    }
    return async_at_cycle_end;
}

// The SM arms its rotation only while its async membership holds a bit (async_events::
// lazy_rotation): against the SM with the rotation armed every cycle, as before, the same
// state changes, clock steps, dispatched PCFs and async membership.
TEST(sm_role, a_lazy_async_rotation_behaves_exactly_like_one_armed_every_cycle) {
    arming_tally tally;
    // The correction pit as in the timing chain, and 2 us after the rotation pit (a correction
    // of up to 5 us back then steps over it).
    for (const ps_t corr : {corr_pit, 1 * ms - 160 * tick + 2 * us}) {
        sync_params p = smc_test_params();
        p.smc_clock_corr_pit = corr;
        for (std::uint32_t seed = 1; seed <= 4; ++seed) {
            sm_bench lazy(p, 0, 0, async_events::lazy_rotation), every(p, 0, 0, async_events::every_cycle);
            const auto lazy_async = run_random_cluster(lazy, seed);
            const auto every_async = run_random_cluster(every, seed);
            const std::string where = "corr pit " + std::to_string(corr) + " ps, seed " + std::to_string(seed);
            EXPECT_EQ(lazy_async, every_async) << where << ": async membership at the end of a cycle";
            expect_same_history(lazy.ctx, every.ctx, where);
            EXPECT_EQ(lazy.sm.stats().restarts, every.sm.stats().restarts) << where;
            tally.add(lazy.ctx, every.ctx, lazy.sm.stats().restarts);
            // In a cycle without async membership the rotation does not run.
            EXPECT_LT(lazy.ctx.timers_fired + 150, every.ctx.timers_fired) << where;
        }
    }
    EXPECT_GT(tally.restarts, 8u);
    EXPECT_GT(tally.steps_back, 100u);
    tally.print("lazy rotation, 8 x 400 cycles");
}

// Where the rotation shares its pit with another cycle event, or a PCF may take a cycle or
// more to become permanent, the SM keeps arming it every cycle: same as before, by construction.
TEST(sm_role, the_rotation_stays_armed_every_cycle_where_laziness_could_reorder_it) {
    for (int variant = 0; variant < 2; ++variant) {
        sync_params p = smc_test_params();
        if (variant == 0) p.smc_clock_corr_pit = 1 * ms - 160 * tick;   // the rotation's pit
        else p.max_transmission_delay = 1 * ms;
        sm_bench b(p);
        integrate(b);
        b.ctx.run_until_local(1 * ms);
        EXPECT_TRUE(b.ctx.timer_pending(first_cycle_timer_id + 3)) << variant;   // with no async membership
        sm_bench lazy;
        integrate(lazy);
        lazy.ctx.run_until_local(1 * ms);
        EXPECT_FALSE(lazy.ctx.timer_pending(first_cycle_timer_id + 3));
    }
}

TEST(sm_role, transition_table_prints_every_state_and_orders_tentative_stable_after_sync) {
    const std::string md = sm_role::transition_table_markdown();
    for (const sync_state s : {sync_state::integrate, sync_state::unsync, sync_state::flood,
                               sync_state::wait_4_cycle_start_cs, sync_state::wait_4_cycle_start,
                               sync_state::tentative_sync, sync_state::sync, sync_state::stable})
        EXPECT_NE(md.find(std::string("| ") + to_string(s) + " |"), std::string::npos) << to_string(s);
    const auto to_sync = md.find("| TENTATIVE_SYNC | sync eval | popc >= sm_tentative_to_sync | SYNC |");
    const auto to_stable = md.find(
        "| TENTATIVE_SYNC | sync eval | else counter >= num_stable_cycles and sm_tent_to_stable_enabled | STABLE |");
    ASSERT_NE(to_sync, std::string::npos) << md;
    ASSERT_NE(to_stable, std::string::npos) << md;
    EXPECT_LT(to_sync, to_stable);
    // No cell text breaks the Markdown table: 7 pipes per line.
    std::size_t start = 0, rows = 0;
    while (start < md.size()) {
        const std::size_t end = md.find('\n', start);
        const std::string line = md.substr(start, end - start);
        EXPECT_EQ(std::count(line.begin(), line.end(), '|'), 7) << line;
        ++rows;
        start = end + 1;
    }
    EXPECT_EQ(rows, 2u + 54u);   // header, rule, 54 transitions
}

} // namespace
} // namespace tte
