// Scenario loader: the reference scenarios load with the right typed values; every kind of
// error is reported with file, line, column and key path, all of them in one pass; --set
// overrides; and no input, however broken, makes the loader throw or crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cosim/scenario/loader.h"
#include "cosim/scenario/tt_plan.h"
#include "tests/support/test_paths.h"

namespace tte::cosim {
namespace {

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string all_errors(const load_result& r) {
    std::string out;
    for (const diagnostic& d : r.errors) out += d.to_string() + "\n";
    return out;
}

load_result load(const std::string& yaml, const load_options& options = {}) {
    return load_scenario_text(yaml, "test.yaml", options);
}

// True if some diagnostic, printed without its file name, starts with `prefix`
// ("LINE:COLUMN: path: message start").
bool has_error(const load_result& r, const std::string& prefix) {
    return std::any_of(r.errors.begin(), r.errors.end(), [&](const diagnostic& d) {
        return d.to_string().compare(0, d.file.size() + 1 + prefix.size(), d.file + ":" + prefix) == 0;
    });
}

// "LINE:COLUMN" of the first `needle` on line `line` (1-based) of `text`: positions for the
// expectations found by plain text search, independently of the loader.
std::string loc(const std::string& text, int line, const std::string& needle) {
    std::istringstream in(text);
    std::string l;
    for (int i = 0; i < line; ++i) std::getline(in, l);
    const std::size_t col = l.find(needle);
    EXPECT_NE(col, std::string::npos) << "'" << needle << "' not on line " << line << ": " << l;
    return std::to_string(line) + ":" + std::to_string(col + 1);
}

#define EXPECT_ERROR(result, prefix) EXPECT_TRUE(has_error(result, prefix)) << "want: " << (prefix) << "\ngot:\n" << all_errors(result)

const virtual_link_config& vl_by_id(const scenario& s, std::uint16_t id) {
    for (const auto& vl : s.network.virtual_links)
        if (vl.id == id) return vl;
    ADD_FAILURE() << "no VL " << id;
    static virtual_link_config none;
    return none;
}

// A small valid network to which tests append pieces: a, b, c around switch sw.
const std::string base = R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [c, sw], length: 1 m }
)";

// ------------------------------------------------------------------ reference scenarios

class Star : public ::testing::Test {
  protected:
    void SetUp() override {
        result_ = load_scenario_file(test::source_path("topologies/star.yaml"));
        ASSERT_TRUE(result_.ok()) << all_errors(result_);
    }
    const scenario& s() const { return *result_.value; }
    load_result result_;
};

TEST_F(Star, TopLevelAndNetworkSettings) {
    EXPECT_EQ(s().name, "star");
    EXPECT_EQ(s().file, test::source_path("topologies/star.yaml"));
    EXPECT_EQ(s().duration, 100 * ps_per_s);
    EXPECT_EQ(s().seed, 1u);
    const network_config& n = s().network;
    EXPECT_EQ(n.rate_bps, 100'000'000u);
    EXPECT_EQ(n.ct.marker, 0x03040506u);
    EXPECT_EQ(n.ct.mask, 0xffffffffu);
    EXPECT_EQ(n.cluster_cycle, 10 * ps_per_ms);
    EXPECT_EQ(n.integration_cycle, 10 * ps_per_ms);
    EXPECT_EQ(n.precision, 0);
    EXPECT_EQ(n.switch_latency, 8 * us);
    EXPECT_EQ(n.policy, egress_policy::timely_block);
    EXPECT_EQ(n.timely_block_margin, 400 * ns);
    EXPECT_EQ(n.rc_queue_frames, 10u);
    EXPECT_EQ(n.be_queue_frames, 256u);
}

TEST_F(Star, Devices) {
    const auto& d = s().network.devices;
    ASSERT_EQ(d.size(), 4u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(d[i].name, "node" + std::to_string(i + 1));
        EXPECT_EQ(d[i].kind, device_kind::end_system);
        EXPECT_EQ(d[i].mac, mac_address::from_u64(0x0A0000000001ULL + i));
        EXPECT_EQ(d[i].policy, egress_policy::timely_block);
        EXPECT_EQ(d[i].timely_block_margin, 400 * ns);
        EXPECT_EQ(d[i].rc_queue_frames, 10u);
    }
    EXPECT_EQ(d[3].name, "switch1");
    EXPECT_EQ(d[3].kind, device_kind::switch_device);
    EXPECT_EQ(d[3].technology_latency, 8 * us);
    EXPECT_EQ(d[3].forwarding, be_forwarding::learning);
    EXPECT_EQ(s().find_device("switch1"), &d[3]);
    EXPECT_EQ(s().device_index("node2"), 1);
    EXPECT_EQ(s().device_index("nosuch"), -1);
    EXPECT_EQ(s().find_device("nosuch"), nullptr);
    // Positions point into the file (the flow map of each device).
    EXPECT_GT(d[0].pos.line, 1);
    EXPECT_EQ(d[1].pos.line, d[0].pos.line + 1);
}

TEST_F(Star, LinksPropagationFromLength) {
    const auto& l = s().network.links;
    ASSERT_EQ(l.size(), 3u);
    EXPECT_EQ(l[0].a, "node1");
    EXPECT_EQ(l[0].b, "switch1");
    EXPECT_EQ(l[0].propagation, 100 * ns);   // 20 m
    EXPECT_EQ(l[1].propagation, 50 * ns);    // 10 m
    EXPECT_EQ(l[2].propagation, 25 * ns);    // 5 m
    for (const auto& link : l) EXPECT_EQ(link.rate_bps, 100'000'000u);
}

TEST_F(Star, TimeTriggeredVirtualLinks) {
    const auto& vl100 = vl_by_id(s(), 100);
    EXPECT_EQ(vl100.cls, traffic_class::tt);
    EXPECT_EQ(vl100.from, "node1");
    EXPECT_EQ(vl100.to, (std::vector<std::string>{"node2", "node3"}));
    EXPECT_EQ(vl100.routes, (std::vector<std::vector<std::string>>{{"node1", "switch1", "node2"},
                                                                   {"node1", "switch1", "node3"}}));
    EXPECT_EQ(vl100.size, 64u);
    EXPECT_EQ(vl100.period, 5 * ps_per_ms);
    EXPECT_EQ(vl100.offset, 1000 * us);
    ASSERT_EQ(vl100.schedule.size(), 3u);
    const tt_hop_override& sw = vl100.schedule.at("switch1");
    EXPECT_EQ(*sw.window_start, 995'120 * ns);
    EXPECT_EQ(*sw.window_end, 1'015'120 * ns);
    EXPECT_EQ(*sw.send, 1'024'960 * ns);
    EXPECT_EQ(*vl100.schedule.at("node2").window_start, 1020 * us);
    EXPECT_EQ(*vl100.schedule.at("node3").window_end, 1040 * us);
    EXPECT_FALSE(vl100.schedule.at("node3").send);

    const auto& vl102 = vl_by_id(s(), 102);
    EXPECT_EQ(vl102.to, (std::vector<std::string>{"node2"}));
    EXPECT_EQ(vl102.period, 10 * ps_per_ms);
    // CoRE4INET's period 1 starts 1 ms into the cycle: its times are shifted by 1 ms here.
    EXPECT_EQ(vl102.offset, 2025 * us);
    EXPECT_EQ(*vl102.schedule.at("switch1").window_start, 2'020'120 * ns);
    EXPECT_EQ(*vl102.schedule.at("switch1").window_end, 2'040'120 * ns);
    EXPECT_EQ(*vl102.schedule.at("switch1").send, 2'049'960 * ns);
    EXPECT_EQ(*vl102.schedule.at("node2").window_start, 2045 * us);
    EXPECT_EQ(*vl102.schedule.at("node2").window_end, 2065 * us);
}

TEST_F(Star, RateConstrainedVirtualLink) {
    const auto& vl = vl_by_id(s(), 101);
    EXPECT_EQ(vl.cls, traffic_class::rc);
    EXPECT_EQ(vl.from, "node2");
    EXPECT_EQ(vl.to, (std::vector<std::string>{"node3"}));
    EXPECT_EQ(vl.routes, (std::vector<std::vector<std::string>>{{"node2", "switch1", "node3"}}));
    EXPECT_EQ(vl.bag, 900 * us);
    EXPECT_EQ(vl.jitter, 20 * us);
    EXPECT_EQ(vl.bag - vl.jitter, 880 * us);   // the policing gap of the reference
    EXPECT_EQ(vl.interval, 1 * ps_per_ms);
    EXPECT_EQ(vl.start, 0);
    EXPECT_EQ(vl.priority, 0);
    EXPECT_EQ(vl.size, 64u);
}

TEST_F(Star, BestEffortAndTraces) {
    const auto& be = s().network.best_effort;
    ASSERT_EQ(be.size(), 3u);
    const std::vector<std::pair<std::string, std::string>> ends{{"node1", "node2"}, {"node2", "node3"}, {"node3", "node1"}};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(be[i].from, ends[i].first);
        EXPECT_EQ(be[i].to, ends[i].second);
        EXPECT_EQ(be[i].name, ends[i].first + "->" + ends[i].second);
        EXPECT_EQ(be[i].size, 1518u);
        EXPECT_EQ(be[i].interval.min, 200 * us);
        EXPECT_EQ(be[i].interval.max, 500 * us);
        EXPECT_EQ(be[i].start, 0);
    }
    EXPECT_EQ(s().traces.pcap, (std::vector<std::string>{"switch1", "node1"}));
    EXPECT_EQ(s().traces.snaplen, 128u);
    EXPECT_TRUE(s().traces.stats);
}

