// End-to-end TT delay over one switch, to the picosecond, against values worked out by hand:
// latency = wire(S) at the sender + propagation + switch latency + wire(S) at the switch + propagation,
// wire(S) = (S + 8 B preamble/SFD) * 8 / rate.
#include <gtest/gtest.h>

#include "tests/support/bench.h"

namespace tte {
namespace {

const char* const one_hop = R"(
name: one_hop
duration: 20 ms
network:
  rate: 100 Mbit/s
  cluster_cycle: 1 ms
  devices:
    - { name: a, kind: end_system }
    - { name: sw, kind: switch }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, sw], length: 20 m }
    - { ends: [sw, b], length: 10 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: [b], period: 1 ms, offset: 100 us, size: 64 B }
)";

struct delay_case {
    const char* rate;
    const char* size;
    ps_t expected_latency;
};

void check_every_frame(const delay_case& c) {
    cosim::load_options o;
    o.overrides = {{"network.rate", c.rate}, {"network.virtual_links.10.size", c.size}};
    test::bench b(one_hop, o);
    b.run();
    const auto got = b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::tt, 10);
    ASSERT_EQ(got.size(), 20u);   // one per 1 ms period in 20 ms
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].source_tx, static_cast<ps_t>(k) * ps_per_ms + 100 * ps_per_us) << "frame " << k;
        EXPECT_EQ(got[k].when - got[k].source_tx, c.expected_latency) << "frame " << k;
    }
    EXPECT_EQ(b.stats->total_dropped(), 0u);
}

// 64 B at 100 Mbit/s: 72 B * 80 ns = 5.76 us per hop; 5.76 + 0.1 + 8 + 5.76 + 0.05 = 19.67 us.
TEST(one_hop_delay, tt_64_bytes_at_100_mbps) { check_every_frame({"100 Mbit/s", "64 B", 19'670'000}); }
// 1518 B at 100 Mbit/s: 1526 B * 80 ns = 122.08 us; 122.08 + 0.1 + 8 + 122.08 + 0.05 = 252.31 us.
TEST(one_hop_delay, tt_1518_bytes_at_100_mbps) { check_every_frame({"100 Mbit/s", "1518 B", 252'310'000}); }
// 64 B at 1 Gbit/s: 72 B * 8 ns = 0.576 us; 0.576 + 0.1 + 8 + 0.576 + 0.05 = 9.302 us.
TEST(one_hop_delay, tt_64_bytes_at_1_gbps) { check_every_frame({"1 Gbit/s", "64 B", 9'302'000}); }
// 100 B at 10 Mbit/s: 108 B * 800 ns = 86.4 us; 86.4 + 0.1 + 8 + 86.4 + 0.05 = 180.95 us.
TEST(one_hop_delay, tt_100_bytes_at_10_mbps) { check_every_frame({"10 Mbit/s", "100 B", 180'950'000}); }

TEST(one_hop_delay, switch_sends_at_the_derived_schedule) {
    test::bench b(one_hop);
    b.run();
    // Switch send = window end (= arrival with perfect clocks) + 8 us = 100 + 5.76 + 0.1 + 8 = 113.86 us.
    const auto sw_tx = b.rec.sent_by(static_cast<std::uint16_t>(b.device("sw")), traffic_class::tt, 10);
    ASSERT_EQ(sw_tx.size(), 20u);
    for (std::size_t k = 0; k < sw_tx.size(); ++k)
        EXPECT_EQ(sw_tx[k].first_bit, static_cast<ps_t>(k) * ps_per_ms + 113'860'000) << "frame " << k;
}

} // namespace
} // namespace tte
