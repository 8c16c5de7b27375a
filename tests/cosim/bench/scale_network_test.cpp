// The generated scale series (cosim/bench/scale_network.h): the loader accepts every size
// (its routing checks and the TT overlap check on every egress port included), the network
// has the shape and traffic the benchmark promises, and a small cascade synchronises and
// carries its traffic with no drop once it is synchronised.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "cosim/bench/scale_network.h"
#include "cosim/scenario/loader.h"
#include "tests/support/bench.h"
#include "traces/latency_stats.h"

namespace tte::test {
namespace {

cosim::scenario load(int end_systems) {
    cosim::scale_network_options o;
    o.end_systems = end_systems;
    o.duration = 10 * ps_per_ms;
    const cosim::load_result r = cosim::load_scenario_text(cosim::scale_network_yaml(o), "scale.yaml");
    std::string all;
    for (const auto& d : r.errors) all += d.to_string() + "\n";
    if (!r.ok()) ADD_FAILURE() << all;
    return r.ok() ? *r.value : cosim::scenario{};
}

int leaf_of(const std::string& es) { return std::stoi(es.substr(2)) / 16; }

TEST(scale_network, every_size_loads_with_the_promised_shape_and_traffic) {
    for (int n : {16, 128, 1024}) {
        SCOPED_TRACE(n);
        const cosim::scenario s = load(n);
        const int leaves = n / 16;
        const int sms = std::min(leaves, 32);
        ASSERT_EQ(s.network.devices.size(), static_cast<std::size_t>(n + leaves + 1));
        // One link per end system, one per leaf to the core, and the extra homes of the SMs.
        EXPECT_EQ(s.network.links.size(), static_cast<std::size_t>(n + leaves + (leaves - sms)));
        std::map<std::string, int> sm_links;   // leaf -> SMs linked to it
        int sm_count = 0;
        for (const auto& d : s.network.devices) {
            if (d.kind == cosim::device_kind::switch_device)
                EXPECT_EQ(d.sync, d.name == "core" ? sync_role_kind::none : sync_role_kind::cm) << d.name;
            else
                sm_count += d.sync == sync_role_kind::sm;
        }
        EXPECT_EQ(sm_count, sms);
        for (const auto& l : s.network.links) {
            const cosim::device_config* a = s.find_device(l.a);
            if (a->sync == sync_role_kind::sm) ++sm_links[l.b];
        }
        EXPECT_EQ(sm_links.size(), static_cast<std::size_t>(leaves));   // every leaf has its SM
        for (const auto& [leaf, count] : sm_links) EXPECT_EQ(count, 1) << leaf;

        // 4 TT and 2 RC VLs per end system, TT inside its leaf, TT periods 1, 2, 5, 10 ms.
        std::map<std::string, int> tt_from, rc_from;
        int rc_over_core = 0;
        std::set<ps_t> periods;
        for (const auto& vl : s.network.virtual_links) {
            ASSERT_EQ(vl.routes.size(), 1u);
            const auto& r = vl.routes.front();
            const bool over_core = std::find(r.begin(), r.end(), "core") != r.end();
            if (vl.cls == traffic_class::tt) {
                ++tt_from[vl.from];
                periods.insert(vl.period);
                EXPECT_FALSE(over_core) << vl.id;
                EXPECT_EQ(leaf_of(vl.from), leaf_of(r.back())) << vl.id;
            } else {
                ++rc_from[vl.from];
                rc_over_core += over_core;
            }
        }
        EXPECT_EQ(periods, (std::set<ps_t>{ps_per_ms, 2 * ps_per_ms, 5 * ps_per_ms, 10 * ps_per_ms}));
        EXPECT_EQ(tt_from.size(), static_cast<std::size_t>(n));
        EXPECT_EQ(rc_from.size(), static_cast<std::size_t>(n));
        for (const auto& [es, k] : tt_from) EXPECT_EQ(k, 4) << es;
        for (const auto& [es, k] : rc_from) EXPECT_EQ(k, 2) << es;
        // One RC VL of every end system and the BE flows of the odd ones cross the core
        // (with a single leaf there is no other leaf to reach).
        EXPECT_EQ(rc_over_core, leaves > 1 ? n : 0);
        ASSERT_EQ(s.network.best_effort.size(), static_cast<std::size_t>(n));
        int be_remote = 0;
        for (const auto& f : s.network.best_effort) {
            be_remote += leaf_of(f.from) != leaf_of(f.to);
            // 30 % of 100 Mbit/s with 1518 B frames: (8 + 1518 + 12) B * 8 / 30 Mbit/s.
            EXPECT_EQ(f.interval.min, (8 + 1518 + 12) * 8 * ps_per_s / 30'000'000) << f.from;
            EXPECT_EQ(f.interval.min, f.interval.max);
        }
        EXPECT_EQ(be_remote, leaves > 1 ? n / 2 : 0);
    }
}

TEST(scale_network, unsupported_sizes_are_rejected) {
    for (int n : {0, 8, 17, 4096}) {
        cosim::scale_network_options o;
        o.end_systems = n;
        EXPECT_THROW(cosim::scale_network_yaml(o), std::invalid_argument) << n;
    }
}

// 32 end systems, two leaf clusters joined by the core: every device synchronises and stays
// STABLE, no frame is lost after start-up, and the core relays no CM's PCF to the other CM.
TEST(scale_network, two_leaf_cascade_synchronises_and_loses_nothing) {
    cosim::scale_network_options o;
    o.end_systems = 32;
    o.duration = 60 * ps_per_ms;
    bench b(cosim::scale_network_yaml(o));
    b.run();
    const int core = b.device("core");
    for (std::size_t d = 0; d < b.top().device_count(); ++d) {
        const sync_role* r = b.top().device(d).role();
        if (static_cast<int>(d) == core) {
            EXPECT_EQ(r, nullptr);
            continue;
        }
        ASSERT_NE(r, nullptr) << d;
        EXPECT_EQ(r->state(), sync_state::stable) << b.scenario().network.devices[d].name;
    }
    EXPECT_TRUE(b.rec.sent_by(static_cast<std::uint16_t>(core), traffic_class::pcf).empty());
    // Start-up (listen, coldstart, 3 stable cycles) is over by 10 ms; from then on nothing drops.
    for (const auto& d : b.rec.drops) EXPECT_LT(d.when, 10 * ps_per_ms) << to_string(d.why) << " at " << d.at.device;
    // Traffic crossed the core: BE and RC frames left it.
    EXPECT_FALSE(b.rec.sent_by(static_cast<std::uint16_t>(core), traffic_class::be).empty());
    EXPECT_FALSE(b.rec.sent_by(static_cast<std::uint16_t>(core), traffic_class::rc).empty());
    EXPECT_GT(b.stats->delivered(traffic_class::tt), 0u);
}

} // namespace
} // namespace tte::test
