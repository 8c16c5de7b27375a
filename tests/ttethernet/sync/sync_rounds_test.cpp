// The per-cycle machinery SMs and SCs share (sync_rounds.h): the in-schedule test, best
// PCF per channel, mean correction, the two async accumulators, clique rules and the
// cyclic timers. Parameters and the timing chain: smc_test_params.h.
#include <gtest/gtest.h>

#include "tests/ttethernet/sync/fake_context.h"
#include "tests/ttethernet/sync/smc_test_params.h"
#include "ttethernet/sync/sync_rounds.h"

namespace tte {
namespace {

using namespace tte::test;

permanent_pcf in_at(ps_t local_pit, std::uint32_t cycle, std::uint32_t membership = first_bits(4),
                    std::uint16_t port = 0) {
    return permanent_pcf{make_pcf(pcf_type::integration, cycle, membership), local_pit, port};
}

// ---- in schedule ----

TEST(schedule_deviation, window_is_scheduled_pit_plus_minus_half_aw_inclusive) {
    const sync_params p = smc_test_params();
    // Cycle 2 of the 4 ms cluster starts at local 2 ms; scheduled pit 117.12 us, AW/2 6.4 us.
    const ps_t cycle2 = 2 * ms;
    EXPECT_EQ(schedule_deviation(in_at(cycle2 + sched_pit, 2), sched_pit, p), 0);
    EXPECT_EQ(schedule_deviation(in_at(cycle2 + sched_pit + half_aw, 2), sched_pit, p), half_aw);
    EXPECT_EQ(schedule_deviation(in_at(cycle2 + sched_pit - half_aw, 2), sched_pit, p), -half_aw);
    EXPECT_FALSE(schedule_deviation(in_at(cycle2 + sched_pit + half_aw + 1, 2), sched_pit, p));
    EXPECT_FALSE(schedule_deviation(in_at(cycle2 + sched_pit - half_aw - 1, 2), sched_pit, p));
}

TEST(schedule_deviation, needs_the_local_integration_cycle) {
    const sync_params p = smc_test_params();
    EXPECT_FALSE(schedule_deviation(in_at(2 * ms + sched_pit, 1), sched_pit, p));
    EXPECT_FALSE(schedule_deviation(in_at(2 * ms + sched_pit, 3), sched_pit, p));
    // Local time 5 ms is cycle 1 of the second cluster cycle (5 mod 4 = 1).
    EXPECT_EQ(schedule_deviation(in_at(5 * ms + sched_pit + 1 * us, 1), sched_pit, p), 1 * us);
    // A negative local time is read modulo the cluster: -1 ms is cycle 3.
    EXPECT_EQ(schedule_deviation(in_at(-1 * ms + sched_pit, 3), sched_pit, p), 0);
}

// ---- best per channel, mean ----

TEST(channel_round, keeps_the_pcf_with_most_bits_per_channel_and_the_later_on_a_tie) {
    channel_round r;
    r.offer(0, first_bits(4), 2 * us);
    r.offer(0, first_bits(5), -1 * us);   // more bits wins although earlier
    r.offer(0, first_bits(3), 3 * us);    // fewer bits never wins
    ASSERT_EQ(r.channels(), 1u);
    EXPECT_EQ(r.entries()[0].membership, first_bits(5));
    EXPECT_EQ(r.entries()[0].deviation, -1 * us);
    r.offer(0, 0b111110, -2 * us);   // same popcount, earlier: kept out
    EXPECT_EQ(r.entries()[0].deviation, -1 * us);
    r.offer(0, 0b111110, 1 * us);    // same popcount, later: replaces
    EXPECT_EQ(r.entries()[0].deviation, 1 * us);
    EXPECT_EQ(r.entries()[0].membership, 0b111110u);
}

TEST(channel_round, mean_over_channels_and_best_over_all) {
    channel_round r;
    EXPECT_EQ(r.mean_deviation(), 0);
    EXPECT_EQ(r.best_membership(), 0u);
    r.offer(0, first_bits(4), 1200 * ps_per_ns);
    r.offer(1, first_bits(6), -400 * ps_per_ns);
    EXPECT_EQ(r.channels(), 2u);
    // (1.2 us + (-0.4 us)) / 2 = 0.4 us
    EXPECT_EQ(r.mean_deviation(), 400 * ps_per_ns);
    EXPECT_EQ(r.best_membership(), first_bits(6));
    r.clear();
    EXPECT_TRUE(r.empty());
}

TEST(channel_round, mean_truncates_toward_zero) {
    channel_round a;
    a.offer(0, 1, 1);
    a.offer(1, 1, 2);
    EXPECT_EQ(a.mean_deviation(), 1);   // 3 / 2
    channel_round b;
    b.offer(0, 1, -1);
    b.offer(1, 1, -2);
    EXPECT_EQ(b.mean_deviation(), -1);   // -3 / 2
}

// ---- async accumulators ----

TEST(async_membership, each_read_covers_one_cycle_plus_the_acceptance_window) {
    // Per cycle n: async eval E_n at pit 0 reads current(); rotate R_n at 1 ms - AW.
    async_membership a;
    // Between R_{n-1} and E_n (the last AW of cycle n-1): seen by E_n and E_{n+1}.
    a.add(0b001);
    EXPECT_EQ(a.current(), 0b001u);   // E_n
    // Between E_n and R_n: seen by E_{n+1} only.
    a.add(0b010);
    a.rotate();                       // R_n
    EXPECT_EQ(a.current(), 0b011u);   // E_{n+1}
    a.rotate();                       // R_{n+1}
    EXPECT_EQ(a.current(), 0u);       // E_{n+2}: both forgotten
    a.add(0b100);
    a.clear();
    EXPECT_EQ(a.current(), 0u);
}

// ---- clique rules ----

TEST(detect_clique, threshold_and_relative_rules) {
    EXPECT_EQ(detect_clique(3, 3, 6, true), clique_kind::threshold);
    EXPECT_EQ(detect_clique(2, 3, 6, true), clique_kind::none);
    // Relative: the async set is at least as large as our own clique.
    EXPECT_EQ(detect_clique(2, 5, 2, true), clique_kind::relative);
    EXPECT_EQ(detect_clique(2, 5, 3, true), clique_kind::none);
    EXPECT_EQ(detect_clique(2, 5, 2, false), clique_kind::none);
    // An empty async set is never a clique, even with an empty round.
    EXPECT_EQ(detect_clique(0, 5, 0, true), clique_kind::none);
}

TEST(detect_clique, guard_explains_the_deciding_rule) {
    std::string why;
    EXPECT_TRUE(clique_guard(why, 4, "sm_sync_async", 3, 6, true));
    EXPECT_EQ(why, "async clique: popcount 4 >= sm_sync_async 3");
    EXPECT_TRUE(clique_guard(why, 3, "sm_sync_async", 5, 3, true));
    EXPECT_EQ(why, "relative clique: async popcount 3 >= local_sync_membership 3");
    why.clear();
    EXPECT_FALSE(clique_guard(why, 2, "sm_sync_async", 5, 3, true));
    EXPECT_EQ(why, "");
}

TEST(reason_text, comparisons_and_times) {
    std::string why;
    EXPECT_TRUE(at_least(why, "IN popcount", 6, "sm_integrate_to_sync", 6));
    EXPECT_EQ(why, "IN popcount 6 >= sm_integrate_to_sync 6");
    EXPECT_TRUE(below(why, "sync eval: popcount", 0, "", 1));
    EXPECT_EQ(why, "sync eval: popcount 0 < 1");
    why = "unchanged";
    EXPECT_FALSE(below(why, "x", 3, "y", 3));
    EXPECT_EQ(why, "unchanged");
    EXPECT_EQ(format_us(1200 * ps_per_ns), "1.2 us");
    EXPECT_EQ(format_us(-6400 * ps_per_ns), "-6.4 us");
    EXPECT_EQ(format_us(117120 * ps_per_ns + 1), "117.120001 us");
    EXPECT_EQ(format_us(0), "0 us");
}

// ---- cyclic timers and correction ----

struct rounds_bench {
    sync_params p = smc_test_params();
    fake_context ctx;
    smc_rounds rounds{p, ctx};
};

TEST(smc_rounds, cycle_timers_start_at_the_first_pits_at_or_after_from_and_repeat_each_cycle) {
    rounds_bench b;
    // Start 100 us into cycle 1 (local 1.1 ms): the async eval of cycle 1 (1 ms) has passed.
    b.rounds.start_cycles(1 * ms + 100 * us);
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 0), 2 * ms);                  // async eval, cycle 2
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 1), 1 * ms + sync_eval_pit);  // 1.12352 ms
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 2), 1 * ms + corr_pit);       // 1.13 ms
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 3), 2 * ms - 160 * tick);     // 1.9872 ms
    // "At or after": starting exactly on a pit includes it.
    b.rounds.start_cycles(3 * ms);
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 0), 3 * ms);

    EXPECT_EQ(b.rounds.on_timer(first_cycle_timer_id + 0), smc_event::async_eval);
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 0), 4 * ms);
    EXPECT_EQ(b.rounds.on_timer(first_cycle_timer_id + 2), smc_event::clock_corr);
    EXPECT_EQ(b.rounds.on_timer(state_timer_id), std::nullopt);
    EXPECT_EQ(b.rounds.on_timer(first_cycle_timer_id + 4), std::nullopt);

    b.rounds.stop_cycles();
    for (std::uint32_t k = 0; k < 4; ++k) EXPECT_FALSE(b.ctx.timer_pending(first_cycle_timer_id + k));
    EXPECT_EQ(b.rounds.on_timer(first_cycle_timer_id + 1), std::nullopt);
}