TEST_F(Star, PlanMatchesTheReferenceTiming) {
    const auto plan = plan_tt(s());
    ASSERT_EQ(plan.size(), 2u);
    const tt_vl_plan& p100 = plan[0];
    EXPECT_EQ(p100.id, 100);
    ASSERT_EQ(p100.hops.size(), 3u);
    EXPECT_EQ(p100.hops[0].send, 1000 * us);
    EXPECT_EQ(p100.hops[0].arrival, 1'005'860 * ns);   // 5.76 us on the wire + 100 ns
    EXPECT_EQ(p100.hops[1].send, 1'024'960 * ns);      // the switch's scheduled send
    EXPECT_EQ(p100.hops[1].send - p100.hops[0].send, 24'960 * ns);
    EXPECT_TRUE(find_tt_conflicts(s(), plan).empty());
    // Every arrival lies in its receive window.
    for (const auto& p : plan)
        for (const auto& h : p.hops) {
            EXPECT_GE(h.arrival, h.window_start) << p.id << " " << h.device << "->" << h.next;
            EXPECT_LE(h.arrival, h.window_end) << p.id << " " << h.device << "->" << h.next;
        }
}

TEST(TwoNodeLoop, NodesRtosAndTasks) {
    const auto r = load_scenario_file(test::source_path("topologies/two_node_loop.yaml"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    ASSERT_EQ(s.nodes.size(), 2u);
    const node_config& a = s.nodes[0];
    EXPECT_EQ(a.device, "a");
    EXPECT_EQ(a.scheduler, node_scheduler::fixed_priority);
    EXPECT_EQ(a.context_switch, 5 * ps_per_us);
    EXPECT_EQ(a.scheduling_overhead, 2 * ps_per_us);
    EXPECT_EQ(a.clock, node_clock::synchronised);
    ASSERT_EQ(a.tasks.size(), 1u);
    const node_task_config& t = a.tasks[0];
    EXPECT_EQ(t.name, "producer");
    EXPECT_EQ(t.component, "counter");
    EXPECT_EQ(t.period, ps_per_ms);
    EXPECT_EQ(t.offset, 0);
    EXPECT_EQ(t.wcet, 100 * ps_per_us);
    EXPECT_EQ(t.bcet, 0);
    EXPECT_EQ(t.deadline, 0);   // = the period
    EXPECT_EQ(t.priority, 1);
    EXPECT_EQ(t.sends, std::vector<std::uint16_t>{200});
    EXPECT_TRUE(t.reads.empty());
    const node_config& b = s.nodes[1];
    EXPECT_EQ(b.device, "b");
    ASSERT_EQ(b.tasks.size(), 1u);
    EXPECT_EQ(b.tasks[0].offset, 300 * ps_per_us);
    EXPECT_EQ(b.tasks[0].reads, std::vector<std::uint16_t>{200});
}

TEST(Nodes, IndependentClockDriftEdfAndDefaults) {
    const std::string y = R"(name: n
duration: 10 ms
network:
  devices: [ { name: a, kind: end_system }, { name: b, kind: end_system } ]
  links: [ { ends: [a, b], length: 1 m } ]
nodes:
  a:
    rtos: { scheduler: edf, clock: independent, drift: -20 ppm }
    tasks: [ { name: t, period: 2 ms, offset: 1 ms, wcet: 1 ms, bcet: 500 us, deadline: 1500 us } ]
)";
    const auto r = load_scenario_text(y, "n.yaml");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const node_config& n = r.value->nodes.at(0);
    EXPECT_EQ(n.scheduler, node_scheduler::edf);
    EXPECT_EQ(n.clock, node_clock::independent);
    EXPECT_DOUBLE_EQ(n.drift_ppm, -20.0);
    EXPECT_EQ(n.context_switch, 0);
    const node_task_config& t = n.tasks.at(0);
    EXPECT_EQ(t.priority, 0);
    EXPECT_EQ(t.bcet, 500 * ps_per_us);
    EXPECT_EQ(t.deadline, 1500 * ps_per_us);
    EXPECT_TRUE(t.component.empty());
}

TEST(Nodes, UtilisationOfExactlyOneIsAccepted) {
    const std::string y = R"(name: n
duration: 10 ms
network:
  cluster_cycle: 6 ms
  devices: [ { name: a, kind: end_system }, { name: b, kind: end_system } ]
  links: [ { ends: [a, b], length: 1 m } ]
nodes:
  a:
    tasks: [ { name: x, period: 2 ms, wcet: 1 ms }, { name: y, period: 3 ms, wcet: 1 ms }, { name: z, period: 6 ms, wcet: 1 ms } ]
)";
    const auto ok = load_scenario_text(y, "n.yaml");
    EXPECT_TRUE(ok.ok()) << all_errors(ok);   // 1/2 + 1/3 + 1/6 = 1 exactly
    load_options o;
    o.overrides = {{"nodes.a.tasks[2].wcet", "1000001 ns"}};
    const auto bad = load_scenario_text(y, "n.yaml", o);
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(all_errors(bad).find("utilisation of 1.000"), std::string::npos) << all_errors(bad);
}

TEST(DelayVsSize, LoadsWithDerivedTiming) {
    const auto r = load_scenario_file(test::source_path("topologies/delay_vs_size.yaml"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_EQ(s.duration, ps_per_s);
    ASSERT_EQ(s.network.devices.size(), 3u);
    EXPECT_EQ(s.network.devices[2].mac.to_string(), "0A-00-00-00-00-03");   // default MAC by index
    const auto& vl = vl_by_id(s, 10);
    EXPECT_EQ(vl.period, ps_per_ms);
    EXPECT_EQ(vl.size, 64u);
    EXPECT_EQ(vl.routes, (std::vector<std::vector<std::string>>{{"sender", "switch1", "receiver"}}));
    EXPECT_EQ(s.network.cluster_cycle, ps_per_ms);   // lcm of the one period
    ASSERT_EQ(s.network.best_effort.size(), 1u);
    // 100 % load: back-to-back 1518 B frames, 1538 byte times each.
    EXPECT_EQ(s.network.best_effort[0].interval.min, 1538 * 80 * ns);
    EXPECT_EQ(s.network.best_effort[0].interval.max, 1538 * 80 * ns);
}

TEST(DelayVsSize, SizeSweepByOverride) {
    for (const char* size : {"64 B", "512 B", "1518 B"}) {
        load_options o;
        o.overrides = {{"network.virtual_links.10.size", size}};
        const auto r = load_scenario_file(test::source_path("topologies/delay_vs_size.yaml"), o);
        ASSERT_TRUE(r.ok()) << size << "\n" << all_errors(r);
        EXPECT_EQ(std::to_string(vl_by_id(*r.value, 10).size) + " B", size);
    }
}


// ------------------------------------------------------------------ synchronisation scenarios

class SyncMedium : public ::testing::Test {
  protected:
    void SetUp() override {
        result_ = load_scenario_file(test::source_path("topologies/sync_medium.yaml"));
        ASSERT_TRUE(result_.ok()) << all_errors(result_);
    }
    const scenario& s() const { return *result_.value; }
    const sync_params& p() const { return s().network.sync.params; }
    load_result result_;
};

constexpr ps_t tick = 80 * ns;

TEST_F(SyncMedium, RolesAndMembershipBits) {
    const auto& d = s().network.devices;
    ASSERT_EQ(d.size(), 9u);
    for (std::uint32_t i = 0; i < 6; ++i) {
        EXPECT_EQ(d[i].name, "sm" + std::to_string(i + 1));
        EXPECT_EQ(d[i].sync, sync_role_kind::sm);
        EXPECT_EQ(d[i].sm_bit, i);
    }
    EXPECT_EQ(s().find_device("sc1")->sync, sync_role_kind::sc);
    EXPECT_EQ(s().find_device("cm1")->sync, sync_role_kind::cm);
    EXPECT_EQ(s().find_device("cm2")->sync, sync_role_kind::cm);
    for (const auto& dv : d) {
        EXPECT_FALSE(dv.drift_ppm) << dv.name;
        EXPECT_EQ(dv.power_on, 0) << dv.name;
    }
}

TEST_F(SyncMedium, DualChannelLinks) {
    const auto& l = s().network.links;
    ASSERT_EQ(l.size(), 14u);
    for (const auto& link : l) {
        EXPECT_EQ(link.propagation, 240 * ns);
        EXPECT_EQ(link.rate_bps, 100'000'000u);
    }
    for (const char* es : {"sm1", "sm2", "sm3", "sm4", "sm5", "sm6", "sc1"}) {
        int to_cm1 = 0, to_cm2 = 0;
        for (const auto& link : l) {
            to_cm1 += (link.a == es && link.b == "cm1");
            to_cm2 += (link.a == es && link.b == "cm2");
        }
        EXPECT_EQ(to_cm1, 1) << es;
        EXPECT_EQ(to_cm2, 1) << es;
    }
}

TEST_F(SyncMedium, Clock) {
    const clock_config& c = s().network.clock;
    EXPECT_EQ(c.min_ppm, 5.0);
    EXPECT_EQ(c.max_ppm, 50.0);
    EXPECT_EQ(c.tick, tick);
    EXPECT_EQ(c.walk_every, ps_per_ms);
    EXPECT_EQ(c.walk_step_ppm, 1.0);
    EXPECT_EQ(c.walk_max_ppm, 50.0);
}

TEST_F(SyncMedium, ConfiguredSyncParametersInTicks) {
    const sync_config& c = s().network.sync;
    EXPECT_TRUE(c.enabled);
    EXPECT_GT(c.pos.line, 0);
    EXPECT_EQ(p().precision, 80 * tick);   // from network.precision
    EXPECT_EQ(p().max_transmission_delay, 609 * tick);
    EXPECT_EQ(p().observation_window, 80 * tick);
    EXPECT_EQ(p().faulty_sms, 0u);
    EXPECT_EQ(p().calculation_overhead, 5 * tick);
    EXPECT_EQ(p().cm_hardware_delay, 0);
    EXPECT_EQ(p().mode, integrity::standard);
    EXPECT_EQ(p().rule5, five_input_rule::midpoint_p2_p4);
    EXPECT_EQ(p().sync_domain, 2);
    EXPECT_EQ(p().sync_priority, 4);
    EXPECT_EQ(p().num_stable_cycles, 3u);
    EXPECT_EQ(p().num_unstable_cycles, 0u);
    EXPECT_TRUE(p().relative_clique_detection);
    EXPECT_EQ(p().sm_listen_timeout, 12500 * tick);
    EXPECT_EQ(p().cm_listen_timeout, 12500 * tick);
    EXPECT_EQ(p().sm_coldstart_timeout, 12500 * tick);
    EXPECT_EQ(p().sm_restart_timeout, 12500 * tick);
    EXPECT_EQ(p().sm_restart_timeout_sync, 12500 * tick);
    EXPECT_EQ(p().sm_restart_timeout_async, 12500 * tick);
    EXPECT_EQ(p().cm_restart_timeout, 12500 * tick);
    EXPECT_EQ(p().cs_offset, 1548 * tick);
    EXPECT_EQ(p().ca_offset, 3400 * tick);
    EXPECT_EQ(p().cm_ca_enabled_timeout, 3092 * tick);
    EXPECT_EQ(p().cm_wait_4_in_timeout, 4944 * tick);
    EXPECT_EQ(p().tick, tick);
    EXPECT_EQ(c.pcf_ct_id, 0xfffe);
    EXPECT_EQ(c.tt_dispatch_states, (std::vector<sync_state>{sync_state::sync, sync_state::stable}));
}

TEST_F(SyncMedium, TopologyDerivedAndLeftToDerive) {
    EXPECT_EQ(p().int_cycle_duration, 12500 * tick);
    EXPECT_EQ(p().max_integration_cycles, 10u);
    EXPECT_EQ(p().cluster_cycle(), s().network.cluster_cycle);
    EXPECT_EQ(p().max_pcf_membership, 6u);
    // Not in the file: 0, for derive_sync_params.
    for (ps_t v : {p().dispatch_delay, p().compression_master_delay, p().acceptance_window, p().clock_corr_delay,
                   p().sm_dispatch_pit, p().cm_scheduled_pit, p().cm_clock_corr_pit, p().cm_sync_eval_pit,
                   p().smc_scheduled_receive_pit, p().smc_sync_eval_pit, p().smc_clock_corr_pit, p().ca_round_trip,
                   p().ca_acceptance_window})
        EXPECT_EQ(v, 0);
}

TEST_F(SyncMedium, EveryThresholdIsTheNumberOfSms) {
    const sync_thresholds& t = p().thresholds;
    for (std::uint32_t v :
         {t.sm_integrate_to_sync, t.sm_integrate_to_wait, t.sm_unsync_to_sync, t.sm_unsync_to_tentative,
          t.sm_tentative_to_sync, t.sm_tentative_sync_sync, t.sm_tentative_sync_async, t.sm_sync_sync, t.sm_sync_async,
          t.sm_stable_sync, t.sm_stable_async, t.sm_wait_async, t.cm_integrate_to_sync, t.cm_integrate_to_wait,
          t.cm_unsync_to_sync, t.cm_unsync_to_tentative, t.cm_wait_sync, t.cm_tentative_to_sync,
          t.cm_tentative_sync_sync, t.cm_tentative_sync_async, t.cm_sync_sync, t.cm_sync_async, t.cm_stable_sync,
          t.cm_stable_async, t.sc_integrate_to_sync, t.sc_sync_sync, t.sc_sync_async, t.sc_stable_sync,
          t.sc_stable_async})
        EXPECT_EQ(v, 6u);
}

TEST_F(SyncMedium, TimeTriggeredVlAndTraces) {
    const auto& vl = vl_by_id(s(), 10);
    EXPECT_EQ(vl.routes, (std::vector<std::vector<std::string>>{{"sm1", "cm1", "sc1"}}));
    EXPECT_EQ(vl.period, ps_per_ms);
    EXPECT_EQ(vl.offset, 500 * us);
    const auto plan = plan_tt(s());
    ASSERT_EQ(plan.size(), 1u);
    EXPECT_TRUE(find_tt_conflicts(s(), plan).empty());
    EXPECT_EQ(s().traces.pcap, (std::vector<std::string>{"cm1"}));
    EXPECT_TRUE(s().traces.sync);
    EXPECT_TRUE(s().faults.empty());
    EXPECT_EQ(s().duration, 2 * ps_per_s);
}

TEST(SyncClique, PartitionFaultsAndCliqueThresholds) {
    const auto r = load_scenario_file(test::source_path("topologies/sync_clique.yaml"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    ASSERT_EQ(s.faults.size(), 6u);
    const std::vector<std::pair<std::string, std::string>> down{{"sm1", "cm2"}, {"sm2", "cm2"}, {"sm3", "cm2"},
                                                                {"sm4", "cm2"}, {"sm5", "cm1"}, {"sm6", "cm1"}};
    for (std::size_t i = 0; i < down.size(); ++i) {
        const fault_config& f = s.faults[i];
        EXPECT_EQ(f.what, fault_config::kind::link_down);
        EXPECT_EQ(f.at, 0);
        EXPECT_EQ(f.until, 30 * ps_per_ms);
        EXPECT_EQ(std::make_pair(f.a, f.b), down[i]);
        EXPECT_TRUE(f.device.empty());
        EXPECT_GT(f.pos.line, 0);
    }
    const sync_thresholds& t = s.network.sync.params.thresholds;
    // A clique of 2 runs on its own; only one of >= 3 is joined or counts as a clique.
    EXPECT_EQ(t.sm_sync_sync, 2u);
    EXPECT_EQ(t.sm_stable_sync, 2u);
    EXPECT_EQ(t.sm_stable_async, 3u);
    EXPECT_EQ(t.sm_integrate_to_sync, 3u);
    EXPECT_EQ(t.cm_stable_async, 3u);
    EXPECT_EQ(t.sc_integrate_to_sync, 3u);
    EXPECT_EQ(s.network.sync.params.max_pcf_membership, 6u);
    EXPECT_EQ(s.network.clock.walk_every, 0);   // no walk given
    EXPECT_EQ(s.traces.pcap, (std::vector<std::string>{"cm1", "cm2"}));
}

// ------------------------------------------------------------------ defaults

TEST(Defaults, FilledFromTheNetworkLevel) {
    const auto r = load(base + R"(  switch_latency: 3 us
  policy: shuffling
  timely_block_margin: 1 us
  be_queue: 32
  rc_queue: 4
  virtual_links:
    - { id: 0x10, class: TT, from: a, to: b, size: 100 B, period: 2 ms }
    - { id: 17, class: TT, from: a, to: c, size: 100 B, period: 3 ms, offset: 1.5 ms }
    - { id: 18, class: RC, from: b, to: [a, c], size: 64 B, bag: 2 ms }
  best_effort:
    - { from: a, to: b, size: 64 B, interval: 1 ms }
    - { from: a, to: b, size: 64 B, load: 50 % }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_EQ(s.seed, 1u);
    EXPECT_EQ(s.network.rate_bps, 100'000'000u);
    EXPECT_EQ(s.network.ct.marker, 0x03040506u);
    EXPECT_EQ(s.network.ct.mask, 0xffffffffu);
    EXPECT_EQ(s.network.cluster_cycle, 6 * ps_per_ms);   // lcm(2 ms, 3 ms)
    EXPECT_EQ(s.network.integration_cycle, 6 * ps_per_ms);
    for (const auto& d : s.network.devices) {
        EXPECT_EQ(d.policy, egress_policy::shuffling);
        EXPECT_EQ(d.timely_block_margin, 1 * us);
        EXPECT_EQ(d.be_queue_frames, 32u);
        EXPECT_EQ(d.rc_queue_frames, 4u);
    }
    // Network settings apply even though they come after the devices in the file.
    EXPECT_EQ(s.find_device("sw")->technology_latency, 3 * us);
    EXPECT_EQ(s.find_device("a")->mac.to_string(), "0A-00-00-00-00-01");
    EXPECT_EQ(s.find_device("sw")->mac.to_string(), "0A-00-00-00-00-04");
    EXPECT_EQ(s.network.links[0].rate_bps, 100'000'000u);
    const auto& tt16 = vl_by_id(s, 16);
    EXPECT_EQ(tt16.offset, 0);
    EXPECT_TRUE(tt16.schedule.empty());
    const auto& rc = vl_by_id(s, 18);
    EXPECT_EQ(rc.jitter, 0);
    EXPECT_EQ(rc.interval, 2 * ps_per_ms);   // = bag
    EXPECT_EQ(rc.priority, 0);
    EXPECT_EQ(rc.routes.size(), 2u);
    EXPECT_EQ(s.network.best_effort[0].name, "a->b");
    EXPECT_EQ(s.network.best_effort[1].name, "a->b#2");
    EXPECT_EQ(s.network.best_effort[0].interval.min, ps_per_ms);
    EXPECT_EQ(s.network.best_effort[1].interval.min, 2 * 84 * 80 * ns);   // 50 % of 64 B slots
    EXPECT_TRUE(s.traces.pcap.empty());
    EXPECT_TRUE(s.traces.stats);
}

TEST(Defaults, ClusterCycleWithoutTt) {
    auto r = load(base);
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.cluster_cycle, 10 * ps_per_ms);
    EXPECT_EQ(r.value->network.integration_cycle, 10 * ps_per_ms);
    r = load(base + "  integration_cycle: 1 ms\n");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.cluster_cycle, 1 * ps_per_ms);
    EXPECT_EQ(r.value->network.integration_cycle, 1 * ps_per_ms);
}

TEST(Defaults, PerDeviceSettingsOverrideTheNetwork) {
    const auto r = load(R"(name: t
duration: 1 s
network:
  rate: 1 Gbit/s
  devices:
    - { name: a, kind: end_system, policy: preemption, margin: 80 ns, be_queue: 8, rc_queue: 2, mac: "0a:00:00:00:00:99" }
    - { name: sw, kind: switch, latency: 2 us, forwarding: static, policy: shuffling }
    - { name: b, kind: end_system }
  links:
    - { ends: [a, sw], delay: 1 ns, rate: 100 Mbit/s }
    - { ends: [sw, b], length: 1.5 km }
traces: { pcap: [sw.b, a], stats: false }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    const device_config& a = *s.find_device("a");
    EXPECT_EQ(a.policy, egress_policy::preemption);
    EXPECT_EQ(a.timely_block_margin, 80 * ns);
    EXPECT_EQ(a.be_queue_frames, 8u);
    EXPECT_EQ(a.rc_queue_frames, 2u);
    EXPECT_EQ(a.mac.to_string(), "0A-00-00-00-00-99");
    const device_config& sw = *s.find_device("sw");
    EXPECT_EQ(sw.technology_latency, 2 * us);
    EXPECT_EQ(sw.forwarding, be_forwarding::static_tables);
    EXPECT_EQ(sw.policy, egress_policy::shuffling);
    EXPECT_EQ(s.find_device("b")->policy, egress_policy::timely_block);
    EXPECT_EQ(s.network.links[0].rate_bps, 100'000'000u);
    EXPECT_EQ(s.network.links[0].propagation, 1 * ns);
    EXPECT_EQ(s.network.links[1].rate_bps, 1'000'000'000u);
    EXPECT_EQ(s.network.links[1].propagation, 7'500 * ns);
    EXPECT_EQ(s.traces.pcap, (std::vector<std::string>{"sw.b", "a"}));
    EXPECT_FALSE(s.traces.stats);
}

TEST(Defaults, NoSynchronisationClocksOrFaults) {
    const auto r = load(base);
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_FALSE(s.network.sync.enabled);
    EXPECT_EQ(s.network.sync.pcf_ct_id, 0xfffe);
    EXPECT_EQ(s.network.sync.params.max_pcf_membership, 0u);
    const clock_config& c = s.network.clock;
    EXPECT_EQ(c.min_ppm, 0.0);
    EXPECT_EQ(c.max_ppm, 0.0);
    EXPECT_EQ(c.tick, 0);
    EXPECT_EQ(c.walk_every, 0);
    EXPECT_EQ(c.walk_step_ppm, 0.0);
    EXPECT_EQ(c.walk_max_ppm, 0.0);
    for (const auto& d : s.network.devices) {
        EXPECT_EQ(d.sync, sync_role_kind::none);
        EXPECT_EQ(d.sm_bit, 0u);
        EXPECT_FALSE(d.drift_ppm);
        EXPECT_EQ(d.power_on, 0);
    }
    EXPECT_TRUE(s.faults.empty());
    EXPECT_TRUE(s.traces.sync);
}

// a and b are SMs, c an SC, sw the CM.
std::string sync_net(const std::string& sync, const std::string& network_extra = "") {
    return R"(name: t
duration: 1 s
network:
  integration_cycle: 1 ms
  cluster_cycle: 4 ms
  precision: 1 us
)" + network_extra + sync + R"(  devices:
    - { name: a, kind: end_system, sync: SM }
    - { name: c, kind: end_system, sync: SC }
    - { name: b, kind: end_system, sync: SM }
    - { name: sw, kind: switch, sync: CM }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [c, sw], length: 1 m }
)";
}

TEST(Defaults, EmptySyncMapTakesEveryDefault) {
    const auto r = load(sync_net("  sync: {}\n"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const sync_config& c = r.value->network.sync;
    const sync_params& p = c.params;
    const sync_params plain;
    EXPECT_TRUE(c.enabled);
    EXPECT_EQ(c.pos.line, 7);
    EXPECT_EQ(p.precision, us);   // network.precision
    EXPECT_EQ(p.int_cycle_duration, ps_per_ms);
    EXPECT_EQ(p.max_integration_cycles, 4u);
    EXPECT_EQ(p.max_pcf_membership, 2u);
    EXPECT_EQ(p.tick, 80 * ns);
    EXPECT_EQ(p.sync_domain, plain.sync_domain);
    EXPECT_EQ(p.sync_priority, plain.sync_priority);
    EXPECT_EQ(p.num_stable_cycles, plain.num_stable_cycles);
    EXPECT_EQ(p.num_unstable_cycles, plain.num_unstable_cycles);
    EXPECT_EQ(p.relative_clique_detection, plain.relative_clique_detection);
    EXPECT_EQ(p.mode, integrity::standard);
    EXPECT_EQ(p.rule5, five_input_rule::midpoint_p2_p4);
    EXPECT_EQ(p.faulty_sms, 0u);
    for (ps_t v : {p.max_transmission_delay, p.observation_window, p.calculation_overhead, p.cm_hardware_delay,
                   p.sm_listen_timeout, p.cm_listen_timeout, p.sm_coldstart_timeout, p.sm_restart_timeout,
                   p.sm_restart_timeout_sync, p.sm_restart_timeout_async, p.cm_restart_timeout, p.cs_offset,
                   p.ca_offset, p.ca_round_trip, p.ca_acceptance_window, p.cm_ca_enabled_timeout,
                   p.cm_wait_4_in_timeout})
        EXPECT_EQ(v, 0);
    EXPECT_EQ(p.thresholds.sm_integrate_to_sync, 0u);
    EXPECT_EQ(p.thresholds.sc_stable_async, 0u);
    EXPECT_EQ(c.pcf_ct_id, 0xfffe);
    EXPECT_EQ(c.tt_dispatch_states, (std::vector<sync_state>{sync_state::sync, sync_state::stable}));
    // SM bits in list order, skipping the SC.
    EXPECT_EQ(r.value->find_device("a")->sm_bit, 0u);
    EXPECT_EQ(r.value->find_device("b")->sm_bit, 1u);
    EXPECT_EQ(r.value->find_device("c")->sync, sync_role_kind::sc);
}

TEST(Defaults, SyncTickFollowsTheClockTick) {
    const auto r = load(sync_net("  sync: {}\n", "  clock: { tick: 25 ns }\n"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.sync.params.tick, 25 * ns);
    EXPECT_EQ(r.value->network.clock.tick, 25 * ns);
    const auto given = load(sync_net("  sync: { tick: 40 ns }\n", "  clock: { tick: 25 ns }\n"));
    ASSERT_TRUE(given.ok()) << all_errors(given);
    EXPECT_EQ(given.value->network.sync.params.tick, 40 * ns);
}

TEST(Sync, EveryKeyReadsIntoItsField) {
    const auto r = load(sync_net(R"(  sync:
    precision: 2 us
    max_transmission_delay: 20 us
    observation_window: 3 us
    faulty_sms: 2
    calculation_overhead: 0 ns
    cm_hardware_delay: 100 ns
    integrity: high
    five_input_rule: median
    sync_domain: 0
    sync_priority: 255
    num_stable_cycles: 0
    num_unstable_cycles: 7
    relative_clique_detection: false
    listen_timeout: 5 ms
    cm_listen_timeout: 6 ms
    coldstart_timeout: 7 ms
    restart_timeout: 8 ms
    sm_restart_timeout_async: 9 ms
    cs_offset: 10 us
    ca_offset: 11 us
    ca_round_trip: 12 us
    ca_acceptance_window: 13 us
    cm_ca_enabled_timeout: 14 us
    cm_wait_4_in_timeout: 15 us
    tick: 10 ns
    thresholds: { sm_integrate_to_sync: 2, cm_stable_async: 1, sc_sync_sync: 2 }
    pcf_ct_id: 0x1234
    tt_dispatch: [tentative_sync, Sync, STABLE]
)"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const sync_config& c = r.value->network.sync;
    const sync_params& p = c.params;
    EXPECT_EQ(p.precision, 2 * us);   // its own, not the network's 1 us
    EXPECT_EQ(r.value->network.precision, us);
    EXPECT_EQ(p.max_transmission_delay, 20 * us);
    EXPECT_EQ(p.observation_window, 3 * us);
    EXPECT_EQ(p.faulty_sms, 2u);
    EXPECT_EQ(p.max_observation_windows(), 3u);
    EXPECT_EQ(p.calculation_overhead, 0);
    EXPECT_EQ(p.cm_hardware_delay, 100 * ns);
    EXPECT_EQ(p.mode, integrity::high);
    EXPECT_EQ(p.rule5, five_input_rule::median_p3);
    EXPECT_EQ(p.sync_domain, 0);
    EXPECT_EQ(p.sync_priority, 255);
    EXPECT_EQ(p.num_stable_cycles, 0u);
    EXPECT_EQ(p.num_unstable_cycles, 7u);
    EXPECT_FALSE(p.relative_clique_detection);
    // listen_timeout sets both, cm_listen_timeout overrides the CM's.
    EXPECT_EQ(p.sm_listen_timeout, 5 * ps_per_ms);
    EXPECT_EQ(p.cm_listen_timeout, 6 * ps_per_ms);
    EXPECT_EQ(p.sm_coldstart_timeout, 7 * ps_per_ms);
    // restart_timeout sets every restart timeout, sm_restart_timeout_async overrides one.
    EXPECT_EQ(p.sm_restart_timeout, 8 * ps_per_ms);
    EXPECT_EQ(p.sm_restart_timeout_sync, 8 * ps_per_ms);
    EXPECT_EQ(p.sm_restart_timeout_async, 9 * ps_per_ms);
    EXPECT_EQ(p.cm_restart_timeout, 8 * ps_per_ms);
    EXPECT_EQ(p.cs_offset, 10 * us);
    EXPECT_EQ(p.ca_offset, 11 * us);
    EXPECT_EQ(p.ca_round_trip, 12 * us);
    EXPECT_EQ(p.ca_acceptance_window, 13 * us);
    EXPECT_EQ(p.cm_ca_enabled_timeout, 14 * us);
    EXPECT_EQ(p.cm_wait_4_in_timeout, 15 * us);
    EXPECT_EQ(p.tick, 10 * ns);
    EXPECT_EQ(p.thresholds.sm_integrate_to_sync, 2u);
    EXPECT_EQ(p.thresholds.cm_stable_async, 1u);
    EXPECT_EQ(p.thresholds.sc_sync_sync, 2u);
    EXPECT_EQ(p.thresholds.sm_sync_sync, 0u);
    EXPECT_EQ(c.pcf_ct_id, 0x1234);
    EXPECT_EQ(c.tt_dispatch_states,
              (std::vector<sync_state>{sync_state::tentative_sync, sync_state::sync, sync_state::stable}));
}

TEST(Sync, DriftPowerOnAndClockWalk) {
    const auto r = load(R"(name: t
duration: 100 ms
network:
  clock:
    max_ppm: 200 ppm
    walk: { every: 5 ms, step: 50 ppm }
  devices:
    - { name: a, kind: end_system, drift: -12.5 ppm, power_on: 20 ms }
    - { name: b, kind: end_system, drift: 2000 ppm }
    - { name: sw, kind: switch, drift: 0.000001 ppm, power_on: 99.999 ms }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_EQ(*s.find_device("a")->drift_ppm, -12.5);
    EXPECT_EQ(s.find_device("a")->power_on, 20 * ps_per_ms);
    EXPECT_EQ(*s.find_device("b")->drift_ppm, 2000.0);   // beyond max_ppm: a faulty clock
    EXPECT_EQ(*s.find_device("sw")->drift_ppm, 1e-6);
    EXPECT_EQ(s.find_device("sw")->power_on, 99'999 * us);
    EXPECT_EQ(s.network.clock.min_ppm, 0.0);
    EXPECT_EQ(s.network.clock.max_ppm, 200.0);
    EXPECT_EQ(s.network.clock.walk_every, 5 * ps_per_ms);
    EXPECT_EQ(s.network.clock.walk_step_ppm, 50.0);
    EXPECT_EQ(s.network.clock.walk_max_ppm, 200.0);   // default: max_ppm
    EXPECT_FALSE(s.network.sync.enabled);   // drifts and clocks need no synchronisation
}

TEST(Sync, AnEndSystemMayHaveUpToFourLinks) {
    std::string y = "name: t\nduration: 1 s\nnetwork:\n  devices:\n    - { name: a, kind: end_system }\n"
                    "    - { name: b, kind: end_system }\n";
    for (int i = 1; i <= 5; ++i) y += "    - { name: s" + std::to_string(i) + ", kind: switch }\n";
    y += "  links:\n";
    for (int i = 1; i <= 4; ++i) y += "    - { ends: [a, s" + std::to_string(i) + "], length: 1 m }\n";
    y += "    - { ends: [b, s4], length: 1 m }\n";
    const auto r = load(y);
    ASSERT_TRUE(r.ok()) << all_errors(r);
    // Routes are unchanged: the shortest path, whose first hop picks the source's port.
    const std::string with_vl = y + "  virtual_links:\n    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms }\n";
    const auto v = load(with_vl);
    ASSERT_TRUE(v.ok()) << all_errors(v);
    EXPECT_EQ(vl_by_id(*v.value, 1).routes, (std::vector<std::vector<std::string>>{{"a", "s4", "b"}}));
    const std::string five = y + "    - { ends: [a, s5], length: 1 m }\n";
    const auto e = load(five);
    EXPECT_ERROR(e, loc(five, 18, "[a, s5]") + ": network.links[5].ends: end system 'a' has more than 4 links (this one "
                                               "to 's5'; the first at line 13): an end system has at most 4 ports");
    EXPECT_EQ(e.errors.size(), 1u) << all_errors(e);
}

TEST(Sync, LoadIsAShareOfTheFirstHopLink) {
    // a has a 10 Mbit/s link to s1 and a 100 Mbit/s link to s2; b is behind s2.
    const auto r = load(R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
  links:
    - { ends: [a, s1], length: 1 m, rate: 10 Mbit/s }
    - { ends: [a, s2], length: 1 m }
    - { ends: [b, s2], length: 1 m }
  best_effort:
    - { from: a, to: b, size: 64 B, load: 50 % }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.best_effort[0].interval.min, 2 * 84 * 80 * ns);   // 100 Mbit/s slots
}

TEST(Sync, ThirtyTwoSmsAtMost) {
    const auto with_sms = [](int n) {
        std::string y = "name: t\nduration: 1 s\nnetwork:\n  precision: 1 us\n  sync: {}\n  devices:\n"
                        "    - { name: cm, kind: switch, sync: CM }\n";
        for (int i = 0; i < n; ++i) y += "    - { name: sm" + std::to_string(i) + ", kind: end_system, sync: SM }\n";
        y += "  links:\n";
        for (int i = 0; i < n; ++i) y += "    - { ends: [sm" + std::to_string(i) + ", cm], length: 1 m }\n";
        return y;
    };
    const auto ok = load(with_sms(32));
    ASSERT_TRUE(ok.ok()) << all_errors(ok);
    EXPECT_EQ(ok.value->find_device("sm31")->sm_bit, 31u);
    EXPECT_EQ(ok.value->network.sync.params.max_pcf_membership, 32u);
    const std::string y = with_sms(34);
    const auto r = load(y);
    EXPECT_ERROR(r, loc(y, 40, "SM }") + ": network.devices[33].sync: more than 32 SMs ('sm32' is number 33): the PCF "
                                         "membership vector has 32 bits");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);   // said once, not for every SM beyond
}

TEST(Routes, ExplicitRoutesAreStoredInDestinationOrder) {
    const auto r = load(R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
  links:
    - { ends: [a, s1], length: 1 m }
    - { ends: [s1, s2], length: 1 m }
    - { ends: [s1, b], length: 1 m }
    - { ends: [s2, c], length: 1 m }
  virtual_links:
    - { id: 1, class: RC, from: a, to: [b, c], size: 64 B, bag: 1 ms, route: [[a, s1, s2, c], [a, s1, b]] }
    - { id: 2, class: RC, from: a, to: c, size: 64 B, bag: 1 ms, route: [a, s1, s2, c] }
    - { id: 3, class: RC, from: c, to: [a, b], size: 64 B, bag: 1 ms }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(vl_by_id(*r.value, 1).routes,
              (std::vector<std::vector<std::string>>{{"a", "s1", "b"}, {"a", "s1", "s2", "c"}}));
    EXPECT_EQ(vl_by_id(*r.value, 2).routes, (std::vector<std::vector<std::string>>{{"a", "s1", "s2", "c"}}));
    EXPECT_EQ(vl_by_id(*r.value, 3).routes,
              (std::vector<std::vector<std::string>>{{"c", "s2", "s1", "a"}, {"c", "s2", "s1", "b"}}));
}

TEST(Routes, ShortestPathPrefersFewerHopsThenFileOrder) {
    // a - s1 - s2 - b and a - s1 - s3 - s2 - b: the two-switch path wins; with two equal paths
    // (via s2 or s3 to s4), the link listed first wins.
    const auto r = load(R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
    - { name: s3, kind: switch }
    - { name: s4, kind: switch }
  links:
    - { ends: [a, s1], length: 1 m }
    - { ends: [s1, s3], length: 1 m }
    - { ends: [s1, s2], length: 1 m }
    - { ends: [s3, s4], length: 1 m }
    - { ends: [s2, s4], length: 1 m }
    - { ends: [s4, b], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(vl_by_id(*r.value, 1).routes, (std::vector<std::vector<std::string>>{{"a", "s1", "s3", "s4", "b"}}));
}

// ------------------------------------------------------------------ errors, one by one

TEST(Errors, DiagnosticFormat) {
    diagnostic d{"f.yaml", 3, 7, "network.rate", "bad"};
    EXPECT_EQ(d.to_string(), "f.yaml:3:7: network.rate: bad");
    d.line = d.column = 0;
    d.path = "--set network.rate";
    EXPECT_EQ(d.to_string(), "f.yaml: --set network.rate: bad");
    d.path = "";
    EXPECT_EQ(d.to_string(), "f.yaml: <document>: bad");
}

TEST(Errors, ErrorsCarryTheFileNameAndNoScenario) {
    const auto r = load_scenario_text("name: x\n", "some/dir/x.yaml");
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.value.has_value());
    ASSERT_FALSE(r.errors.empty());
    for (const auto& e : r.errors) EXPECT_EQ(e.file, "some/dir/x.yaml");
}

TEST(Errors, UnknownKeyInsideAVirtualLink) {
    const std::string yaml = base + R"(  virtual_links:
    - id: 1
      class: TT
      from: a
      to: b
      size: 64 B
      period: 1 ms
      ofset: 5 us
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 20, "ofset") + ": network.virtual_links[0].ofset: unknown key 'ofset' (did you mean 'offset'?)");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, DuplicateCtIdNamesTheFirst) {
    const std::string yaml = base + R"(  virtual_links:
    - { id: 7, class: RC, from: a, to: b, size: 64 B, bag: 1 ms }
    - { id: 0x7, class: RC, from: a, to: c, size: 64 B, bag: 1 ms }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 15, "0x7") + ": network.virtual_links[1].id: duplicate CT-ID 7 (first at line 14)");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, TtConflictNamesBothVlsTheDeviceAndThePort) {
    const std::string yaml = base + R"(  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, offset: 10 us }
    - { id: 2, class: TT, from: c, to: b, size: 64 B, period: 2 ms, offset: 1012 us }
)";
    const auto r = load(yaml);
    // Both reach sw at +5.765 us and leave at +13.765 us: VL 1 at 1023.765 us (its second
    // period), VL 2 at 1025.765 us, 2 us later, inside VL 1's 6.72 us slot.
    EXPECT_ERROR(r, loc(yaml, 15, "{") + ": network.virtual_links[1]: TT VL 1 and VL 2 overlap on the egress port of 'sw' towards 'b' "
                    "at 1025.765 us in the cluster cycle of 2 ms");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, SwitchSendBeforeWindowEndPlusLatency) {
    const std::string yaml = base + R"(  virtual_links:
    - id: 1
      class: TT
      from: a
      to: b
      size: 64 B
      period: 1 ms
      schedule:
        sw: { window: [0 us, 10 us], send: 17.999999 us }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 21, "17.999999") + ": network.virtual_links[0].schedule.sw.send: send 17.999999 us is earlier than the end of the "
                    "receive window 10 us + the technology latency 8 us = 18 us");
    // Exactly window end + latency is fine.
    load_options o;
    o.overrides = {{"network.virtual_links.1.schedule.sw.send", "18 us"}};
    const auto fixed = load(yaml, o);
    EXPECT_TRUE(fixed.ok()) << all_errors(fixed);
}

TEST(Errors, SendCheckUsesTheDerivedWindowWhenNoneIsGiven) {
    const std::string yaml = base + R"(  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, schedule: { sw: { send: 10 us } } }
)";
    const auto r = load(yaml);
    // Arrival at sw = 5.76 us + 5 ns; + 8 us latency = 13.765 us.
    EXPECT_ERROR(r, loc(yaml, 14, "10 us") + ": network.virtual_links[0].schedule.sw.send: send 10 us is earlier than the end of the "
                    "receive window (derived) 5.765 us + the technology latency 8 us = 13.765 us");
}

TEST(Errors, PrecisionWidensTheDerivedWindowForTheSendCheck) {
    const std::string vl = R"(  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, schedule: { sw: { send: 14 us } } }
)";
    EXPECT_TRUE(load(base + vl).ok());
    load_options o;
    o.overrides = {{"network.precision", "500 ns"}};
    EXPECT_ERROR(load(base + vl, o), loc(base + vl, 14, "14 us") +
                                         ": network.virtual_links[0].schedule.sw.send: send 14 us is earlier than the "
                                         "end of the receive window (derived) 6.265 us");
}

TEST(Errors, EveryDestinationUnreachable) {
    const std::string yaml = R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
  links:
    - { ends: [a, s1], length: 1 m }
    - { ends: [b, s2], length: 1 m }
    - { ends: [c, s2], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: [b, c], size: 64 B, period: 1 ms }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 15, "b, c]") + ": network.virtual_links[0].to[0]: destination 'b' is unreachable from 'a'");
    EXPECT_ERROR(r, loc(yaml, 15, "c]") + ": network.virtual_links[0].to[1]: destination 'c' is unreachable from 'a'");
    EXPECT_EQ(r.errors.size(), 2u) << all_errors(r);
}

TEST(Errors, EndSystemsDoNotForward) {
    // a - b is a direct link; c hangs off sw. a cannot reach c through b.
    const std::string yaml = R"(name: t
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, b], length: 1 m }
    - { ends: [c, sw], length: 1 m }
  virtual_links:
    - { id: 1, class: RC, from: a, to: [b, c], size: 64 B, bag: 1 ms }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 13, "c]") + ": network.virtual_links[0].to[1]: destination 'c' is unreachable from 'a'");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, ValuesNotSetByTheFileHaveNoFollowOnErrors) {
    // A VL with a bad field is not routed or scheduled, so it adds no second-hand errors.
    const std::string yaml = base + R"(  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, offset: 0 us }
    - { id: 2, class: TT, from: a, to: b, size: 64 B, period: 1 ms, offset: 0 us, bag: 1 ms }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 15, "bag") + ": network.virtual_links[1].bag: 'bag' applies to RC virtual links only");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, UnquotedUniformInAFlowMapIsExplained) {
    const std::string yaml = base + R"(  best_effort:
    - { from: a, to: b, size: 64 B, interval: uniform(200 us, 500 us) }
    - from: a
      to: b
      size: 64 B
      interval: uniform(200 us, 500 us)
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 14, "uniform") + ": network.best_effort[0].interval: 'uniform(200 us' is cut at its comma");
    EXPECT_ERROR(r, loc(yaml, 14, "500") + ": network.best_effort[0].500 us): unknown key");
    EXPECT_EQ(r.errors.size(), 2u) << all_errors(r);   // the block form needs no quotes
}

