// TT schedule plan: hop times computed by hand from the wire arithmetic, window allowances
// per egress policy, and the overlap check on egress ports (including wrap-around at the
// end of the cluster cycle). Scenarios are built directly, independent of the loader.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cosim/scenario/tt_plan.h"

namespace tte::cosim {
namespace {

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;
constexpr std::uint64_t mbps100 = 100'000'000;
constexpr std::uint64_t gbps1 = 1'000'000'000;

// At 100 Mbit/s one byte takes 80 ns.
constexpr ps_t byte100 = 80 * ns;
constexpr ps_t wire64 = 72 * byte100;     // 64 B + 8 B preamble/SFD = 5.76 us
constexpr ps_t slot64 = 84 * byte100;     // + 12 B IFG = 6.72 us
constexpr ps_t slot1518 = 1538 * byte100; // 123.04 us

device_config device(const std::string& name, device_kind kind, egress_policy policy = egress_policy::timely_block,
                     ps_t latency = 8 * us) {
    device_config d;
    d.name = name;
    d.kind = kind;
    d.policy = policy;
    d.technology_latency = latency;
    return d;
}

link_config link(const std::string& a, const std::string& b, ps_t propagation, std::uint64_t rate = mbps100) {
    link_config l;
    l.a = a;
    l.b = b;
    l.propagation = propagation;
    l.rate_bps = rate;
    return l;
}

virtual_link_config tt(std::uint16_t id, ps_t period, ps_t offset, std::vector<std::vector<std::string>> routes,
                       std::uint32_t size = 64) {
    virtual_link_config vl;
    vl.id = id;
    vl.cls = traffic_class::tt;
    vl.from = routes.front().front();
    for (const auto& r : routes) vl.to.push_back(r.back());
    vl.routes = std::move(routes);
    vl.size = size;
    vl.period = period;
    vl.offset = offset;
    return vl;
}

// The reference star (reference-scenarios.md): node1..3 around switch1, 20/10/5 m.
scenario star() {
    scenario s;
    s.network.cluster_cycle = 10 * ps_per_ms;
    s.network.devices = {device("node1", device_kind::end_system), device("node2", device_kind::end_system),
                         device("node3", device_kind::end_system), device("switch1", device_kind::switch_device)};
    s.network.links = {link("node1", "switch1", 100 * ns), link("node2", "switch1", 50 * ns),
                       link("node3", "switch1", 25 * ns)};
    return s;
}

tt_hop_override window(ps_t start, ps_t end) {
    tt_hop_override o;
    o.window_start = start;
    o.window_end = end;
    return o;
}

const tt_hop_plan& hop(const tt_vl_plan& p, const std::string& device, const std::string& next) {
    for (const tt_hop_plan& h : p.hops)
        if (h.device == device && h.next == next) return h;
    ADD_FAILURE() << "no hop " << device << "->" << next;
    static tt_hop_plan none;
    return none;
}

TEST(TtPlan, WireArithmeticAssumptions) {
    EXPECT_EQ(frame_wire_time(64, mbps100), 5'760 * ns);
    EXPECT_EQ(wire64, 5'760 * ns);
    EXPECT_EQ(frame_slot_time(1518, mbps100), 123'040 * ns);
    EXPECT_EQ(frame_wire_time(64, gbps1), 576 * ns);
}

TEST(TtPlan, ReferenceStarVl100WithOverrides) {
    scenario s = star();
    auto vl = tt(100, 5 * ps_per_ms, 1000 * us, {{"node1", "switch1", "node2"}, {"node1", "switch1", "node3"}});
    vl.schedule["switch1"] = window(995'120 * ns, 1'015'120 * ns);
    vl.schedule["switch1"].send = 1'024'960 * ns;
    vl.schedule["node2"] = window(1020 * us, 1040 * us);
    vl.schedule["node3"] = window(1020 * us, 1040 * us);
    s.network.virtual_links = {vl};

    const auto plan = plan_tt(s);
    ASSERT_EQ(plan.size(), 1u);
    const tt_vl_plan& p = plan[0];
    EXPECT_EQ(p.id, 100);
    EXPECT_EQ(p.period, 5 * ps_per_ms);
    EXPECT_EQ(p.size, 64u);
    // Multicast shares the first hop: three hops, each pair once, breadth-first.
    ASSERT_EQ(p.hops.size(), 3u);
    EXPECT_EQ(p.hops[0].device, "node1");
    EXPECT_EQ(p.hops[0].next, "switch1");
    EXPECT_EQ(p.hops[1].next, "node2");
    EXPECT_EQ(p.hops[2].next, "node3");

    const tt_hop_plan& first = p.hops[0];
    EXPECT_EQ(first.send, 1000 * us);
    EXPECT_EQ(first.arrival, 1000 * us + 5'760 * ns + 100 * ns);   // 1005.86 us
    EXPECT_EQ(first.arrival, 1'005'860 * ns);
    EXPECT_EQ(first.window_start, 995'120 * ns);
    EXPECT_EQ(first.window_end, 1'015'120 * ns);
    EXPECT_EQ(first.rate_bps, mbps100);
    EXPECT_EQ(first.propagation, 100 * ns);

    const tt_hop_plan& to2 = hop(p, "switch1", "node2");
    EXPECT_EQ(to2.send, 1'024'960 * ns);
    EXPECT_EQ(to2.arrival, 1'024'960 * ns + 5'760 * ns + 50 * ns);   // 1030.77 us
    EXPECT_EQ(to2.window_start, 1020 * us);
    EXPECT_EQ(to2.window_end, 1040 * us);
    const tt_hop_plan& to3 = hop(p, "switch1", "node3");
    EXPECT_EQ(to3.send, 1'024'960 * ns);
    EXPECT_EQ(to3.arrival, 1'030'745 * ns);
}

TEST(TtPlan, DerivedWindowsAndSwitchSendTimelyBlock) {
    scenario s = star();
    s.network.virtual_links = {tt(102, 10 * ps_per_ms, 1025 * us, {{"node1", "switch1", "node2"}})};
    const auto p = plan_tt(s).at(0);
    ASSERT_EQ(p.hops.size(), 2u);
    const ps_t arrival1 = 1025 * us + wire64 + 100 * ns;              // 1030.86 us
    EXPECT_EQ(p.hops[0].arrival, arrival1);
    EXPECT_EQ(p.hops[0].window_start, arrival1);                      // precision 0, allowance 0
    EXPECT_EQ(p.hops[0].window_end, arrival1);
    const ps_t send2 = arrival1 + 8 * us;                              // window end + latency
    EXPECT_EQ(p.hops[1].send, send2);
    EXPECT_EQ(p.hops[1].arrival, send2 + wire64 + 50 * ns);
    EXPECT_EQ(p.hops[1].arrival, 1'044'670 * ns);   // 1025 + 5.76 + 0.1 + 8 + 5.76 + 0.05 us
}

TEST(TtPlan, PrecisionWidensBothSides) {
    scenario s = star();
    s.network.precision = 500 * ns;
    s.network.virtual_links = {tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}})};
    const auto p = plan_tt(s).at(0);
    const ps_t arrival1 = wire64 + 100 * ns;
    EXPECT_EQ(p.hops[0].window_start, arrival1 - 500 * ns);
    EXPECT_EQ(p.hops[0].window_end, arrival1 + 500 * ns);
    EXPECT_EQ(p.hops[1].send, arrival1 + 500 * ns + 8 * us);
    EXPECT_EQ(p.hops[1].window_start, p.hops[1].arrival - 500 * ns);
    EXPECT_EQ(p.hops[1].window_end, p.hops[1].arrival + 500 * ns);
}

TEST(TtPlan, EgressAllowancePerPolicy) {
    EXPECT_EQ(egress_allowance(egress_policy::timely_block, mbps100), 0);
    EXPECT_EQ(egress_allowance(egress_policy::shuffling, mbps100), slot1518);      // 1538 B * 80 ns
    EXPECT_EQ(egress_allowance(egress_policy::shuffling, gbps1), 12'304 * ns);
    EXPECT_EQ(egress_allowance(egress_policy::preemption, mbps100), 960 * ns);    // 12 B IFG
    EXPECT_EQ(egress_allowance(egress_policy::preemption, gbps1), 96 * ns);
}

TEST(TtPlan, ShufflingSenderWidensTheWindowByOneMaximumFrame) {
    scenario s = star();
    s.network.precision = 100 * ns;
    for (auto& d : s.network.devices) d.policy = egress_policy::shuffling;
    s.network.virtual_links = {tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}})};
    const auto p = plan_tt(s).at(0);
    const ps_t arrival1 = wire64 + 100 * ns;
    EXPECT_EQ(p.hops[0].window_start, arrival1 - 100 * ns);
    EXPECT_EQ(p.hops[0].window_end, arrival1 + 100 * ns + 123'040 * ns);
    EXPECT_EQ(p.hops[1].send, arrival1 + 100 * ns + 123'040 * ns + 8 * us);
    EXPECT_EQ(p.hops[1].window_end, p.hops[1].arrival + 100 * ns + 123'040 * ns);
}

TEST(TtPlan, PreemptingSenderAllowsOneInterFrameGap) {
    scenario s = star();
    for (auto& d : s.network.devices) d.policy = egress_policy::preemption;
    s.network.virtual_links = {tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}})};
    const auto p = plan_tt(s).at(0);
    EXPECT_EQ(p.hops[0].window_end - p.hops[0].window_start, 960 * ns);
    EXPECT_EQ(p.hops[1].window_end - p.hops[1].arrival, 960 * ns);
}

TEST(TtPlan, AllowanceFollowsThePolicyOfTheTransmittingDevice) {
    scenario s = star();
    s.network.devices[3].policy = egress_policy::shuffling;   // only switch1 shuffles
    s.network.virtual_links = {tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}})};
    const auto p = plan_tt(s).at(0);
    EXPECT_EQ(p.hops[0].window_end, p.hops[0].arrival);              // node1: timely block
    EXPECT_EQ(p.hops[1].window_end, p.hops[1].arrival + slot1518);   // switch1: shuffling
}

TEST(TtPlan, SendOverrideWithoutWindowOverride) {
    scenario s = star();
    auto vl = tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}});
    vl.schedule["switch1"].send = 50 * us;
    s.network.virtual_links = {vl};
    const auto p = plan_tt(s).at(0);
    EXPECT_EQ(p.hops[0].window_end, wire64 + 100 * ns);   // still derived
    EXPECT_EQ(p.hops[1].send, 50 * us);
    EXPECT_EQ(p.hops[1].arrival, 50 * us + wire64 + 50 * ns);
}