TEST(smc_rounds, correction_steps_back_by_the_mean_and_keeps_the_cycle_grid) {
    rounds_bench b;
    b.rounds.start_cycles(0);
    b.rounds.accept(0, first_bits(4), 1200 * ps_per_ns);   // 1.2 us late on channel 0
    b.rounds.accept(1, first_bits(4), 400 * ps_per_ns);    // 0.4 us late on channel 1
    // clock_corr = (1.2 + 0.4) / 2 = 0.8 us; the clock is 0.8 us ahead: local -= 0.8 us.
    EXPECT_EQ(b.rounds.correct_clock(), 800 * ps_per_ns);
    ASSERT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.ctx.steps[0].delta, -800 * ps_per_ns);
    EXPECT_TRUE(b.rounds.round().empty());
    // Timers keep their local times: the sync eval stays at local 123.52 us, which the
    // stepped-back clock reaches 0.8 us later in real time.
    EXPECT_EQ(b.ctx.timer_at(first_cycle_timer_id + 1), sync_eval_pit);
    // An empty round corrects nothing and does not step.
    EXPECT_EQ(b.rounds.correct_clock(), 0);
    EXPECT_EQ(b.ctx.steps.size(), 1u);
}

TEST(smc_rounds, reset_forgets_round_and_async_and_stops_cycles) {
    rounds_bench b;
    b.rounds.start_cycles(0);
    b.rounds.accept(0, first_bits(4), 0);
    b.rounds.accept_out_of_schedule(0b110000, 0);
    b.rounds.reset();
    EXPECT_FALSE(b.rounds.cycles_running());
    EXPECT_TRUE(b.rounds.round().empty());
    EXPECT_EQ(b.rounds.async_current(), 0u);
    EXPECT_FALSE(b.ctx.timer_pending(first_cycle_timer_id));
}

