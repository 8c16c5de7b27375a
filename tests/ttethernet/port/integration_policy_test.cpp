// How TT traffic meets best effort at an egress port (as6802.md §6.4), under full load:
// two senders each offer 100 % BE towards one receiver, and one TT VL shares the path.
// Expected bounds are worked out by hand from the wire times at 100 Mbit/s:
//   64 B TT frame: 72 B * 80 ns = 5.76 us on the wire;
//   1518 B BE frame incl. IFG: (8 + 1518 + 12) B * 80 ns = 123.04 us;
//   IFG: 12 B * 80 ns = 0.96 us.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "tests/support/bench.h"

namespace tte {
namespace {

const char* const loaded = R"(
name: loaded
duration: 50 ms
network:
  rate: 100 Mbit/s
  cluster_cycle: 1 ms
  devices:
    - { name: a, kind: end_system }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, sw], length: 20 m }
    - { ends: [c, sw], length: 20 m }
    - { ends: [sw, b], length: 10 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: [b], period: 1 ms, offset: 100 us, size: 64 B }
  best_effort:
    - { from: a, to: b, size: 1518 B, load: 100 % }
    - { from: c, to: b, size: 1518 B, load: 100 % }
)";

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;
constexpr ps_t max_be_slot = 123'040 * ns;
constexpr ps_t ifg = 960 * ns;

test::bench make(const char* policy) {
    cosim::load_options o;
    o.overrides = {{"network.policy", policy}};
    return test::bench(loaded, o);
}

// Delay of each TT transmission of `dev` after its scheduled instant k*1 ms + `scheduled`.
std::vector<ps_t> tt_lateness(const test::bench& b, const std::string& dev, ps_t scheduled) {
    std::vector<ps_t> out;
    const auto tx = b.rec.sent_by(static_cast<std::uint16_t>(b.device(dev)), traffic_class::tt, 10);
    for (std::size_t k = 0; k < tx.size(); ++k) out.push_back(tx[k].first_bit - (static_cast<ps_t>(k) * ps_per_ms + scheduled));
    return out;
}

// Fraction of the run during which `dev` transmitted BE (frame + IFG) on its port to `peer`.
double be_utilisation(const test::bench& b, const std::string& dev) {
    ps_t busy = 0;
    for (const auto& t : b.rec.sent_by(static_cast<std::uint16_t>(b.device(dev)), traffic_class::be))
        busy += frame_slot_time(t.size, 100'000'000);
    return static_cast<double>(busy) / static_cast<double>(b.scenario().duration);
}