TEST(TtPlan, WindowOverrideMovesTheDerivedSwitchSend) {
    scenario s = star();
    auto vl = tt(1, 10 * ps_per_ms, 0, {{"node1", "switch1", "node2"}});
    vl.schedule["switch1"] = window(0, 20 * us);
    s.network.virtual_links = {vl};
    EXPECT_EQ(plan_tt(s).at(0).hops[1].send, 20 * us + 8 * us);
}

TEST(TtPlan, TwoSwitchesGigabitAndPerSwitchLatency) {
    scenario s;
    s.network.cluster_cycle = ps_per_ms;
    s.network.devices = {device("a", device_kind::end_system), device("s1", device_kind::switch_device),
                         device("s2", device_kind::switch_device, egress_policy::timely_block, 3 * us),
                         device("b", device_kind::end_system)};
    s.network.links = {link("a", "s1", 10 * ns, gbps1), link("s1", "s2", 1 * us, gbps1), link("b", "s2", 10 * ns)};
    s.network.virtual_links = {tt(7, ps_per_ms, 900 * us, {{"a", "s1", "s2", "b"}}, 1518)};
    const auto p = plan_tt(s).at(0);
    ASSERT_EQ(p.hops.size(), 3u);
    const ps_t wire1518_1g = 1526 * 8 * ns;       // 12.208 us
    const ps_t wire1518_100m = 1526 * byte100;    // 122.08 us
    const ps_t a1 = 900 * us + wire1518_1g + 10 * ns;
    EXPECT_EQ(p.hops[0].arrival, a1);
    const ps_t s1_send = a1 + 8 * us;
    EXPECT_EQ(p.hops[1].send, s1_send);
    const ps_t a2 = s1_send + wire1518_1g + 1 * us;
    EXPECT_EQ(p.hops[1].arrival, a2);
    EXPECT_EQ(p.hops[2].send, a2 + 3 * us);       // s2's own latency
    EXPECT_EQ(p.hops[2].arrival, a2 + 3 * us + wire1518_100m + 10 * ns);
    EXPECT_EQ(p.hops[2].rate_bps, mbps100);
    EXPECT_GT(p.hops[2].arrival, p.period);       // crossing the period boundary is fine
}