// ---- lazy arming of the async events (the SC) ----

// Drives smc_rounds like a role: every cycle event recorded, a rotation at every
// async_rotate, a correction at every clock_corr.
struct rounds_role : sync_role {
    smc_rounds& rounds;
    fake_context& ctx;
    std::vector<std::pair<smc_event, ps_t>> events;   // (event, local time)
    rounds_role(smc_rounds& r, fake_context& c) : rounds(r), ctx(c) {}
    void power_on() override {}
    void on_permanent(const permanent_pcf&) override {}
    void on_timer(std::uint32_t id) override {
        const std::optional<smc_event> e = rounds.on_timer(id);
        if (!e) return;
        events.push_back({*e, ctx.local_now()});
        if (*e == smc_event::async_rotate) rounds.rotate_async();
        if (*e == smc_event::clock_corr) rounds.correct_clock();
    }
    sync_state state() const override { return sync_state::sync; }
    sync_role_kind kind() const override { return sync_role_kind::sc; }
    std::uint32_t local_integration_cycle() const override { return 0; }
};

struct lazy_bench {
    sync_params p;
    fake_context ctx;
    smc_rounds rounds;
    rounds_role role;
    explicit lazy_bench(sync_params params = smc_test_params())
        : p(params), rounds(p, ctx, async_events::lazy), role(rounds, ctx) {
        ctx.attach(role);
    }
    std::vector<ps_t> times_of(smc_event e) const {
        std::vector<ps_t> out;
        for (const auto& [ev, local] : role.events)
            if (ev == e) out.push_back(local);
        return out;
    }
};

constexpr std::uint32_t eval_timer = first_cycle_timer_id + 0, rotate_timer = first_cycle_timer_id + 3;
constexpr ps_t rotate_pit = 1 * ms - 160 * tick;   // int_cycle_duration - AW = 987.2 us