TEST(integration_policy, timely_block_keeps_tt_latency_constant_under_full_be_load) {
    test::bench b = make("timely_block");
    b.run();
    // Same as without load: 5.76 + 0.1 + 8 + 5.76 + 0.05 = 19.67 us, for all 50 frames.
    const auto got = b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::tt, 10);
    ASSERT_EQ(got.size(), 50u);
    for (const auto& r : got) EXPECT_EQ(r.when - r.source_tx, 19'670 * ns);
    for (ps_t late : tt_lateness(b, "a", 100 * us)) EXPECT_EQ(late, 0);
    for (ps_t late : tt_lateness(b, "sw", 113'860 * ns)) EXPECT_EQ(late, 0);
    // The load is real: BE keeps the switch's port to b busy nearly all the time (the TT slot
    // and the gap that timely block leaves before it cost at most 2 x 123.04 us per 1 ms).
    EXPECT_GT(be_utilisation(b, "sw"), 0.75);
    EXPECT_GT(b.stats->delivered(traffic_class::be), 300u);
}

TEST(integration_policy, shuffling_delays_tt_by_at_most_one_maximum_frame) {
    test::bench b = make("shuffling");
    b.run();
    // Derived schedule with shuffling: switch window end = 105.86 + 123.04 us, send 8 us later.
    const ps_t sw_send = 105'860 * ns + max_be_slot + 8 * us;   // 236.9 us
    bool some_delay = false;
    for (const char* dev : {"a", "sw"}) {
        const auto late = tt_lateness(b, dev, std::string(dev) == "a" ? 100 * us : sw_send);
        ASSERT_EQ(late.size(), 50u) << dev;
        for (ps_t l : late) {
            EXPECT_GE(l, 0) << dev;
            EXPECT_LT(l, max_be_slot) << dev;
            some_delay |= l > 0;
        }
    }
    EXPECT_TRUE(some_delay) << "BE never delayed TT: the load did not reach the TT send instants";
    EXPECT_EQ(b.rec.delivered_to(static_cast<std::uint16_t>(b.device("b")), traffic_class::tt, 10).size(), 50u);
    EXPECT_EQ(b.stats->dropped(traffic_class::tt, drop_reason::tt_outside_window), 0u);
    EXPECT_GT(be_utilisation(b, "sw"), 0.85);
}

TEST(integration_policy, preemption_aborts_be_and_sends_it_again_whole) {
    test::bench b = make("preemption");
    b.run();
    // Derived schedule with preemption: the window allows one IFG: send = 105.86 + 0.96 + 8 us.
    const ps_t sw_send = 105'860 * ns + ifg + 8 * us;
    for (const char* dev : {"a", "sw"}) {
        const auto late = tt_lateness(b, dev, std::string(dev) == "a" ? 100 * us : sw_send);
        ASSERT_EQ(late.size(), 50u) << dev;
        for (ps_t l : late) {
            EXPECT_GE(l, 0) << dev;
            EXPECT_LE(l, ifg) << dev;   // either the port was idle, or the cut frame's IFG
        }
    }
    ASSERT_FALSE(b.rec.aborts.empty());
    // Every aborted BE frame goes out again later from the same port, whole.
    for (const auto& a : b.rec.aborts) {
        EXPECT_EQ(a.cls, traffic_class::be);
        bool resent = false;
        for (const auto& t : b.rec.transmits)
            if (t.at.device == a.at.device && t.at.port == a.at.port && t.vl == a.vl && t.seq == a.seq &&
                t.first_bit > a.first_bit)
                resent = true;
        EXPECT_TRUE(resent) << "BE flow " << a.vl << " seq " << a.seq;
    }
    EXPECT_GT(be_utilisation(b, "sw"), 0.85);
}

// Several TT reservations per cycle at one port (the port finds the next one by a search over
// them): five VLs whose gaps at the switch's port to b are 180.24, 114.24, 224.24, 244.24 and
// 294.24 us (offsets 100, 286, 406, 636, 886 us; 5.76 us each). Under full BE load, every
// idle time of the port must be a BE frame that would not have ended before the next TT
// frame: a BE frame follows the frame before it one IFG later, and a TT frame comes at most
// one BE slot (123.04 us) after the frame before it ended. A search that finds a later
// reservation than the next lets BE run into a TT slot (the TT frame is late); one that finds
// a reservation already over blocks BE in a gap where it fits.
TEST(integration_policy, timely_block_finds_the_next_of_several_reservations) {
    std::string text = loaded;
    const std::string one_vl = "    - { id: 10, class: TT, from: a, to: [b], period: 1 ms, offset: 100 us, size: 64 B }\n";
    const auto at = text.find(one_vl);
    ASSERT_NE(at, std::string::npos);
    const std::vector<ps_t> offsets = {100 * us, 286 * us, 406 * us, 636 * us, 886 * us};
    std::string vls;
    for (std::size_t i = 0; i < offsets.size(); ++i)
        vls += "    - { id: " + std::to_string(10 + i) + ", class: TT, from: a, to: [b], period: 1 ms, offset: " +
               std::to_string(offsets[i] / us) + " us, size: 64 B }\n";
    text.replace(at, one_vl.size(), vls);
    cosim::load_options o;
    o.overrides = {{"network.policy", "timely_block"}, {"duration", "20 ms"}};
    test::bench b(text.c_str(), o);
    b.run();
    const auto sw = static_cast<std::uint16_t>(b.device("sw"));
    for (std::size_t i = 0; i < offsets.size(); ++i) {
        const auto tx = b.rec.sent_by(sw, traffic_class::tt, static_cast<int>(10 + i));
        ASSERT_EQ(tx.size(), 20u) << "VL " << 10 + i;
        for (std::size_t k = 0; k < tx.size(); ++k)   // 5.76 + 0.1 + 8 us after the offset, never later
            EXPECT_EQ(tx[k].first_bit, static_cast<ps_t>(k) * ps_per_ms + offsets[i] + 13'860 * ns) << "VL " << 10 + i;
    }
    // The switch's port to b (the one TT leaves by; BE to b, never learnt, is also flooded
    // towards the other sender).
    std::vector<test::recorder::tx> all = b.rec.sent_by(sw, traffic_class::tt);
    const std::uint16_t to_b = all.front().at.port;
    std::size_t be = 0;
    for (const auto& t : b.rec.sent_by(sw, traffic_class::be))
        if (t.at.port == to_b) {
            all.push_back(t);
            ++be;
        }
    std::sort(all.begin(), all.end(), [](const auto& x, const auto& y) { return x.first_bit < y.first_bit; });
    ASSERT_GT(be, 60u);   // four or five per cycle
    std::size_t tt_after_idle = 0;
    for (std::size_t k = 1; k < all.size(); ++k) {
        if (all[k - 1].first_bit < ps_per_ms) continue;   // the first BE frames are still on their way
        const ps_t free_from = all[k - 1].last_bit + ifg;
        if (all[k].cls == traffic_class::be) {
            EXPECT_EQ(all[k].first_bit, free_from) << "BE frame " << all[k].seq << " waited though the port was free";
        } else {
            EXPECT_GE(all[k].first_bit, free_from);
            EXPECT_LT(all[k].first_bit - free_from, max_be_slot) << "the port idled though a BE frame fit before TT";
            tt_after_idle += all[k].first_bit > free_from;
        }
    }
    EXPECT_GT(tt_after_idle, 50u);   // BE was blocked before most TT frames (the load is real)
}

} // namespace
} // namespace tte