TEST(TtPlan, MulticastTreeIsBreadthFirstWithSharedEdgesOnce) {
    scenario s;
    s.network.cluster_cycle = 10 * ps_per_ms;
    s.network.devices = {device("a", device_kind::end_system), device("s1", device_kind::switch_device),
                         device("s2", device_kind::switch_device), device("b", device_kind::end_system),
                         device("c", device_kind::end_system), device("d", device_kind::end_system)};
    s.network.links = {link("a", "s1", 0), link("s1", "s2", 0), link("s1", "b", 0), link("s2", "c", 0),
                       link("s2", "d", 0)};
    s.network.virtual_links = {tt(3, 10 * ps_per_ms, 0, {{"a", "s1", "s2", "c"}, {"a", "s1", "b"}, {"a", "s1", "s2", "d"}})};
    const auto p = plan_tt(s).at(0);
    std::vector<std::string> order;
    for (const auto& h : p.hops) order.push_back(h.device + ">" + h.next);
    EXPECT_EQ(order, (std::vector<std::string>{"a>s1", "s1>s2", "s1>b", "s2>c", "s2>d"}));
    // Both of s2's hops leave at the same scheduled time.
    EXPECT_EQ(p.hops[3].send, p.hops[4].send);
    EXPECT_EQ(p.hops[1].send, p.hops[2].send);
}