TEST(smc_rounds, lazy_async_events_run_only_while_the_async_membership_holds_a_bit) {
    lazy_bench b;
    b.rounds.start_cycles(1 * ms + 100 * us);
    EXPECT_FALSE(b.ctx.timer_pending(eval_timer));
    EXPECT_FALSE(b.ctx.timer_pending(rotate_timer));
    EXPECT_TRUE(b.ctx.timer_pending(first_cycle_timer_id + 1));   // sync eval and clock corr: every cycle
    EXPECT_TRUE(b.ctx.timer_pending(first_cycle_timer_id + 2));
    b.ctx.run_until_local(5500 * us);
    EXPECT_TRUE(b.times_of(smc_event::async_eval).empty());
    EXPECT_TRUE(b.times_of(smc_event::async_rotate).empty());
    EXPECT_EQ(b.times_of(smc_event::sync_eval).size(), 5u);   // 1.12352 ms .. 5.12352 ms

    // An out-of-schedule PCF permanent at local 5.5 ms arms both at their next pits; a second
    // one moves nothing.
    b.rounds.accept_out_of_schedule(0b000100, 5500 * us);
    EXPECT_EQ(b.ctx.timer_at(eval_timer), 6 * ms);
    EXPECT_EQ(b.ctx.timer_at(rotate_timer), 5 * ms + rotate_pit);
    b.rounds.accept_out_of_schedule(0b001000, 5600 * us);
    EXPECT_EQ(b.ctx.timer_at(eval_timer), 6 * ms);
    // Both accumulators hold the bits: rotations at 5.9872 ms and 6.9872 ms (the second
    // leaves both empty), evals at 6 ms (reads 0b1100) and 7 ms (reads nothing, the last).
    b.ctx.run_until_local(12 * ms);
    EXPECT_EQ(b.times_of(smc_event::async_rotate), (std::vector<ps_t>{5 * ms + rotate_pit, 6 * ms + rotate_pit}));
    EXPECT_EQ(b.times_of(smc_event::async_eval), (std::vector<ps_t>{6 * ms, 7 * ms}));
    EXPECT_FALSE(b.ctx.timer_pending(eval_timer));
    EXPECT_FALSE(b.ctx.timer_pending(rotate_timer));
    EXPECT_EQ(b.rounds.async_current(), 0u);

    // Permanent exactly at a rotate pit (12.9872 ms): a ranked timer runs before every other
    // action at its local time, so that rotation has passed; the next is a cycle later.
    b.ctx.run_until_local(12 * ms + rotate_pit);
    b.rounds.accept_out_of_schedule(0b000001, 12 * ms + rotate_pit);
    EXPECT_EQ(b.ctx.timer_at(rotate_timer), 13 * ms + rotate_pit);
    EXPECT_EQ(b.ctx.timer_at(eval_timer), 13 * ms);
    // A PCF without a bit arms nothing.
    lazy_bench c;
    c.rounds.start_cycles(0);
    c.rounds.accept_out_of_schedule(0, 500 * us);
    EXPECT_FALSE(c.ctx.timer_pending(eval_timer));
    EXPECT_FALSE(c.ctx.timer_pending(rotate_timer));
}

TEST(smc_rounds, a_pit_the_clock_reached_stays_passed_when_a_correction_steps_back_over_it) {
    // The async eval 1 us before the clock correction pit (129 us), the correction 3 us
    // back: the local time reads 127 us after it and passes 129 us again.
    sync_params p = smc_test_params();
    p.sm_dispatch_pit = corr_pit - 1 * us;
    lazy_bench b(p);
    b.rounds.start_cycles(0);
    b.rounds.accept(0, first_bits(4), 3 * us);   // permanent 3 us late: clock_corr = 3 us
    b.ctx.run_until_real(corr_pit);              // local = real until the step
    ASSERT_EQ(b.ctx.steps.size(), 1u);
    EXPECT_EQ(b.ctx.steps[0].delta, -3 * us);
    EXPECT_EQ(b.ctx.local_now(), corr_pit - 3 * us);
    // This cycle's eval pit was reached before the step: an out-of-schedule PCF at 128 us
    // (after it) arms the next cycle's, as a timer re-armed every cycle would be.
    b.rounds.accept_out_of_schedule(0b000100, corr_pit - 2 * us);
    EXPECT_EQ(b.ctx.timer_at(eval_timer), 1 * ms + corr_pit - 1 * us);
    b.ctx.run_until_local(corr_pit + 10 * us);
    EXPECT_TRUE(b.times_of(smc_event::async_eval).empty());
}

// popcount of a membership vector against counting its bits one by one.
TEST(popcount, counts_every_bit) {
    std::uint32_t x = 0x2545f491u;
    for (int i = 0; i < 100000; ++i) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        std::uint32_t bits = 0;
        for (std::uint32_t v = x; v != 0; v >>= 1) bits += v & 1;
        ASSERT_EQ(popcount(x), bits) << x;
    }
    EXPECT_EQ(popcount(0), 0u);
    EXPECT_EQ(popcount(0xffffffffu), 32u);
    EXPECT_EQ(popcount(0x80000001u), 2u);
}

} // namespace
} // namespace tte
