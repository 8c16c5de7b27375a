// What a run reports without traces and what a device-scoped observer sees: frame-hops are
// counted at the ports whatever is attached, and attach(o, device) passes o exactly the
// hooks of that device.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "cosim/elab/simulation.h"
#include "cosim/scenario/loader.h"
#include "tests/support/bench.h"
#include "tests/support/test_paths.h"
#include "traces/drop_log.h"
#include "traces/latency_stats.h"
#include "traces/pcap_writer.h"
#include "traces/sync_trace.h"

namespace tte::test {
namespace {

const char* const line = R"(
name: line
duration: 20 ms
network:
  devices:
    - { name: a, kind: end_system }
    - { name: s, kind: switch }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, s], length: 10 m }
    - { ends: [s, b], length: 10 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: b, period: 1 ms, offset: 100 us, size: 64 B }
    - { id: 11, class: RC, from: b, to: a, bag: 500 us, size: 128 B }
  best_effort:
    - { from: a, to: b, size: 1518 B, interval: 250 us }
)";

// Frames started in 20 ms, by hand: TT at 0.1 + k ms (k = 0..19), RC every 500 us from 0
// (40), BE every 250 us from 0 (80), each over two hops. The last of each leaves the switch
// before 20 ms: TT at 19.1 ms + 5.76 us wire + 50 ns + 8 us latency, RC at 19.5 ms + 10.88 us
// + 50 ns + 8 us, BE at 19.75 ms + 122.08 us + 50 ns + 8 us = 19.880 ms (timely block only
// delays the BE frames due at whole milliseconds, to 106.72 us after them).
TEST(observers, frame_hops_are_counted_without_any_observer) {
    cosim::load_result r = cosim::load_scenario_text(line, "line.yaml");
    ASSERT_TRUE(r.ok());
    cosim::scenario s = *r.value;
    cosim::run_options ro;
    ro.reports = false;   // nothing attached at all
    cosim::simulation sim(s, ro);
    std::ostream quiet(nullptr);
    const cosim::run_report rep = sim.run(quiet);
    EXPECT_EQ(sim.stats(), nullptr);
    EXPECT_EQ(sim.sync(), nullptr);
    EXPECT_EQ(rep.frame_hops, 2u * (20 + 40 + 80));
}

TEST(observers, a_device_scoped_observer_sees_only_its_device) {
    bench b(line);
    recorder at_switch;
    const auto s = static_cast<std::uint16_t>(b.device("s"));
    b.top().attach(&at_switch, s);
    b.run();
    ASSERT_FALSE(at_switch.transmits.empty());
    for (const auto& t : at_switch.transmits) EXPECT_EQ(t.at.device, s);
    EXPECT_TRUE(at_switch.deliveries.empty());   // deliveries happen at end systems
    // It saw every transmission of the switch that the global recorder saw, and nothing else.
    std::size_t of_switch = 0;
    for (const auto& t : b.rec.transmits) of_switch += t.at.device == s;
    EXPECT_EQ(at_switch.transmits.size(), of_switch);
    EXPECT_EQ(b.top().frame_hops(), b.rec.transmits.size());
}

// The reports are final classes, so that a device's hub calls each only for the hooks it
// implements (hooks_of); a hook a report adds is found by the same rule.
TEST(observers, the_reports_are_called_for_the_hooks_they_implement) {
    static_assert(hooks_of<traces::latency_stats>() == (hook::transmit | hook::abort | hook::drop | hook::deliver));
    static_assert(hooks_of<traces::drop_log>() == (hook::drop | hook::abort));
    static_assert(hooks_of<traces::sync_trace>() == (hook::sync_state | hook::clock_step));
    static_assert(hooks_of<traces::pcap_capture>() ==
                  (hook::transmit | hook::abort | hook::receive | hook::corrupt | hook::drop | hook::deliver));
    SUCCEED();
}

// Through attach(): an observer of a final class that implements receptions only, beside the
// recorder (so the device's hook goes through a hub), sees every reception the recorder sees.
struct receptions_only final : network_observer {
    std::size_t count = 0;
    void on_receive(port_id, const frame&, ps_t, ps_t) override { ++count; }
};

TEST(observers, an_observer_attached_for_its_hooks_still_sees_every_one_of_them) {
    bench b(line);
    receptions_only r;
    b.top().attach(&r);
    b.run();
    // Every frame-hop of the first test ends in a reception within the 20 ms but the last BE
    // frame's second hop: it leaves the switch at 19.880 ms and its last bit arrives 122.08 us
    // later, after the end.
    EXPECT_EQ(b.rec.transmits.size(), 2u * (20 + 40 + 80));
    EXPECT_EQ(r.count, 2u * (20 + 40 + 80) - 1);
}

// A capture's reorder horizon is the longest frame's wire time on the slowest port it
// captures (a reception is reported at its last bit): a switch with only gigabit links holds
// a tenth of what the network's slowest link would make it hold. By hand: 1518 B plus 8 B of
// preamble and SFD are 12,208 bits, 122.08 us at 100 Mbit/s and 12.208 us at 1 Gbit/s.
TEST(observers, a_capture_waits_for_the_slowest_frame_of_its_own_ports) {
    bench b(R"(
name: rates
duration: 1 ms
network:
  devices:
    - { name: a, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, s1], length: 10 m }
    - { ends: [s1, s2], length: 10 m, rate: 1 Gbit/s }
    - { ends: [s2, b], length: 10 m, rate: 1 Gbit/s }
)");
    const auto dev = [&](const char* n) { return static_cast<std::uint16_t>(b.device(n)); };
    const auto port_to = [&](const char* d, const char* peer) {
        const auto& ports = b.top().names().devices[dev(d)].ports;
        for (std::size_t p = 0; p < ports.size(); ++p)
            if (ports[p].peer == peer) return std::optional<std::uint16_t>(static_cast<std::uint16_t>(p));
        return std::optional<std::uint16_t>();
    };
    constexpr ps_t slow = 122'080 * ps_per_ns, fast = 12'208 * ps_per_ns;
    EXPECT_EQ(b.top().longest_frame_time(dev("a"), std::nullopt), slow);
    EXPECT_EQ(b.top().longest_frame_time(dev("s1"), std::nullopt), slow);
    EXPECT_EQ(b.top().longest_frame_time(dev("s1"), port_to("s1", "s2")), fast);
    EXPECT_EQ(b.top().longest_frame_time(dev("s2"), std::nullopt), fast);
    EXPECT_EQ(b.top().longest_frame_time(dev("b"), port_to("b", "s2")), fast);
}

} // namespace
} // namespace tte::test