TEST(TtPlan, OnlyTtVirtualLinksArePlanned) {
    scenario s = star();
    virtual_link_config rc;
    rc.id = 5;
    rc.cls = traffic_class::rc;
    rc.from = "node2";
    rc.to = {"node3"};
    rc.routes = {{"node2", "switch1", "node3"}};
    rc.size = 64;
    rc.bag = 900 * us;
    s.network.virtual_links = {rc, tt(9, 5 * ps_per_ms, 0, {{"node1", "switch1", "node3"}})};
    const auto plan = plan_tt(s);
    ASSERT_EQ(plan.size(), 1u);
    EXPECT_EQ(plan[0].id, 9);
}

TEST(TtPlan, HopWithoutALinkIsSkipped) {
    scenario s = star();
    s.network.virtual_links = {tt(1, 10 * ps_per_ms, 0, {{"node1", "node2"}})};
    EXPECT_TRUE(plan_tt(s).at(0).hops.empty());
}

// --- conflicts -----------------------------------------------------------------

// Two unicast VLs node1 -> switch1 -> node2 with the given periods and offsets.
scenario two_vls(ps_t period_a, ps_t offset_a, ps_t period_b, ps_t offset_b, ps_t cluster = 10 * ps_per_ms) {
    scenario s = star();
    s.network.cluster_cycle = cluster;
    s.network.virtual_links = {tt(1, period_a, offset_a, {{"node1", "switch1", "node2"}}),
                               tt(2, period_b, offset_b, {{"node1", "switch1", "node2"}})};
    return s;
}

std::vector<tt_conflict> conflicts(const scenario& s) { return find_tt_conflicts(s, plan_tt(s)); }

TEST(TtConflicts, ReferenceStarHasNone) {
    scenario s = star();
    auto vl100 = tt(100, 5 * ps_per_ms, 1000 * us, {{"node1", "switch1", "node2"}, {"node1", "switch1", "node3"}});
    vl100.schedule["switch1"].send = 1'024'960 * ns;
    auto vl102 = tt(102, 10 * ps_per_ms, 1025 * us, {{"node1", "switch1", "node2"}});
    vl102.schedule["switch1"].send = 1'049'960 * ns;
    s.network.virtual_links = {vl100, vl102};
    const auto plan = plan_tt(s);
    EXPECT_TRUE(find_tt_conflicts(s, plan).empty());
    // node1->switch1: 2 + 1; switch1->node2: 2 + 1; switch1->node3: 2.
    EXPECT_EQ(tt_transmissions_per_cluster(s, plan), 8u);
}

