// Permanence function and transparent-clock units (as6802.md §2.2, §3.2, §3.3, §8 "Permanence").
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "ttethernet/sync/permanence.h"

namespace tte {
namespace {

constexpr ps_t t = 80 * ps_per_ns;

TEST(permanence_pit, waits_the_rest_of_max_transmission_delay) {
    // Received at 1000 ns after 240 ns under way, mtd 609 ticks = 48.72 us:
    // permanent at 1000 + (48720 - 240) ns.
    EXPECT_EQ(permanence_pit(1000 * ps_per_ns, 240 * ps_per_ns, 609 * t), (1000 + 48720 - 240) * ps_per_ns);
    EXPECT_EQ(permanence_pit(5, 0, 0), 5);
}

TEST(transparent_clock_units, are_two_to_the_minus_16_ns) {
    EXPECT_EQ(tc_units_from_ps(1000), 65536u);   // 1 ns
    EXPECT_EQ(tc_ps_from_units(65536), 1000);
    EXPECT_EQ(tc_units_from_ps(125), 8192u);     // 125 ps = 8192 units exactly
    EXPECT_EQ(tc_units_from_ps(1), 66u);         // 65.536 -> 66
    EXPECT_EQ(tc_units_from_ps(0), 0u);
    EXPECT_EQ(tc_units_from_ps(-5), 0u);         // no negative delays
    // 5.76 us + 0.96 us + 240 ns (C4 link: 72 bytes, IFG, cable) = 6960 ns
    EXPECT_EQ(tc_units_from_ps(6960 * ps_per_ns), 6960u * 65536u);
}

TEST(transparent_clock_units, round_to_nearest) {
    // 111 ps = 7274.496 units -> 7274; 112 ps = 7340.032 -> 7340; 63 ps = 4128.768 -> 4129
    EXPECT_EQ(tc_units_from_ps(111), 7274u);
    EXPECT_EQ(tc_units_from_ps(112), 7340u);
    EXPECT_EQ(tc_units_from_ps(63), 4129u);
    // 32768 units = 500 ps exactly; 33 units = 0.5035 ps -> 1; 32 units = 0.488 ps -> 0
    EXPECT_EQ(tc_ps_from_units(32768), 500);
    EXPECT_EQ(tc_ps_from_units(33), 1);
    EXPECT_EQ(tc_ps_from_units(32), 0);
}

TEST(transparent_clock_units, round_trip_is_exact_for_integral_ps) {
    for (ps_t ps = 0; ps <= 300'000; ++ps) ASSERT_EQ(tc_ps_from_units(tc_units_from_ps(ps)), ps) << ps;
    // Large delays too (up to ~78 h, where 2^64 units end).
    std::uint64_t s = 99;
    for (int i = 0; i < 100'000; ++i) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        const ps_t ps = static_cast<ps_t>(s % 280'000'000'000'000'000ULL);
        ASSERT_EQ(tc_ps_from_units(tc_units_from_ps(ps)), ps) << ps;
    }
}

TEST(transparent_clock_units, accumulation_over_many_hops_stays_exact) {
    // Every hop adds 5760111 ps, a value whose unit conversion errs by almost half a unit
    // (5760111 ps = 377495546.496 units).
    constexpr ps_t hop = 5'760'111;
    std::uint64_t exact = 0, naive = 0;
    ps_t sum = 0;
    for (int h = 1; h <= 10'000; ++h) {
        exact = tc_add_ps(exact, hop);
        naive += tc_units_from_ps(hop);
        sum += hop;
        ASSERT_EQ(tc_ps_from_units(exact), sum) << "after " << h << " hops";
        if (h == 130) {
            // Adding separately rounded units loses 0.496 units per hop: after 130 hops
            // 64.5 units = 0.98 ps, and the field reads one picosecond short.
            EXPECT_EQ(tc_ps_from_units(naive), sum - 1);
        }
    }
}

// A device forwarding a PCF adds its residence time plus the static delay of the outgoing
// link to the TC; the receiver sees TC = every delay since dispatch except its own.
struct hop {
    ps_t residence;   // reception (or creation) -> transmission at the sending device
    ps_t link;        // propagation + frame transmission on the outgoing link
};

struct delivery {
    ps_t receive;          // local (= global here) time at the receiver
    std::uint64_t tc;      // field as received
};

delivery travel(ps_t dispatch, const std::vector<hop>& path) {
    delivery d{dispatch, 0};
    for (const hop& h : path) {
        d.receive += h.residence + h.link;
        d.tc = tc_add_ps(d.tc, h.residence + h.link);
    }
    return d;
}

TEST(permanence_pit, is_max_transmission_delay_after_dispatch_on_every_path) {
    const ps_t mtd = 609 * t;   // 7 link traversals of 87 ticks
    const ps_t link = 87 * t;   // 84 byte times + 3 ticks cable (as6802.md §6.5)
    const std::vector<std::vector<hop>> paths = {
        {{0, link}},                                                  // SM -> CM, direct
        {{0, link}, {8 * ps_per_us, link}},                           // via one switch (8 us, C4)
        {{0, link}, {1'234'567, link}, {3 * ps_per_us + 1, link}},    // odd residence times
        {{5, 0}, {0, 1}, {7, 3}},                                     // pathological tiny delays
        {{0, link}, {0, link}, {0, link}, {0, link}, {0, link}, {0, link}, {0, link}},   // = mtd exactly
    };
    const ps_t dispatch = 12'345'678'901;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const delivery d = travel(dispatch, paths[i]);
        const ps_t pit = permanence_pit(d.receive, tc_ps_from_units(d.tc), mtd);
        EXPECT_EQ(pit - dispatch, mtd) << "path " << i;
    }
}

TEST(permanence_pit, restores_dispatch_spacing) {
    // Two PCFs sent 1 us apart over a slow and a fast path become permanent 1 us apart.
    const ps_t mtd = 609 * t;
    const delivery slow = travel(0, {{0, 87 * t}, {20 * ps_per_us, 87 * t}});
    const delivery fast = travel(1 * ps_per_us, {{0, 87 * t}});
    const ps_t p_slow = permanence_pit(slow.receive, tc_ps_from_units(slow.tc), mtd);
    const ps_t p_fast = permanence_pit(fast.receive, tc_ps_from_units(fast.tc), mtd);
    EXPECT_GT(slow.receive, fast.receive);   // arrival order reversed ...
    EXPECT_EQ(p_fast - p_slow, 1 * ps_per_us);   // ... permanence order and spacing restored
}

} // namespace
} // namespace tte