TEST(Errors, EmptyValuesAreReportedAtTheirKey) {
    const auto r = load("name:\nduration: 1 s\nnetwork:\n  devices:\n  links: []\n");
    EXPECT_ERROR(r, "1:1: name: missing value: expected a name");
    EXPECT_ERROR(r, "4:3: network.devices: expected a list of devices, got an empty value");
}

TEST(Errors, SyncSectionProblemsAreReportedOnceAtTheirKeys) {
    // A VL on the default PCF CT-ID 0xfffe; an unreadable network.precision (no second error
    // about a missing precision); sync: with no value.
    std::string y = sync_net("  sync: {}\n") + "  virtual_links:\n    - { id: 0xfffe, class: RC, from: a, to: b, size: 64 B, bag: 1 ms }\n";
    auto r = load(y);
    EXPECT_ERROR(r, loc(y, 18, "0xfffe") + ": network.virtual_links[0].id: CT-ID 65534 is the PCF CT-ID "
                                          "(network.sync.pcf_ct_id, default 0xfffe)");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
    load_options o;
    o.overrides = {{"network.sync.pcf_ct_id", "0xfffd"}};
    EXPECT_TRUE(load(y, o).ok());

    y = sync_net("  sync: { precision: 0 us }\n");
    r = load(y);
    EXPECT_ERROR(r, loc(y, 7, "0 us") + ": network.sync.precision: must be greater than 0");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);

    y = sync_net("  sync: {}\n");
    y.replace(y.find("1 us"), 4, "1 furlong");
    r = load(y);
    EXPECT_ERROR(r, loc(y, 6, "1 furlong") + ": network.precision: unknown unit 'furlong'");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);

    y = sync_net("  sync:\n");
    r = load(y);
    EXPECT_ERROR(r, loc(y, 7, "sync") + ": network.sync: expected a map of synchronisation settings (may be empty: {}), "
                                        "got an empty value");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);   // the roles are not "without network.sync"
}