TEST(TtConflicts, OverlapOnTheSourcePort) {
    const auto c = conflicts(two_vls(ps_per_ms, 0, ps_per_ms, 3 * us));
    // Both hops overlap: node1->switch1 at 3 us, and switch1->node2 (sends 3 us apart as well).
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[0].vl_a, 1);
    EXPECT_EQ(c[0].vl_b, 2);
    EXPECT_EQ(c[0].device, "node1");
    EXPECT_EQ(c[0].next, "switch1");
    EXPECT_EQ(c[0].at, 3 * us);
    EXPECT_EQ(c[1].device, "switch1");
    EXPECT_EQ(c[1].next, "node2");
    EXPECT_EQ(c[1].at, 3 * us + wire64 + 100 * ns + 8 * us);
}

TEST(TtConflicts, BackToBackSlotsDoNotConflict) {
    // B starts exactly when A's frame + IFG ends: half-open intervals touch, no overlap.
    EXPECT_TRUE(conflicts(two_vls(ps_per_ms, 0, ps_per_ms, slot64)).empty());
    // One picosecond earlier they overlap.
    const auto c = conflicts(two_vls(ps_per_ms, 0, ps_per_ms, slot64 - 1));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].at, slot64 - 1);
}

TEST(TtConflicts, TheIfgBelongsToTheSlot) {
    // B starts during A's inter-frame gap (after its last bit, before the IFG ends).
    EXPECT_FALSE(conflicts(two_vls(ps_per_ms, 0, ps_per_ms, wire64 + 1)).empty());
}

TEST(TtConflicts, LaterVlStartingFirstIsVlA) {
    const auto c = conflicts(two_vls(ps_per_ms, 5 * us, ps_per_ms, 1 * us));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].vl_a, 2);   // VL 2 transmits first, VL 1 starts inside it
    EXPECT_EQ(c[0].vl_b, 1);
    EXPECT_EQ(c[0].at, 5 * us);
}

TEST(TtConflicts, SameStartReportsTheLowerIdFirstAndOncePerPort) {
    // Same period and offset: ten overlaps per cluster cycle, reported once, at the first.
    const auto c = conflicts(two_vls(ps_per_ms, 200 * us, ps_per_ms, 200 * us));
    ASSERT_EQ(c.size(), 2u);   // one per port
    EXPECT_EQ(c[0].vl_a, 1);
    EXPECT_EQ(c[0].vl_b, 2);
    EXPECT_EQ(c[0].at, 200 * us);
}

TEST(TtConflicts, DifferentPeriodsMeetOnlyInSomeCycles) {
    // A every 1 ms at 0.5 ms; B every 2 ms at 1.5 ms: A's second instance (1.5 ms) hits B.
    const auto c = conflicts(two_vls(ps_per_ms, 500 * us, 2 * ps_per_ms, 1500 * us, 2 * ps_per_ms));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].at, 1500 * us);
    // B at 1.25 ms falls between A's instances.
    EXPECT_TRUE(conflicts(two_vls(ps_per_ms, 500 * us, 2 * ps_per_ms, 1250 * us, 2 * ps_per_ms)).empty());
}

TEST(TtConflicts, WrapAroundAtTheClusterCycleEnd) {
    // A ends 4.72 us after the cycle wraps; B at 2 us starts inside that tail.
    const auto c = conflicts(two_vls(10 * ps_per_ms, 10 * ps_per_ms - 2 * us, 10 * ps_per_ms, 2 * us));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].device, "node1");
    EXPECT_EQ(c[0].vl_a, 1);
    EXPECT_EQ(c[0].vl_b, 2);
    EXPECT_EQ(c[0].at, 2 * us);
    // B just after A's wrapped tail: no conflict.
    EXPECT_TRUE(conflicts(two_vls(10 * ps_per_ms, 10 * ps_per_ms - 2 * us, 10 * ps_per_ms, slot64 - 2 * us)).empty());
}

