// Clock maths: local time as a mapping of simulation time (paper §3.1.2). Expected values by hand.
#include <gtest/gtest.h>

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

} // namespace
} // namespace tte
