// The host's software latency in the end system: frames of the listed classes leave the
// controller latency(size) after the host hands them over, frames of other classes do not
// wait, and TT frames delayed this way are still accepted downstream (the plan includes it).
#include <gtest/gtest.h>

#include "tests/support/bench.h"

namespace tte::test {
namespace {

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;

// sender -- sw -- receiver, 100 Mbit/s, 10 m. TT VL 10 (124 B, offset 100 us, period 1 ms),
// RC VL 20 (64 B every 1 ms from 300 us), BE flow 0 (200 B every 1 ms from 500 us).
std::string scenario(const std::string& classes) {
    return R"(name: t
duration: 5 ms
network:
  rate: 100 Mbit/s
  switch_latency: 8 us
  devices:
    - { name: sender, kind: end_system,
        software_latency: { base: 40 us, per_byte: 10 ns, steps: [ { above: 123 B, add: 90 us } ], classes: )" +
           classes + R"( } }
    - { name: sw, kind: switch }
    - { name: receiver, kind: end_system }
  links:
    - { ends: [sender, sw], length: 10 m }
    - { ends: [sw, receiver], length: 10 m }
  virtual_links:
    - { id: 10, class: TT, from: sender, to: receiver, size: 124 B, period: 1 ms, offset: 100 us }
    - { id: 20, class: RC, from: sender, to: receiver, size: 64 B, bag: 1 ms, jitter: 100 us, interval: 1 ms, start: 300 us }
  best_effort:
    - { from: sender, to: receiver, size: 200 B, interval: 1 ms, start: 500 us }
traces: { pcap: [] }
)";
}

// latency(S) = 40 us + 10 ns x S (+ 90 us above 123 B), computed by hand:
constexpr ps_t tt_latency = 40 * us + 1240 * ns + 90 * us;   // 124 B
constexpr ps_t rc_latency = 40 * us + 640 * ns;              // 64 B
constexpr ps_t be_latency = 40 * us + 2000 * ns + 90 * us;   // 200 B

TEST(EndSystemSoftwareLatency, ListedClassesLeaveLatencyAfterTheHandOver) {
    bench b(scenario("[TT, RC, BE]"));
    b.run();
    const auto s = static_cast<std::uint16_t>(b.device("sender"));
    const auto r = static_cast<std::uint16_t>(b.device("receiver"));
    const auto tt = b.rec.sent_by(s, traffic_class::tt, 10);
    const auto rc = b.rec.sent_by(s, traffic_class::rc, 20);
    const auto be = b.rec.sent_by(s, traffic_class::be, 0);
    ASSERT_EQ(tt.size(), 5u);
    ASSERT_EQ(rc.size(), 5u);
    ASSERT_EQ(be.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        const ps_t period = static_cast<ps_t>(k) * 1000 * us;
        EXPECT_EQ(tt[k].first_bit, 100 * us + period + tt_latency) << k;
        EXPECT_EQ(rc[k].first_bit, 300 * us + period + rc_latency) << k;
        EXPECT_EQ(be[k].first_bit, 500 * us + period + be_latency) << k;
    }
    // The TT frames pass the switch's window (planned at offset + latency): all delivered,
    // with the network latency of the formula, 2 x (132 B x 80 ns + 50 ns) + 8 us.
    const auto got = b.rec.delivered_to(r, traffic_class::tt, 10);
    ASSERT_EQ(got.size(), 5u);
    for (const auto& d : got) EXPECT_EQ(d.when - d.source_tx, 2 * (10560 * ns + 50 * ns) + 8 * us);
    EXPECT_TRUE(b.rec.drops.empty());
}

TEST(EndSystemSoftwareLatency, UnlistedClassesDoNotWait) {
    bench b(scenario("[RC]"));
    b.run();
    const auto s = static_cast<std::uint16_t>(b.device("sender"));
    const auto tt = b.rec.sent_by(s, traffic_class::tt, 10);
    const auto rc = b.rec.sent_by(s, traffic_class::rc, 20);
    const auto be = b.rec.sent_by(s, traffic_class::be, 0);
    ASSERT_FALSE(tt.empty());
    ASSERT_FALSE(rc.empty());
    ASSERT_FALSE(be.empty());
    EXPECT_EQ(tt[0].first_bit, 100 * us);
    EXPECT_EQ(rc[0].first_bit, 300 * us + rc_latency);
    EXPECT_EQ(be[0].first_bit, 500 * us);
}

} // namespace
} // namespace tte::test
