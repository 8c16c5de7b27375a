// RC shaping (at most one frame per BAG per VL, as6802.md §6.3) at the sender and again at
// the switch egress, with an application that produces four times faster than its BAG.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/support/bench.h"

namespace tte {
namespace {

constexpr ps_t us = ps_per_us;

// a -- sw -- b at 100 Mbit/s over 100 ns links, up to the list of VLs (`network` adds keys).
std::string a_sw_b(const std::string& name, const std::string& duration, const std::string& network = "") {
    return "name: " + name + "\nduration: " + duration + "\nnetwork:\n  rate: 100 Mbit/s\n" + network + R"(  devices:
    - { name: a, kind: end_system }
    - { name: sw, kind: switch }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, sw], delay: 100 ns }
    - { ends: [sw, b], delay: 100 ns }
  virtual_links:
)";
}

std::string scenario_text(bool with_be) {
    std::string s = a_sw_b("rc_shaping", "19.9 ms", "  rc_queue: 4\n") +
                    "    - { id: 20, class: RC, from: a, to: [b], bag: 1 ms, jitter: 0 s, interval: 250 us, size: 200 B }\n";
    if (with_be) s += "  best_effort:\n    - { from: a, to: b, size: 1518 B, load: 100 % }\n";
    return s;
}

std::vector<ps_t> gaps(const std::vector<test::recorder::tx>& tx) {
    std::vector<ps_t> g;
    for (std::size_t i = 1; i < tx.size(); ++i) g.push_back(tx[i].first_bit - tx[i - 1].first_bit);
    return g;
}

TEST(rc_shaping, backlogged_vl_leaves_sender_and_switch_exactly_one_bag_apart) {
    test::bench b(scenario_text(false));
    b.run();
    const auto from_a = b.rec.sent_by(static_cast<std::uint16_t>(b.device("a")), traffic_class::rc, 20);
    const auto from_sw = b.rec.sent_by(static_cast<std::uint16_t>(b.device("sw")), traffic_class::rc, 20);
    // Produced at 0, 250, 500 ... us; sent at 0, 1, 2 ... 19 ms: 20 frames in 19.9 ms.
    ASSERT_EQ(from_a.size(), 20u);
    for (std::size_t i = 0; i < from_a.size(); ++i) EXPECT_EQ(from_a[i].first_bit, static_cast<ps_t>(i) * ps_per_ms);
    for (ps_t g : gaps(from_sw)) EXPECT_EQ(g, ps_per_ms);
    // 80 produced (0 .. 19.75 ms), 20 sent. The queue of 4 is full from 1.25 ms on: drops at
    // 1.5 and 1.75 ms, then 3 of every 4 productions per ms for k = 2 .. 19: 2 + 18 * 3 = 56
    // (whichever of production and send runs first when they fall on the same instant).
    EXPECT_EQ(b.stats->dropped(traffic_class::rc, drop_reason::queue_full), 56u);
    EXPECT_EQ(b.stats->dropped(traffic_class::rc, drop_reason::rc_policing), 0u);
}

// A port that holds only RC frames still inside their BAG wakes once per frame, at the
// eligibility instant, not also at the end of each transmission to find nothing it may send
// (same frames, same instants: the test above). a's frames start at 0, 1, ... 19 ms: the one
// at 0 from its production, the 19 others from a wake-up each.
TEST(rc_shaping, a_port_waiting_for_the_bag_wakes_once_per_frame) {
    test::bench b(scenario_text(false));
    b.run();
    const auto from_a = b.rec.sent_by(static_cast<std::uint16_t>(b.device("a")), traffic_class::rc, 20);
    ASSERT_EQ(from_a.size(), 20u);
    egress_port& port = b.top().device(static_cast<std::size_t>(b.device("a"))).port(0);
    EXPECT_EQ(port.transmissions(), 20u);
    EXPECT_EQ(port.activations(), 19u);   // was 38: 19 more at the ends of transmissions
}

TEST(rc_shaping, gaps_never_shrink_below_the_bag_when_best_effort_competes) {
    test::bench b(scenario_text(true));
    b.run();
    const auto from_a = b.rec.sent_by(static_cast<std::uint16_t>(b.device("a")), traffic_class::rc, 20);
    const auto from_sw = b.rec.sent_by(static_cast<std::uint16_t>(b.device("sw")), traffic_class::rc, 20);
    ASSERT_GE(from_a.size(), 17u);
    bool some_later = false;
    for (const auto& tx : {from_a, from_sw})
        for (ps_t g : gaps(tx)) {
            EXPECT_GE(g, ps_per_ms);
            // RC outranks BE: it waits at most for one BE frame in progress (123.04 us).
            EXPECT_LT(g, ps_per_ms + 2 * 123'040 * ps_per_ns);
            some_later |= g > ps_per_ms;
        }
    EXPECT_TRUE(some_later) << "BE never delayed RC: the competing load is missing";
    // Receiver policing (BAG - jitter = 1 ms) accepts every frame the switch shaped.
    EXPECT_EQ(b.stats->dropped(traffic_class::rc, drop_reason::rc_policing), 0u);
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::rc, 20).size(),
              from_sw.size());
}

// 70 RC VLs on one port (more queues than one 64-bit word of the port's waiting set).
// VL 100 + k is produced at (70 - k) ns, so VL 169 comes first and VL 100 last; VLs 100..105
// have priority 0, the rest priority 1. VL 169 starts on an idle port at once; every other
// frame waits and leaves by (priority, arrival): 105, 104 .. 100, then 168, 167 .. 106,
// back to back one 64 B slot apart: (64 + 8 preamble + 12 IFG) B x 80 ns = 6.72 us.
TEST(rc_shaping, arbitration_over_many_queues_takes_priority_then_arrival) {
    std::string s = a_sw_b("rc_many", "500 us");
    for (int k = 0; k < 70; ++k)
        s += "    - { id: " + std::to_string(100 + k) + ", class: RC, from: a, to: [b], bag: 1 ms, jitter: 0 s, size: 64 B, start: " +
             std::to_string(70 - k) + " ns, priority: " + (k < 6 ? "0" : "1") + " }\n";
    test::bench b(s);
    b.run();
    std::vector<test::recorder::tx> sent = b.rec.sent_by(static_cast<std::uint16_t>(b.device("a")), traffic_class::rc);
    ASSERT_EQ(sent.size(), 70u);
    std::sort(sent.begin(), sent.end(), [](const auto& x, const auto& y) { return x.first_bit < y.first_bit; });
    std::vector<int> expected{169};
    for (int vl = 105; vl >= 100; --vl) expected.push_back(vl);
    for (int vl = 168; vl >= 106; --vl) expected.push_back(vl);
    for (std::size_t i = 0; i < sent.size(); ++i) {
        EXPECT_EQ(sent[i].vl, expected[i]) << "frame " << i;
        if (i > 0) {
            EXPECT_EQ(sent[i].first_bit - sent[i - 1].first_bit, 6'720 * ps_per_ns) << "frame " << i;
        }
    }
}

} // namespace
} // namespace tte