TEST(Errors, ClockWalkNeedsItsInterval) {
    const std::string y = base + "  clock: { max_ppm: 10 ppm, walk: { step: 1 ppm } }\n";
    const auto r = load(y);
    EXPECT_ERROR(r, loc(y, 13, "{ step") + ": network.clock.walk.every: missing required key 'every'");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
}

TEST(Errors, TracesSyncIsABoolean) {
    const std::string y = base + "traces: { sync: on }\n";
    const auto r = load(y);
    EXPECT_ERROR(r, loc(y, 13, "on") + ": traces.sync: expected true or false, got 'on'");
    EXPECT_EQ(r.errors.size(), 1u) << all_errors(r);
    const auto off = load(base + "traces: { sync: false }\n");
    ASSERT_TRUE(off.ok()) << all_errors(off);
    EXPECT_FALSE(off.value->traces.sync);
}

TEST(Errors, FaultsAreCheckedAgainstTheNetworkAndTheDuration) {
    const std::string y = base + R"(faults:
  - { at: 0 s, device: sw, fail: silent }
  - { at: 999 ms, link: [sw, c], down: true }
  - { at: 1 s, device: a, fail: silent }
  - { at: 10 ms, until: 5 ms, link: [a, b], down: true }
)";
    const auto r = load(y);
    EXPECT_ERROR(r, loc(y, 16, "1 s") + ": faults[2].at: at 1 s must be before the end of the simulation (duration 1 s)");
    EXPECT_ERROR(r, loc(y, 17, "[a, b]") + ": faults[3].link: no link between 'a' and 'b'");
    // 'until' before 'at' is reported even though the link is bad too.
    EXPECT_ERROR(r, loc(y, 17, "5 ms") + ": faults[3].until: until 5 ms must be after at 10 ms");
    EXPECT_EQ(r.errors.size(), 3u) << all_errors(r);
    const auto good = load(base + "faults:\n  - { at: 0 s, device: sw, fail: silent }\n"
                                  "  - { at: 999 ms, link: [sw, c], down: true }\n");
    ASSERT_TRUE(good.ok()) << all_errors(good);
    const auto& f = good.value->faults;
    ASSERT_EQ(f.size(), 2u);
    EXPECT_EQ(f[0].what, fault_config::kind::fail_silent);
    EXPECT_EQ(f[0].device, "sw");
    EXPECT_EQ(f[0].at, 0);
    EXPECT_EQ(f[1].what, fault_config::kind::link_down);
    EXPECT_EQ(f[1].a, "sw");   // as written
    EXPECT_EQ(f[1].b, "c");
    EXPECT_EQ(f[1].at, 999 * ps_per_ms);
    EXPECT_EQ(f[1].until, 0);   // never back up
}

