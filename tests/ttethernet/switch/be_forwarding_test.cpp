// BE forwarding in a switch: static tables computed from the topology never flood;
// learning floods until the destination has sent once. Three end systems on one switch,
// a sends BE to b only.
#include <gtest/gtest.h>

#include "tests/support/bench.h"

namespace tte {
namespace {

const char* const three_hosts = R"(
name: be_forwarding
duration: 10 ms
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch, forwarding: learning }
  links:
    - { ends: [a, sw], delay: 100 ns }
    - { ends: [b, sw], delay: 100 ns }
    - { ends: [c, sw], delay: 100 ns }
  best_effort:
    - { from: a, to: b, size: 100 B, interval: 1 ms }
    - { from: b, to: a, size: 100 B, interval: 1 ms, start: 5 ms }
)";

TEST(be_forwarding, static_tables_deliver_only_to_the_destination_port) {
    cosim::load_options o;
    o.overrides = {{"network.devices.sw.forwarding", "static"}};
    test::bench b(three_hosts, o);
    b.run();
    const auto sw = static_cast<std::uint16_t>(b.device("sw"));
    // a -> b every 1 ms from 0 (10 frames), b -> a from 5 ms (5 frames): nothing goes to c.
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::be).size(), 10u);
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("a")), traffic_class::be).size(), 5u);
    EXPECT_EQ(b.rec.sent_by(sw, traffic_class::be).size(), 15u);
    EXPECT_TRUE(b.rec.drops.empty());
}

TEST(be_forwarding, learning_floods_until_the_destination_is_known) {
    test::bench b(three_hosts);
    b.run();
    const auto c = static_cast<std::uint16_t>(b.device("c"));
    // b is unknown until it sends at 5 ms: the five a -> b frames at 0 .. 4 ms are flooded
    // to c as well, which drops them as not addressed to it; afterwards only b gets them.
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::be).size(), 10u);
    std::size_t dropped_at_c = 0;
    for (const auto& d : b.rec.drops) {
        EXPECT_EQ(d.at.device, c);
        EXPECT_EQ(d.why, drop_reason::not_addressed);
        EXPECT_LT(d.seq, 5u);
        ++dropped_at_c;
    }
    EXPECT_EQ(dropped_at_c, 5u);
    // a was learned from its first frame, so b's replies are never flooded.
    EXPECT_EQ(b.rec.sent_by(static_cast<std::uint16_t>(b.device("sw")), traffic_class::be).size(), 10u + 5u + 5u);
}

} // namespace
} // namespace tte