TEST(TtConflicts, WrapAroundOfALaterPeriodInstance) {
    // A every 5 ms at 4.996 ms: its second instance at 9.996 ms runs past 10 ms and hits B at 0.
    const auto c = conflicts(two_vls(5 * ps_per_ms, 4'996 * us, 10 * ps_per_ms, 0));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c[0].vl_a, 1);
    EXPECT_EQ(c[0].vl_b, 2);
    EXPECT_EQ(c[0].at, 0);
}

TEST(TtConflicts, SendBeyondThePeriodIsTakenModuloTheCycle) {
    // VL 2's switch send is 10.001 ms, i.e. 1 us into the next cluster cycle; VL 1's switch
    // send is at 0 us -> overlap on switch1->node2 at 1 us.
    scenario s = two_vls(10 * ps_per_ms, 0, 10 * ps_per_ms, 100 * us);
    s.network.virtual_links[0].schedule["switch1"].send = 0;
    s.network.virtual_links[1].schedule["switch1"].send = 10 * ps_per_ms + 1 * us;
    const auto c = conflicts(s);
    ASSERT_EQ(c.size(), 1u);
    EXPECT_EQ(c[0].device, "switch1");
    EXPECT_EQ(c[0].next, "node2");
    EXPECT_EQ(c[0].vl_a, 1);
    EXPECT_EQ(c[0].vl_b, 2);
    EXPECT_EQ(c[0].at, 1 * us);
}

TEST(TtConflicts, DifferentPortsDoNotConflict) {
    scenario s = star();
    s.network.virtual_links = {tt(1, ps_per_ms, 0, {{"node1", "switch1", "node2"}}),
                               tt(2, ps_per_ms, 0, {{"node3", "switch1", "node2"}})};
    s.network.virtual_links[1].schedule["switch1"].send = 500 * us;
    // Same time on node1->switch1 and node3->switch1 (different ports): fine.
    EXPECT_TRUE(conflicts(s).empty());
    // A multicast VL's copies on switch1's two ports do not conflict with each other either.
    s.network.virtual_links = {tt(3, ps_per_ms, 0, {{"node1", "switch1", "node2"}, {"node1", "switch1", "node3"}})};
    EXPECT_TRUE(conflicts(s).empty());
}

TEST(TtConflicts, LongFramesAtDifferentRates) {
    // 1518 B occupies 123.04 us at 100 Mbit/s: B 100 us after A overlaps.
    scenario s = two_vls(ps_per_ms, 0, ps_per_ms, 100 * us);
    for (auto& vl : s.network.virtual_links) vl.size = 1518;
    EXPECT_EQ(conflicts(s).size(), 2u);
    // At 1 Gbit/s it is 12.304 us: no overlap.
    for (auto& l : s.network.links) l.rate_bps = gbps1;
    EXPECT_TRUE(conflicts(s).empty());
}

TEST(TtConflicts, ThreeVlsReportEveryPair) {
    scenario s = two_vls(ps_per_ms, 0, ps_per_ms, 2 * us);
    s.network.virtual_links.push_back(tt(3, ps_per_ms, 4 * us, {{"node1", "switch1", "node3"}}));
    const auto c = conflicts(s);
    // node1->switch1: (1,2) at 2 us, (1,3) at 4 us, (2,3) at 4 us; switch1->node2: (1,2).
    ASSERT_EQ(c.size(), 4u);
    EXPECT_EQ(c[0].at, 2 * us);
    EXPECT_EQ(c[1].at, 4 * us);
    EXPECT_EQ(c[2].at, 4 * us);
    EXPECT_EQ(c[1].vl_a, 1);
    EXPECT_EQ(c[1].vl_b, 3);
    EXPECT_EQ(c[2].vl_a, 2);
    EXPECT_EQ(c[2].vl_b, 3);
    EXPECT_EQ(c[3].device, "switch1");
}

TEST(TtConflicts, TransmissionCount) {
    const scenario s = two_vls(ps_per_ms, 0, 2 * ps_per_ms, 100 * us);
    // 10 + 5 per cluster on each of the two hops.
    EXPECT_EQ(tt_transmissions_per_cluster(s, plan_tt(s)), 30u);
}

} // namespace
} // namespace tte::cosim