// The fault kinds of issue "Robustness": each read into fault_config, each misuse reported
// at its key or value.
const std::string fault_base = R"(name: t
duration: 1 s
network:
  integration_cycle: 1 ms
  precision: 1 us
  sync: {}
  devices:
    - { name: a, kind: end_system, sync: SM }
    - { name: b, kind: end_system, sync: SM }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch, sync: CM }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [c, sw], length: 1 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: b, size: 64 B, period: 1 ms }
    - { id: 20, class: RC, from: a, to: b, size: 64 B, bag: 1 ms }
)";

TEST(Faults, EveryKindIsReadWithItsValues) {
    const auto r = load(fault_base + R"(faults:
  - { at: 10 ms, until: 20 ms, device: b, fail: restart }
  - { at: 10 ms, until: 30 ms, device: a, babble: { vl: 20, interval: 10 us } }
  - { at: 10 ms, device: a, babble: { vl: 10, interval: 7 us } }
  - { at: 5 ms, until: 6 ms, device: b, sync_fault: { membership: [a, b], offset: -2.5 us } }
  - { at: 5 ms, device: a, sync_fault: { membership: 0x4 } }
  - { at: 40 ms, device: c, drift: -500 ppm }
  - { at: 1 ms, until: 2 ms, link: [sw, c], corrupt: { every: 3 } }
  - { at: 1 ms, link: [c, sw], corrupt: { probability: 0.5 % } }
)");
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const auto& f = r.value->faults;
    ASSERT_EQ(f.size(), 8u);
    using K = fault_config::kind;
    EXPECT_EQ(f[0].what, K::restart);
    EXPECT_EQ(f[0].until, 20 * ps_per_ms);
    EXPECT_EQ(f[1].what, K::babble);
    EXPECT_EQ(f[1].vl, 20);
    EXPECT_EQ(f[1].interval, 10 * ps_per_us);
    EXPECT_EQ(f[2].until, 0);   // babbles to the end
    EXPECT_EQ(f[3].what, K::sync_fault);
    EXPECT_TRUE(f[3].replace_membership);
    EXPECT_EQ(f[3].membership, 0x3u);   // a is SM bit 0, b bit 1
    EXPECT_EQ(f[3].offset, -2'500'000);
    EXPECT_EQ(f[4].membership, 0x4u);
    EXPECT_EQ(f[4].offset, 0);
    EXPECT_EQ(f[5].what, K::drift);
    EXPECT_EQ(f[5].drift_ppb, -500'000);
    EXPECT_EQ(f[6].what, K::corrupt);
    EXPECT_EQ(f[6].every, 3u);
    EXPECT_EQ(f[6].a, "sw");
    EXPECT_EQ(f[6].describe(), "link sw-c corrupts 1 frame in 3");
    EXPECT_EQ(f[7].every, 0u);
    EXPECT_EQ(f[7].probability_ppm, 5000u);
    EXPECT_EQ(f[7].describe(), "link c-sw corrupts frames with probability 0.5 %");
    EXPECT_EQ(f[1].describe(), "a babbles VL 20 every 10 us");
    EXPECT_EQ(f[3].describe(), "b faulty SM membership 0x3 PCFs early 2.5 us");
}

TEST(Faults, MisusesAreReportedAtTheirKeyOrValue) {
    const std::string y = fault_base + R"(faults:
  - { at: 10 ms, device: sw, babble: { vl: 20, interval: 10 us } }
  - { at: 10 ms, device: b, babble: { vl: 20, interval: 10 us } }
  - { at: 10 ms, device: a, babble: { vl: 99, interval: 0 us } }
  - { at: 10 ms, device: a, fail: restart }
  - { at: 10 ms, device: c, sync_fault: { offset: 1 us } }
  - { at: 10 ms, device: a, sync_fault: { offset: 1 ms } }
  - { at: 10 ms, device: a, sync_fault: { membership: [c] } }
  - { at: 10 ms, device: a, drift: 500 }
  - { at: 10 ms, until: 20 ms, device: a, drift: 5 ppm }
  - { at: 10 ms, link: [a, sw], corrupt: { every: 0 } }
  - { at: 10 ms, device: a, fail: silent, drift: 5 ppm }
  - { at: 10 ms, link: [a, sw], babble: { vl: 20, interval: 1 us }, down: true }
  - { at: 10 ms, device: a, sync_fault: {} }
  - { at: 10 ms, device: a, babble: { vl: 20, interval: 6.71 us } }
  - { at: 10 ms, link: [a, sw], corrupt: { every: 2, probability: 1 % } }
  - { at: 10 ms, link: [a, sw], corrupt: { probability: 0 % } }
  - { at: 10 ms, link: [a, sw], corrupt: {} }
)";
    const auto r = load(y);
    EXPECT_ERROR(r, loc(y, 20, "sw") + ": faults[0].device: a babbling idiot is an end system; 'sw' is a switch");
    EXPECT_ERROR(r, loc(y, 20, "20") + ": faults[0].babble.vl: virtual link 20 is sent by 'a', not by 'sw'");
    EXPECT_ERROR(r, loc(y, 21, "20") + ": faults[1].babble.vl: virtual link 20 is sent by 'a', not by 'b'");
    EXPECT_ERROR(r, loc(y, 22, "99") + ": faults[2].babble.vl: no virtual link 99");
    EXPECT_ERROR(r, loc(y, 22, "0 us") + ": faults[2].babble.interval:");
    EXPECT_ERROR(r, loc(y, 23, "{ at") + ": faults[3].until: missing required key 'until'");
    EXPECT_ERROR(r, loc(y, 24, "c,") + ": faults[4].device: a sync_fault is a faulty synchronisation master; 'c' is no SM");
    EXPECT_ERROR(r, loc(y, 25, "1 ms }") + ": faults[5].sync_fault.offset: |offset| 1 ms must be shorter than the integration cycle 1 ms");
    EXPECT_ERROR(r, loc(y, 26, "c]") + ": faults[6].sync_fault.membership[0]: 'c' is no SM");
    EXPECT_ERROR(r, loc(y, 27, "500") + ": faults[7].drift: missing unit");
    EXPECT_ERROR(r, loc(y, 28, "until") + ": faults[8].until: 'until' does not apply to drift");
    EXPECT_ERROR(r, loc(y, 29, "0 }") + ": faults[9].corrupt.every: must be in 1..");
    EXPECT_ERROR(r, loc(y, 30, "drift") + ": faults[10].drift: one fault per entry: 'drift' and 'fail' given");
    EXPECT_ERROR(r, loc(y, 31, "babble") + ": faults[11].babble: 'babble' applies to device faults only");
    EXPECT_ERROR(r, loc(y, 32, "{}") + ": faults[12].sync_fault: a sync_fault needs 'membership' and/or 'offset'");
    // 100 Mbit/s: (64 + 8 + 12) B x 80 ns = 6.72 us per frame slot.
    EXPECT_ERROR(r, loc(y, 33, "6.71 us") + ": faults[13].babble.interval: interval 6.71 us is shorter than one 64 B "
                                              "frame slot on the link to 'sw' (6.72 us with the IFG): no port sends that fast");
    EXPECT_ERROR(r, loc(y, 34, "probability") + ": faults[14].corrupt.probability: give either 'every' or 'probability', not both");
    EXPECT_ERROR(r, loc(y, 35, "0 %") + ": faults[15].corrupt.probability: a probability is in (0 %, 100 %]");
    EXPECT_ERROR(r, loc(y, 36, "{}") + ": faults[16].corrupt: a corrupt fault needs 'every' (every N-th frame) or 'probability'");
    EXPECT_EQ(r.errors.size(), 19u) << all_errors(r);
    EXPECT_FALSE(r.ok());
}

