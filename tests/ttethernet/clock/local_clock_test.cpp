// Clock maths: local time as a mapping of simulation time (paper §3.1.2). Expected values by hand.
#include <gtest/gtest.h>

#include <algorithm>

#include "ttethernet/clock/local_clock.h"

namespace tte {
namespace {

TEST(local_clock, perfect_clock_is_the_identity) {
    local_clock c;
    EXPECT_EQ(c.local_at(0), 0);
    EXPECT_EQ(c.local_at(123'456'789), 123'456'789);
    EXPECT_EQ(c.sim_at(987'654'321), 987'654'321);
}

TEST(local_clock, drift_scales_elapsed_time_both_ways) {
    local_clock fast(50'000);      // +50 ppm = 50,000 ppb
    // 1 s of simulation: 1 s + 50 us local.
    EXPECT_EQ(fast.local_at(ps_per_s), ps_per_s + 50 * ps_per_us);
    // Local 1 s is reached 1 s / 1.00005 = 999,950,002,499.875... ps -> first ps at or after: ...500.
    EXPECT_EQ(fast.sim_at(ps_per_s), 999'950'002'500);
    EXPECT_GE(fast.local_at(fast.sim_at(ps_per_s)), ps_per_s);
    EXPECT_LT(fast.local_at(fast.sim_at(ps_per_s) - 1), ps_per_s);
    local_clock slow(-200'000);    // -200 ppm
    EXPECT_EQ(slow.local_at(10 * ps_per_ms), 10 * ps_per_ms - 2 * ps_per_us);
    EXPECT_EQ(slow.sim_at(10 * ps_per_ms - 2 * ps_per_us), 10 * ps_per_ms);
}

TEST(local_clock, sim_at_is_the_earliest_instant_for_many_values) {
    for (std::int64_t ppb : {-200'000, -1, 1, 7'777, 200'000}) {
        local_clock c(ppb);
        for (ps_t local = 123'457; local < 5 * ps_per_ms; local += 123'457) {
            const ps_t t = c.sim_at(local);
            ASSERT_GE(c.local_at(t), local) << ppb << " " << local;
            ASSERT_LT(c.local_at(t - 1), local) << ppb << " " << local;
        }
    }
}

TEST(local_clock, correction_steps_the_local_time_from_that_instant) {
    local_clock c(100'000);        // +100 ppm
    const ps_t t = ps_per_ms;      // local 1 ms + 100 ns
    ASSERT_EQ(c.local_at(t), ps_per_ms + 100 * ps_per_ns);
    c.correct(t, -100 * ps_per_ns);
    EXPECT_EQ(c.local_at(t), ps_per_ms);
    // Afterwards the same rate: 1 ms later, 1 ms + 100 ns later locally.
    EXPECT_EQ(c.local_at(2 * ps_per_ms), 2 * ps_per_ms + 100 * ps_per_ns);
    EXPECT_EQ(c.sim_at(2 * ps_per_ms + 100 * ps_per_ns), 2 * ps_per_ms);
}

TEST(local_clock, a_new_drift_changes_the_rate_without_a_step) {
    local_clock c(0);
    c.set_drift(ps_per_ms, 1'000'000);   // +1000 ppm from 1 ms on
    EXPECT_EQ(c.local_at(ps_per_ms), ps_per_ms);
    EXPECT_EQ(c.local_at(2 * ps_per_ms), 2 * ps_per_ms + ps_per_us);
}

TEST(local_clock, ticks_quantise_local_time) {
    local_clock c(0, 80 * ps_per_ns);    // an 80 ns counter (12.5 MHz)
    EXPECT_EQ(c.local_at(79'999), 0);
    EXPECT_EQ(c.local_at(80'000), 80'000);
    EXPECT_EQ(c.local_at(159'999), 80'000);
    // Local 100 ns is first read at the tick boundary 160 ns.
    EXPECT_EQ(c.sim_at(100'000), 160'000);
    EXPECT_EQ(c.sim_at(160'000), 160'000);
}

// The conversions avoid a 128-bit division; they must agree with the defining formulas
// local = base + trunc(elapsed * (1e9 + drift) / 1e9) and sim_at = the earliest instant
// reaching a local time, for drifts of both signs, corrections of both signs and elapsed
// times up to 40 days, including instants before the last correction (where only the
// formulas, not the earliest-instant property, are defined). 40 days covers the longest run
// (scenario_limits::max_duration, 30 days) while a clock at almost twice the rate stays within
// 64-bit picoseconds (2^63 ps = 106.75 days); beyond it the local time itself overflows.
TEST(local_clock, conversions_agree_with_the_defining_formulas) {
    std::uint64_t x = 0x9e3779b97f4a7c15ULL;   // xorshift: a fixed, reproducible sequence
    const auto next = [&] {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return x;
    };
    for (std::int64_t ppb : {-999'999'999LL, -200'000LL, -7'777LL, -1LL, 1LL, 3LL, 50'000LL, 999'999'999LL}) {
        local_clock c(ppb);
        const ps_t base_sim = 123'456'789'012;
        const ps_t step = -4'321'987;
        c.correct(base_sim, step);
        // base_local after the correction, from the formula itself.
        const __int128 before = static_cast<__int128>(base_sim) * (1'000'000'000 + ppb) / 1'000'000'000;
        const ps_t base_local = static_cast<ps_t>(before) + step;
        for (int i = 0; i < 20000; ++i) {
            const ps_t span = static_cast<ps_t>(next() % (40ULL * 86400 * ps_per_s)) >> (next() % 40);
            const ps_t sim = (next() & 1) ? base_sim + span : base_sim - span;
            const __int128 e = sim - base_sim;
            const ps_t expect = base_local + static_cast<ps_t>(e * (1'000'000'000 + ppb) / 1'000'000'000);
            ASSERT_EQ(c.local_at(sim), expect) << ppb << " " << sim;
            // sim_at: q = ceil((local - base_local) * 1e9 / rate), then the first instant at
            // which the formula reaches `local`; the earliest such instant after the correction.
            const ps_t local = expect + static_cast<ps_t>(next() % 3) - 1;
            const __int128 num = static_cast<__int128>(local - base_local) * 1'000'000'000;
            const __int128 rate = 1'000'000'000 + ppb;
            __int128 q = num / rate;
            if (q * rate < num) ++q;
            ps_t want = base_sim + static_cast<ps_t>(q);
            const auto formula = [&](ps_t t) {
                return base_local + static_cast<ps_t>(static_cast<__int128>(t - base_sim) * rate / 1'000'000'000);
            };
            while (formula(want) < local) ++want;
            const ps_t t = c.sim_at(local);
            ASSERT_EQ(t, want) << ppb << " " << local;
            if (t > base_sim) {
                ASSERT_GE(c.local_at(t), local) << ppb << " " << local;
                ASSERT_LT(c.local_at(t - 1), local) << ppb << " " << local;
            }
        }
    }
}

// tte_device::serve_actions relies on it: at sim_at(l) the local time is l or less than
// reach_slack() past it, for every drift the loader accepts, every tick, before and after a
// correction (where sim_at steps to the first instant). Checked against local_at itself.
TEST(local_clock, the_local_time_at_sim_at_is_within_the_reach_slack) {
    std::uint64_t x = 0x2545f4914f6cdd1dULL;
    const auto next = [&] {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        return x;
    };
    for (std::int64_t ppb : {-999'999'999LL, -500'000'000LL, -200'000LL, -1LL, 0LL, 1LL, 50'000LL, 500'000'000LL, 999'999'999LL}) {
        for (ps_t tick : {ps_t{1}, ps_t{3}, ps_t{1000}, ps_t{40'000}}) {
            local_clock c(ppb, tick);
            c.correct(7 * ps_per_ms, -12'345);
            ps_t widest = 0;
            for (int i = 0; i < 5000; ++i) {
                const ps_t local = 6 * ps_per_ms + static_cast<ps_t>(next() % (3 * ps_per_ms));
                const ps_t t = c.sim_at(local);
                const ps_t over = c.local_at(t) - local;
                ASSERT_GE(over, 0) << ppb << " " << tick << " " << local;
                ASSERT_LT(over, c.reach_slack()) << ppb << " " << tick << " " << local;
                widest = std::max(widest, over);
            }
            // The bound is not loose by orders of magnitude: with ticks, a tick's worth is reached.
            if (tick > 1) {
                EXPECT_GE(widest, tick / 2) << ppb << " " << tick;
            }
        }
    }
}

} // namespace
} // namespace tte
