// The synchronisation client (as6802.md §4.5) driven through fake_context, with the CM's
// compressed INs injected by hand. Parameters and timing chain: smc_test_params.h.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "tests/ttethernet/sync/fake_context.h"
#include "tests/ttethernet/sync/same_history.h"
#include "tests/ttethernet/sync/smc_test_params.h"
#include "ttethernet/sync/sc_role.h"

namespace tte {
namespace {

using namespace tte::test;
constexpr ps_t ns = ps_per_ns;
constexpr std::uint32_t all6 = 0b111111;

struct sc_bench {
    sync_params p;
    fake_context ctx;
    sc_role sc;
    explicit sc_bench(sync_params params = smc_test_params(), async_events arming = async_events::lazy)
        : p(params), sc(p, ctx, arming) {
        ctx.attach(sc);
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

// Power-on at real 0 (local 0); a compressed IN of cycle 0 permanent at real 500 us sets
// local := 117.12 us (step -382.88 us): cycle k starts at real 382.88 us + k ms.
constexpr ps_t cycle_real(int k) { return 500 * us - sched_pit + k * ms; }

void integrate(sc_bench& b, std::uint32_t membership = all6) {
    b.sc.power_on();
    b.ctx.inject_at_real(500 * us, in_pcf(0, membership));
    b.ctx.run_until_real(500 * us);
    ASSERT_EQ(b.sc.state(), sync_state::sync) << b.ctx.state_log();
}

void feed(sc_bench& b, int first, int last, std::uint32_t membership = all6, ps_t late = 0, std::uint16_t port = 0) {
    for (int k = first; k <= last; ++k)
        b.ctx.inject_at_local(k * ms + sched_pit + late, in_pcf(static_cast<std::uint32_t>(k % 4), membership), port);
}

TEST(sc_role, integrates_syncs_and_becomes_stable_without_ever_transmitting) {
    sc_bench b;
    b.sc.power_on();
    // No timer in INTEGRATE: an SC waits for the cluster however long it takes.
    EXPECT_FALSE(b.ctx.timer_pending(state_timer_id));
    // 3 bits < sc_integrate_to_sync 4: not enough.
    b.ctx.inject_at_real(300 * us, in_pcf(0, 0b000111));
    b.ctx.run_until_real(5 * ms);
    EXPECT_EQ(b.sc.state(), sync_state::integrate);
    // Compressed IN of cycle 1 at real 5.6 ms (local 5.6 ms, cycle 1 of the second cluster
    // lap): local := 1 ms + 117.12 us modulo 4 ms, the nearest way: 5117.12 - 5600 = -482.88 us.
    b.ctx.inject_at_real(5600 * us, in_pcf(1, all6));
    b.ctx.run_until_real(5600 * us);
    expect_change(b.ctx, 1, sync_state::integrate, sync_state::sync, 5600 * us,
                  "IN popcount 6 >= sc_integrate_to_sync 4");
    ASSERT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.ctx.steps[0].delta, -482880 * ns);
    EXPECT_EQ(b.sc.local_integration_cycle(), 1u);
    // local = real - 482.88 us: cycle k (local k ms) starts at real k ms + 482.88 us. Evals
    // at cycles 5 (the adopted round), 6, 7 count 1, 2, 3; cycle 8's eval goes STABLE.
    feed(b, 6, 8);
    const ps_t cycle8 = 8 * ms + 482880 * ns;
    b.ctx.run_until_real(cycle8 + 500 * us);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::stable, cycle8 + sync_eval_pit,
                  "sync eval: stable cycles 3 >= num_stable_cycles 3");
    EXPECT_TRUE(b.ctx.sent.empty());
}

TEST(sc_role, clock_correction_value_and_sign) {
    sc_bench b;
    integrate(b);
    // Cycle 1's PCF arrives 1.2 us early by the SC's clock: clock_corr = -1.2 us, local -=
    // clock_corr: a step of +1.2 us at the corr pit, real 382.88 + 1000 + 130 = 1512.88 us.
    feed(b, 1, 1, all6, -1200 * ns);
    b.ctx.run_until_real(cycle_real(1) + corr_pit);
    EXPECT_EQ(b.sc.last_clock_corr(), -1200 * ns);
    EXPECT_EQ(b.ctx.steps.back().delta, 1200 * ns);
    EXPECT_EQ(b.ctx.steps.back().real, cycle_real(1) + corr_pit);
    // Two channels: +2 us and +1 us late -> mean +1.5 us -> step -1.5 us.
    feed(b, 2, 2, all6, 2000 * ns, 0);
    feed(b, 2, 2, 0b011111, 1000 * ns, 1);
    b.ctx.run_until_real(cycle_real(2) + corr_pit);
    EXPECT_EQ(b.sc.last_clock_corr(), 1500 * ns);
    EXPECT_EQ(b.ctx.steps.back().delta, -1500 * ns);
    EXPECT_EQ(b.sc.stats().clock_corrections, 3u);   // cycle 0 (zero), 1, 2
}

TEST(sc_role, sync_loss_restarts_to_integrate_and_it_reintegrates) {
    sc_bench b;
    integrate(b);
    feed(b, 1, 1, 0b000011);   // 2 < sc_sync_sync 3
    b.ctx.run_until_real(cycle_real(1) + sync_eval_pit);
    expect_change(b.ctx, 2, sync_state::sync, sync_state::integrate, cycle_real(1) + sync_eval_pit,
                  "sync eval: popcount 2 < sc_sync_sync 3");
    EXPECT_EQ(b.sc.stats().restarts, 1u);
    EXPECT_EQ(b.sc.local_sync_membership(), 0u);
    // Cycles stopped: nothing happens at the corr pit.
    const std::size_t steps = b.ctx.steps.size();
    b.ctx.run_until_real(cycle_real(1) + corr_pit);
    EXPECT_EQ(b.ctx.steps.size(), steps);
    // The cluster is still there: the next compressed IN brings the SC back.
    b.ctx.inject_at_real(cycle_real(2) + sched_pit, in_pcf(2, all6));
    b.ctx.run_until_real(cycle_real(2) + sched_pit);
    expect_change(b.ctx, 3, sync_state::integrate, sync_state::sync, cycle_real(2) + sched_pit,
                  "IN popcount 6 >= sc_integrate_to_sync 4");
}

TEST(sc_role, async_clique_restarts_to_integrate) {
    sc_bench b;
    integrate(b);
    b.ctx.inject_at_local(600 * us, in_pcf(0, 0b111000));   // out of schedule in cycle 0
    b.ctx.run_until_real(cycle_real(1));
    expect_change(b.ctx, 2, sync_state::sync, sync_state::integrate, cycle_real(1),
                  "async clique: popcount 3 >= sc_sync_async 3");
}

TEST(sc_role, relative_clique_detection_applies_to_the_sc_too) {
    sync_params p = smc_test_params();
    p.thresholds.sc_sync_async = 6;
    sc_bench b(p);
    integrate(b);
    feed(b, 1, 1, 0b000111);                                 // our clique: 3
    b.ctx.inject_at_local(1500 * us, in_pcf(1, 0b111000));   // theirs: 3, out of schedule
    b.ctx.run_until_real(cycle_real(2));
    expect_change(b.ctx, 2, sync_state::sync, sync_state::integrate, cycle_real(2),
                  "relative clique: async popcount 3 >= local_sync_membership 3");
}

void make_stable(sc_bench& b) {
    integrate(b);
    feed(b, 1, 3);
    b.ctx.run_until_real(cycle_real(3) + sync_eval_pit);
    ASSERT_EQ(b.sc.state(), sync_state::stable) << b.ctx.state_log();
}

TEST(sc_role, stable_restarts_on_sync_loss_and_on_a_clique) {
    sc_bench b;
    make_stable(b);
    feed(b, 4, 4, 0b000011);
    b.ctx.run_until_real(cycle_real(4) + sync_eval_pit);
    expect_change(b.ctx, 3, sync_state::stable, sync_state::integrate, cycle_real(4) + sync_eval_pit,
                  "sync eval: popcount 2 < sc_stable_sync 3, unstable cycles 0 >= num_unstable_cycles 0");

    sc_bench c;
    make_stable(c);
    c.ctx.inject_at_local(3500 * us, in_pcf(3, 0b111000));
    c.ctx.run_until_real(cycle_real(4));
    expect_change(c.ctx, 3, sync_state::stable, sync_state::integrate, cycle_real(4),
                  "async clique: popcount 3 >= sc_stable_async 3");
}

TEST(sc_role, ignores_cs_ca_and_foreign_domains) {
    sc_bench b;
    b.sc.power_on();
    b.ctx.inject_at_real(100 * us, make_pcf(pcf_type::coldstart, 0, all6));
    b.ctx.inject_at_real(200 * us, make_pcf(pcf_type::coldstart_ack, 0, all6));
    b.ctx.inject_at_real(300 * us, make_pcf(pcf_type::integration, 0, all6, /*domain*/ 1, 4));
    b.ctx.inject_at_real(400 * us, make_pcf(pcf_type::integration, 0, all6, 2, /*priority*/ 3));
    b.ctx.run_until_real(1 * ms);
    EXPECT_EQ(b.sc.state(), sync_state::integrate);
    EXPECT_TRUE(b.ctx.steps.empty());
    // And once synchronised a CA does not stop it.
    sc_bench c;
    integrate(c);
    feed(c, 1, 1);
    c.ctx.inject_at_local(1500 * us, make_pcf(pcf_type::coldstart_ack, 0, all6));
    c.ctx.run_until_real(cycle_real(2));
    EXPECT_EQ(c.sc.state(), sync_state::sync);
}

// The SC arms its async eval and rotation only while its async membership holds a bit
// (smc_rounds, async_events::lazy). Against the same SC with both armed every cycle, over
// 400 cycles of seeded random traffic: in-schedule INs early and late (clock corrections
// both ways), now and then too weak (sync lost), out-of-schedule INs at random instants,
// exactly on the async pits and right after a correction's step, sometimes enough for a
// clique. Every state change, clock step and async membership must be the same.
// Returns the async membership at the end of every cycle.
std::vector<std::uint32_t> run_random_cluster(sc_bench& b, std::uint32_t seed) {
    std::vector<std::uint32_t> async_at_cycle_end;
    const ps_t eval_pit = b.p.sm_dispatch_pit;
    std::mt19937 rng(seed);
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto bits = [&](int n) {
        std::uint32_t m = 0;
        while (static_cast<int>(popcount(m)) < n) m |= 1u << pick(0, 5);
        return m;
    };
    b.sc.power_on();
    b.ctx.inject_at_real(500 * us, in_pcf(0, all6));
    b.ctx.run_until_real(500 * us);
    for (int k = 1; k <= 400; ++k) {
        const ps_t cycle = k * ms;   // local
        const std::uint32_t ic = static_cast<std::uint32_t>(k % 4);
        const ps_t dev = pick(-5000, 5000) * ps_per_ns;   // +-5 us, in ns steps
        b.ctx.inject_at_local(cycle + sched_pit + dev, in_pcf(ic, pick(0, 9) == 0 ? bits(2) : all6));
        // Out-of-schedule traffic in one cycle of four: the async membership comes and goes.
        if (pick(0, 3) != 0) {
            b.ctx.run_until_local(cycle + 1 * ms - 1);
            async_at_cycle_end.push_back(b.sc.local_async_membership());
            continue;
        }
        for (int n = pick(0, 2); n > 0; --n) {
            const ps_t at = cycle + pick(0, 999) * us + pick(0, 999) * ps_per_ns;
            if (at > cycle + sched_pit - half_aw - us && at < cycle + sched_pit + half_aw + us) continue;
            b.ctx.inject_at_local(at, in_pcf(ic, bits(pick(0, 7) == 0 ? 3 : 1)));
        }
        switch (pick(0, 5)) {
        // Exactly on this cycle's rotate pit and on the next eval pit (which runs first decides
        // what the evals see: the async events rank first).
        case 0: b.ctx.inject_at_local(cycle + 1 * ms - 160 * tick, in_pcf(ic, bits(pick(1, 3)))); break;
        case 1: b.ctx.inject_at_local(cycle + 1 * ms + eval_pit, in_pcf((ic + 1) % 4, bits(pick(1, 3)))); break;
        case 2:   // up to 3 us after this cycle's correction (real_now() + 1: the cycle's start)
            b.ctx.inject_at_real(b.ctx.real_now() + 1 + corr_pit + pick(1, 3000) * ps_per_ns,
                                 in_pcf(ic, bits(pick(0, 1) == 0 ? 3 : 1)));
            break;
        default: break;
        }
        b.ctx.run_until_local(cycle + 1 * ms - 1);
        async_at_cycle_end.push_back(b.sc.local_async_membership());
    }
    return async_at_cycle_end;
}

TEST(sc_role, lazy_async_events_behave_exactly_like_events_armed_every_cycle) {
    sync_params p = smc_test_params();
    arming_tally tally;
    // The async eval at the cycle start, and 2 us before the correction pit (corrections of
    // up to 5 us then step back over it).
    for (const ps_t eval_pit : {ps_t{0}, corr_pit - 2 * us}) {
        p.sm_dispatch_pit = eval_pit;
        for (std::uint32_t seed = 1; seed <= 4; ++seed) {
            sc_bench lazy(p, async_events::lazy), every(p, async_events::ranked_every_cycle);
            const auto lazy_async = run_random_cluster(lazy, seed);
            const auto every_async = run_random_cluster(every, seed);
            const std::string where = "eval pit " + std::to_string(eval_pit) + " ps, seed " + std::to_string(seed);
            EXPECT_EQ(lazy_async, every_async) << where << ": async membership at the end of a cycle";
            expect_same_history(lazy.ctx, every.ctx, where);
            EXPECT_EQ(lazy.sc.local_async_membership(), every.sc.local_async_membership()) << where;
            EXPECT_EQ(lazy.sc.stats().restarts, every.sc.stats().restarts) << where;
            tally.add(lazy.ctx, every.ctx, lazy.sc.stats().restarts);
            // The point of it: in a cycle without async membership neither runs.
            EXPECT_LT(lazy.ctx.timers_fired + 300, every.ctx.timers_fired) << where;
        }
    }
    // The traffic did what it is for: cliques and sync losses, corrections both ways.
    EXPECT_GT(tally.restarts, 8u);
    EXPECT_GT(tally.steps_back, 100u);
    tally.print("lazy async events, 8 x 400 cycles");
}

// A threshold of 0 (hand-set; derived thresholds are >= 1) makes an empty async membership
// a clique: the SC then arms its async eval every cycle and restarts at the first one.
TEST(sc_role, an_async_threshold_of_zero_finds_a_clique_in_an_empty_membership) {
    sync_params p = smc_test_params();
    p.thresholds.sc_sync_async = 0;
    sc_bench b(p);
    integrate(b);
    b.ctx.run_until_real(cycle_real(1));
    expect_change(b.ctx, 2, sync_state::sync, sync_state::integrate, cycle_real(1),
                  "async clique: popcount 0 >= sc_sync_async 0");
}

TEST(sc_role, transition_table_covers_its_three_states) {
    const std::string md = sc_role::transition_table_markdown();
    for (const char* s : {"| INTEGRATE |", "| SYNC |", "| STABLE |"}) EXPECT_NE(md.find(s), std::string::npos) << md;
    EXPECT_EQ(md.find("FLOOD"), std::string::npos);
}

} // namespace
} // namespace tte