TEST(Errors, ManyErrorsInOneFileAreAllReported) {
    const std::string y = R"(name: many
duration: 0 s
seed: x
network:
  rate: 42 Mbit/s
  precision: 1 parsec
  devices:
    - { name: a, kind: end_system }
    - { name: a, kind: end_system }
    - { name: sw, kind: hub }
    - { name: b, kind: end_system, colour: red }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, nowhere], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 9000 B, period: 1 ms }
    - { id: 2, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, jitter: 2 ms }
  best_effort:
    - { from: a, to: b, size: 64 B, load: 101 % }
traces:
  pcap: [ghost]
  stats: 1
)";
    const auto r = load(y);
    // Devices 'a' and 'b' are left without links (their links name an unknown device): that
    // is said once per device, not again as "unreachable" for each VL and flow.
    const std::vector<std::string> expected{
        loc(y, 2, "0 s") + ": duration: must be greater than 0",
        loc(y, 3, "x") + ": seed: 'x' is not an integer",
        loc(y, 5, "42") + ": network.rate: link rate must be 10, 100 or 1000 Mbit/s",
        loc(y, 6, "1 parsec") + ": network.precision: unknown unit 'parsec'",
        loc(y, 8, "a,") + ": network.devices[0].name: end system 'a' has no link",
        loc(y, 9, "a,") + ": network.devices[1].name: duplicate device name 'a' (first at line 8)",
        loc(y, 10, "hub") + ": network.devices[2].kind: unknown value 'hub'",
        loc(y, 11, "b,") + ": network.devices[3].name: end system 'b' has no link",
        loc(y, 11, "colour") + ": network.devices[3].colour: unknown key 'colour'",
        loc(y, 13, "sw]") + ": network.links[0].ends[1]: unknown device 'sw'",
        loc(y, 14, "nowhere") + ": network.links[1].ends[1]: unknown device 'nowhere'",
        loc(y, 16, "9000 B") + ": network.virtual_links[0].size: frame size must be 64..1518 B",
        loc(y, 17, "2 ms") + ": network.virtual_links[1].jitter: jitter 2 ms must be less than the BAG 1 ms",
        loc(y, 19, "101 %") + ": network.best_effort[0].load: load must be in (0, 100] %",
        loc(y, 21, "ghost") + ": traces.pcap[0]: unknown device 'ghost'",
        loc(y, 22, "1") + ": traces.stats: expected true or false, got '1'",
    };
    for (const auto& e : expected) EXPECT_ERROR(r, e);
    EXPECT_EQ(r.errors.size(), expected.size()) << all_errors(r);
    // In file order.
    EXPECT_TRUE(std::is_sorted(r.errors.begin(), r.errors.end(), [](const diagnostic& x, const diagnostic& y) {
        return std::tie(x.line, x.column) < std::tie(y.line, y.column);
    }));
}

// Every file under broken/ lists the diagnostics it must produce, one "# expect:" line each.
class BrokenFiles : public ::testing::TestWithParam<std::string> {};

std::vector<std::string> broken_files() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(test::source_path("tests/cosim/scenario/broken")))
        if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST_P(BrokenFiles, ProducesExactlyTheExpectedDiagnostics) {
    const std::string path = test::source_path("tests/cosim/scenario/broken/" + GetParam());
    std::vector<std::string> expected;
    std::istringstream text(read_text(path));
    for (std::string line; std::getline(text, line);)
        if (line.rfind("# expect: ", 0) == 0) expected.push_back(line.substr(10));
    ASSERT_FALSE(expected.empty()) << "no '# expect:' lines in " << path;

    const auto r = load_scenario_file(path);
    EXPECT_FALSE(r.ok());
    std::vector<bool> used(r.errors.size(), false);
    for (const std::string& e : expected) {
        bool found = false;
        for (std::size_t i = 0; i < r.errors.size() && !found; ++i) {
            const std::string full = path + ":" + e;
            if (!used[i] && r.errors[i].to_string().compare(0, full.size(), full) == 0) used[i] = found = true;
        }
        EXPECT_TRUE(found) << "expected " << e << "\ngot:\n" << all_errors(r);
    }
    EXPECT_EQ(r.errors.size(), expected.size()) << all_errors(r);
}

INSTANTIATE_TEST_SUITE_P(All, BrokenFiles, ::testing::ValuesIn(broken_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param.substr(0, info.param.size() - 5);
                             std::replace(n.begin(), n.end(), '-', '_');
                             return n;
                         });

TEST(BrokenFilesList, CoversTheErrorKinds) {
    const auto files = broken_files();
    for (const char* f : {"yaml_syntax.yaml", "empty.yaml", "keys.yaml", "missing_keys.yaml", "wrong_types.yaml",
                          "units.yaml", "devices.yaml", "links.yaml", "virtual_links.yaml", "routes.yaml",
                          "cycles.yaml", "tt_schedule.yaml", "tt_conflict.yaml", "best_effort.yaml", "traces.yaml",
                          "sync_roles.yaml", "sync_without_section.yaml", "sync_missing_roles.yaml",
                          "sync_params.yaml", "sync_clock.yaml", "faults.yaml"})
        EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
}

// ------------------------------------------------------------------ overrides

class Overrides : public ::testing::Test {
  protected:
    load_result load_star(std::vector<std::pair<std::string, std::string>> sets) {
        load_options o;
        o.overrides = std::move(sets);
        return load_scenario_file(test::source_path("topologies/star.yaml"), o);
    }
};

TEST_F(Overrides, ScalarsByNameIdAndIndex) {
    const auto r = load_star({{"duration", "10 s"},
                              {"seed", "7"},
                              {"network.devices.switch1.latency", "4 us"},
                              {"network.virtual_links.100.offset", "2 ms"},
                              {"network.virtual_links[2].bag", "800 us"},
                              {"network.virtual_links.0x66.size", "128 B"},
                              {"network.devices.0.mac", "0A-00-00-00-01-01"},
                              {"network.best_effort[1].interval", "3 ms"},
                              {"traces.stats", "false"}});
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_EQ(s.duration, 10 * ps_per_s);
    EXPECT_EQ(s.seed, 7u);
    EXPECT_EQ(s.find_device("switch1")->technology_latency, 4 * us);
    EXPECT_EQ(vl_by_id(s, 100).offset, 2 * ps_per_ms);
    EXPECT_EQ(vl_by_id(s, 101).bag, 800 * us);
    EXPECT_EQ(vl_by_id(s, 102).size, 128u);
    EXPECT_EQ(s.find_device("node1")->mac.to_string(), "0A-00-00-00-01-01");
    EXPECT_EQ(s.network.best_effort[1].interval.min, 3 * ps_per_ms);
    EXPECT_FALSE(s.traces.stats);
}

TEST_F(Overrides, NewKeysAndFlowValues) {
    const auto r = load_star({{"network.precision", "100 ns"},
                              {"network.virtual_links.101.priority", "3"},
                              {"network.best_effort.0.to", "node3"},
                              {"traces.pcap", "[switch1.node2, node1]"}});
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.precision, 100 * ns);
    EXPECT_EQ(vl_by_id(*r.value, 101).priority, 3);
    EXPECT_EQ(r.value->network.best_effort[0].to, "node3");
    EXPECT_EQ(r.value->traces.pcap, (std::vector<std::string>{"switch1.node2", "node1"}));
}

TEST_F(Overrides, UniformIntervalNeedsNoQuotes) {
    const auto r = load_star({{"network.best_effort[2].interval", "uniform(1 ms, 2 ms)"}});
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->network.best_effort[2].interval.min, 1 * ps_per_ms);
    EXPECT_EQ(r.value->network.best_effort[2].interval.max, 2 * ps_per_ms);
}

TEST_F(Overrides, TheLastOverrideOfAKeyWins) {
    const auto r = load_star({{"seed", "abc"}, {"seed", "9"}});
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->seed, 9u);
}

TEST_F(Overrides, BadValuesAreReportedAsTheOverride) {
    const auto r = load_star({{"duration", "abc"}, {"network.virtual_links.100.period", "5"}});
    ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
    EXPECT_EQ(r.errors[0].line, 0);
    EXPECT_EQ(r.errors[0].path, "--set duration");
    EXPECT_NE(r.errors[0].message.find("'abc' is not a number"), std::string::npos);
    EXPECT_EQ(r.errors[1].path, "--set network.virtual_links.100.period");
    EXPECT_NE(r.errors[1].message.find("missing unit"), std::string::npos);
    EXPECT_EQ(r.errors[1].to_string().rfind(test::source_path("topologies/star.yaml") +
                                                ": --set network.virtual_links.100.period: missing unit",
                                            0),
              0u);
}

TEST_F(Overrides, CrossChecksTriggeredByAnOverrideKeepTheirFilePositions) {
    // A longer switch latency makes the file's scheduled sends too early.
    const auto r = load_star({{"network.devices.switch1.latency", "10 us"}});
    ASSERT_EQ(r.errors.size(), 2u) << all_errors(r);
    for (const auto& e : r.errors) {
        EXPECT_GT(e.line, 0);
        EXPECT_NE(e.path.find(".schedule.switch1.send"), std::string::npos);
    }
    // An overridden value that is itself the problem is reported as the override.
    const auto r2 = load_star({{"network.virtual_links.100.offset", "6 ms"}});
    ASSERT_EQ(r2.errors.size(), 1u) << all_errors(r2);
    EXPECT_EQ(r2.errors[0].path, "--set network.virtual_links.100.offset");
    EXPECT_NE(r2.errors[0].message.find("less than the period"), std::string::npos);
}

TEST_F(Overrides, NonExistentTargets) {
    const std::vector<std::pair<std::string, std::string>> bad{
        {"network.nosuch.x", "1"},                   // missing parent
        {"network.devices.nosuch.latency", "1 us"},  // no such element
        {"network.virtual_links[9].offset", "1 us"}, // index out of range
        {"network.rate.x", "1"},                     // parent is a scalar
        {"network..rate", "1"},                      // malformed
        {"", "1"},
        {"network.virtual_links[x].offset", "1"},
        {"traces.pcap", "[unclosed"},               // value does not parse
    };
    for (const auto& b : bad) {
        const auto r = load_star({b});
        ASSERT_EQ(r.errors.size(), 1u) << b.first << "\n" << all_errors(r);
        EXPECT_EQ(r.errors[0].path, "--set " + b.first);
        EXPECT_EQ(r.errors[0].line, 0);
    }
    // A new key that is not a scenario key is an unknown key, reported as the override.
    const auto r = load_star({{"network.colour", "red"}});
    ASSERT_EQ(r.errors.size(), 1u) << all_errors(r);
    EXPECT_EQ(r.errors[0].path, "--set network.colour");
    EXPECT_NE(r.errors[0].message.find("unknown key 'colour'"), std::string::npos);
}

TEST_F(Overrides, OnAnEmptyDocument) {
    load_options o;
    o.overrides = {{"duration", "1 s"}};
    const auto r = load("", o);
    EXPECT_FALSE(r.ok());
    EXPECT_GE(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].path, "--set duration");
}

TEST(SyncOverrides, NewScalarKeysCanBeSet) {
    load_options o;
    o.overrides = {{"network.sync.num_stable_cycles", "5"},
                   {"network.sync.precision", "5 us"},          // a new key in network.sync
                   {"network.sync.thresholds.sm_sync_sync", "4"},
                   {"network.devices.sm2.drift", "-7.5 ppm"},    // a new key in a device
                   {"network.devices.sc1.power_on", "20 ms"},
                   {"network.clock.max_ppm", "40 ppm"},
                   {"network.clock.walk.step", "2 ppm"},
                   {"traces.sync", "false"}};
    const auto r = load_scenario_file(test::source_path("topologies/sync_medium.yaml"), o);
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const scenario& s = *r.value;
    EXPECT_EQ(s.network.sync.params.num_stable_cycles, 5u);
    EXPECT_EQ(s.network.sync.params.precision, 5 * us);
    EXPECT_EQ(s.network.precision, 6'400 * ns);
    EXPECT_EQ(s.network.sync.params.thresholds.sm_sync_sync, 4u);
    EXPECT_EQ(*s.find_device("sm2")->drift_ppm, -7.5);
    EXPECT_EQ(s.find_device("sc1")->power_on, 20 * ps_per_ms);
    EXPECT_EQ(s.network.clock.max_ppm, 40.0);
    EXPECT_EQ(s.network.clock.walk_step_ppm, 2.0);
    EXPECT_FALSE(s.traces.sync);
}

TEST(SyncOverrides, FaultsByIndexAndBadValuesAsTheOverride) {
    load_options o;
    o.overrides = {{"faults[0].until", "20 ms"}, {"faults.5.at", "1 ms"}};
    const auto r = load_scenario_file(test::source_path("topologies/sync_clique.yaml"), o);
    ASSERT_TRUE(r.ok()) << all_errors(r);
    EXPECT_EQ(r.value->faults[0].until, 20 * ps_per_ms);
    EXPECT_EQ(r.value->faults[5].at, ps_per_ms);
    o.overrides = {{"network.sync.faulty_sms", "5"}, {"faults[1].until", "300 ms"}};
    const auto bad = load_scenario_file(test::source_path("topologies/sync_clique.yaml"), o);
    ASSERT_EQ(bad.errors.size(), 2u) << all_errors(bad);
    EXPECT_EQ(bad.errors[0].path, "--set network.sync.faulty_sms");
    EXPECT_EQ(bad.errors[0].message, "must be in 0..2, got '5'");
    EXPECT_EQ(bad.errors[1].path, "--set faults[1].until");
    EXPECT_EQ(bad.errors[1].message, "until 300 ms must be before the end of the simulation (duration 200 ms)");
}

// ------------------------------------------------------------------ robustness

// Loading must never throw and every diagnostic must be well formed.
void expect_graceful(const std::string& text, const std::string& what) {
    load_result r;
    ASSERT_NO_THROW(r = load_scenario_text(text, "fuzz.yaml")) << what;
    if (r.ok()) return;
    EXPECT_FALSE(r.errors.empty()) << what;
    for (const auto& e : r.errors) {
        EXPECT_EQ(e.file, "fuzz.yaml");
        EXPECT_GE(e.line, 0);
        EXPECT_GE(e.column, 0);
        EXPECT_FALSE(e.message.empty()) << what;
    }
}

TEST(Robustness, EmptyAndTrivialInputs) {
    for (const char* text : {"", " ", "\n\n", "#", "---", "...", "~", "null", "42", "'x'", "[]", "{}", "[1, 2]",
                             "- a\n- b", "name", "name: [", "\t", "\xEF\xBB\xBF", "network: 5", "network: []",
                             "network: { devices: 3, links: {} }", "? a", ": b", "&a [*a]", "*x", "!!binary abc"})
        expect_graceful(text, std::string("input: ") + text);
    EXPECT_EQ(load("").errors.size(), 1u);
    EXPECT_EQ(load("").errors[0].message.substr(0, 21), "the scenario is empty");
}

TEST(Robustness, BinaryGarbage) {
    std::mt19937 rng(12345);
    for (int round = 0; round < 200; ++round) {
        std::string text(static_cast<std::size_t>(rng() % 2000), '\0');
        for (char& c : text) c = static_cast<char>(rng() & 0xff);
        expect_graceful(text, "random bytes, round " + std::to_string(round));
    }
    expect_graceful(std::string("name: x\0duration: 1 s\n", 22), "embedded NUL");
}

TEST(Robustness, DeeplyNestedInput) {
    for (std::size_t depth : {100u, 5000u, 100000u}) {
        expect_graceful(std::string(depth, '['), "open lists " + std::to_string(depth));
        expect_graceful(std::string(depth, '[') + std::string(depth, ']'), "nested lists");
        std::string maps;
        for (std::size_t i = 0; i < depth; ++i) maps += "{a: ";
        expect_graceful(maps, "open maps");
        std::string block = "network:\n";
        for (std::size_t i = 0; i < std::min<std::size_t>(depth, 3000); ++i) block += std::string(i + 2, ' ') + "- \n";
        expect_graceful(block, "block lists");
    }
    // Deep nesting where the loader descends: routes, schedule, names.
    expect_graceful(base + "  virtual_links:\n    - { id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: " +
                        std::string(500, '[') + std::string(500, ']') + " }\n",
                    "deep route");
    expect_graceful(base + "  virtual_links:\n    - { id: 1, class: TT, from: a, to: " + std::string(300, '[') + "b" +
                        std::string(300, ']') + ", size: 64 B, period: 1 ms, schedule: { sw: { window: [[[[1 us]]], 2 us] } } }\n",
                    "deep names");
}

TEST(Robustness, AliasesAndAnchors) {
    expect_graceful(base + "  best_effort:\n    - &f { from: a, to: b, size: 64 B, load: 1 % }\n    - *f\n    - *f\n",
                    "aliased flows");
    // An alias bomb: lists of lists by reference. The loader only walks known shapes.
    std::string bomb = "a: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
    for (int i = 1; i < 20; ++i)
        bomb += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) + ", *a" +
                std::to_string(i - 1) + ", *a" + std::to_string(i - 1) + "]\n";
    expect_graceful(bomb, "alias bomb at the top level");
    expect_graceful(base + "  virtual_links: &v [{ id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: *v }]\n",
                    "self-referencing alias");
}

TEST(Robustness, EveryPrefixOfTheStarScenario) {
    const std::string star = read_text(test::source_path("topologies/star.yaml"));
    ASSERT_FALSE(star.empty());
    for (std::size_t n = 0; n < star.size(); n += 7) expect_graceful(star.substr(0, n), "prefix " + std::to_string(n));
}

TEST(Robustness, RandomMutationsOfTheStarScenario) {
    const std::string star = read_text(test::source_path("topologies/star.yaml"));
    std::mt19937 rng(777);
    const std::string alphabet = "[]{}:,-#&*!|>'\"\n\t 0123456789.usmB%x";
    for (int round = 0; round < 1500; ++round) {
        std::string text = star;
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int e = 0; e < edits; ++e) {
            const std::size_t at = rng() % text.size();
            switch (rng() % 3) {
            case 0: text[at] = alphabet[rng() % alphabet.size()]; break;
            case 1: text.erase(at, 1 + rng() % 20); break;
            default: text.insert(at, 1, alphabet[rng() % alphabet.size()]); break;
            }
            if (text.empty()) text = "x";
        }
        expect_graceful(text, "mutation round " + std::to_string(round));
    }
}

TEST(Robustness, HugeNumbers) {
    const std::string yaml = base + R"(  cluster_cycle: 9223372 s
  virtual_links:
    - { id: 99999999999999999999999, class: TT, from: a, to: b, size: 18446744073709551617 B, period: 9223372 s }
    - { id: 2, class: TT, from: a, to: b, size: 64 B, period: 1 ps }
  best_effort:
    - { from: a, to: b, size: 64 B, load: 0.0001 % }
)";
    const auto r = load(yaml);
    EXPECT_ERROR(r, loc(yaml, 15, "999") + ": network.virtual_links[0].id: '99999999999999999999999' is too large");
    EXPECT_ERROR(r, loc(yaml, 15, "1844") + ": network.virtual_links[0].size: '18446744073709551617 B' is too large");
    EXPECT_ERROR(r, loc(yaml, 16, "1 ps") + ": network.virtual_links[1].period: period 1 ps is shorter than one 64 B");
    EXPECT_EQ(r.errors.size(), 3u) << all_errors(r);
}

TEST(Robustness, MissingFile) {
    const auto r = load_scenario_file("/nonexistent/dir/none.yaml");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].file, "/nonexistent/dir/none.yaml");
    EXPECT_NE(r.errors[0].message.find("cannot open"), std::string::npos);
}

} // namespace
} // namespace tte::cosim
