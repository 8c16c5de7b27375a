// The switch's acceptance rules, driven by scripted hosts that send what a correct end
// system never would. Expected values are worked out by hand in the comments.
#include <gtest/gtest.h>

#include <memory>

#include "tests/support/bench.h"
#include "tests/support/test_host.h"
#include "ttethernet/link/link.h"
#include "ttethernet/switch/tte_switch.h"

namespace tte {
namespace {

constexpr std::uint32_t marker = 0x03040506;
constexpr ps_t us = ps_per_us;
constexpr ps_t prop = 100 * ps_per_ns;                        // every link: 100 ns
constexpr ps_t wire64 = 72 * 80 * ps_per_ns;                  // 64 B + 8 B preamble at 100 Mbit/s = 5.76 us
constexpr ps_t latency = 8 * us;

// Three hosts on a switch: h[i] on switch port i.
struct switch_bench {
    frame_pool pool;
    std::unique_ptr<tte_switch> sw;
    std::vector<std::unique_ptr<link>> links;
    std::vector<std::unique_ptr<test::test_host>> hosts;
    test::recorder rec;

    explicit switch_bench(const switch_params& p) {
        sw = std::make_unique<tte_switch>("sw", 0, pool, local_clock(),
                                          std::vector<tte_device::port_spec>{{"h0", {}}, {"h1", {}}, {"h2", {}}}, p);
        for (int i = 0; i < 3; ++i) {
            const std::string n = "h" + std::to_string(i);
            hosts.push_back(std::make_unique<test::test_host>(n.c_str()));
            links.push_back(std::make_unique<link>(("l" + std::to_string(i)).c_str(), link_params{100'000'000, prop}));
            hosts.back()->tx.bind(links.back()->a_to_b.in);
            links.back()->a_to_b.out.bind(sw->port(static_cast<std::size_t>(i)).rx);
            sw->port(static_cast<std::size_t>(i)).tx.bind(links.back()->b_to_a.in);
            links.back()->b_to_a.out.bind(hosts.back()->rx);
        }
        sw->set_observer(&rec);
    }
    frame_ref ct_frame(std::uint16_t id, std::uint32_t seq, traffic_class cls) {
        frame_ref f = pool.acquire();
        f->dst = mac_address::critical(marker, id);
        f->src = mac_address::from_u64(0x0a0000000001);
        f->ethertype = 46;
        f->size = 64;
        f->cls = cls;
        f->vl = id;
        f->seq = seq;
        return f;
    }
    frame_ref be_frame(std::uint64_t src, std::uint64_t dst, std::uint32_t seq) {
        frame_ref f = pool.acquire();
        f->dst = mac_address::from_u64(dst);
        f->src = mac_address::from_u64(src);
        f->ethertype = 0x88b5;
        f->size = 64;
        f->seq = seq;
        return f;
    }
};

std::vector<std::uint32_t> seqs(const std::vector<test::test_host::received>& in) {
    std::vector<std::uint32_t> out;
    for (const auto& r : in) out.push_back(r.frame->seq);
    return out;
}

switch_params base_params() {
    switch_params p;
    p.ct = {marker, 0xffffffff};
    p.technology_latency = latency;
    return p;
}

TEST(tte_switch, rc_policer_drops_exactly_the_frames_closer_than_bag_minus_jitter) {
    switch_params p = base_params();
    // BAG 1 ms, jitter 100 us: accept gaps >= 900 us; no egress shaping so every accepted frame shows.
    p.rc.push_back({101, 900 * us, 0, 0, 16, {1}});
    switch_bench b(p);
    // First bits; all frames are 64 B, so gaps between last bits equal gaps between first bits.
    const ps_t sends[] = {0, 950 * us, 1800 * us, 2000 * us, 2850 * us, 2900 * us, 3800 * us, 4699'999'999'999 / 1000};
    // gaps to the last accepted:  -   950 ok   850 drop   1050 ok   850 drop   900 ok (boundary)  900 ok  899.999999 drop
    for (std::uint32_t i = 0; i < 8; ++i) b.hosts[0]->send_at(sends[i], b.ct_frame(101, i, traffic_class::rc));
    sc_core::sc_start(to_sc(10 * ps_per_ms));

    EXPECT_EQ(seqs(b.hosts[1]->inbox), (std::vector<std::uint32_t>{0, 1, 3, 5, 6}));
    ASSERT_EQ(b.rec.drops.size(), 3u);
    EXPECT_EQ(b.rec.drops[0].seq, 2u);
    EXPECT_EQ(b.rec.drops[1].seq, 4u);
    EXPECT_EQ(b.rec.drops[2].seq, 7u);
    for (const auto& d : b.rec.drops) EXPECT_EQ(d.why, drop_reason::rc_policing);
    // Accepted frames leave after the technology latency: first bit + wire + prop + 8 us + wire + prop.
    EXPECT_EQ(b.hosts[1]->inbox[0].last_bit, 0 + wire64 + prop + latency + wire64 + prop);
    EXPECT_EQ(b.hosts[1]->inbox[3].last_bit, 2900 * us + wire64 + prop + latency + wire64 + prop);
    EXPECT_TRUE(b.hosts[2]->inbox.empty());
}

TEST(tte_switch, tt_frames_outside_their_window_or_twice_per_period_are_dropped) {
    switch_params p = base_params();
    // Period 1 ms, window [100 us, 110 us] for the last bit, forwarded on port 1 at 200 us.
    p.tt.push_back({100, ps_per_ms, 100 * us, 110 * us, {{1, 200 * us}}});
    switch_bench b(p);
    const ps_t to_last_bit = wire64 + prop;   // first bit -> last bit at the switch
    b.hosts[0]->send_at(100 * us - 1 - to_last_bit, b.ct_frame(100, 0, traffic_class::tt));    // 1 ps early
    b.hosts[0]->send_at(1100 * us - to_last_bit, b.ct_frame(100, 1, traffic_class::tt));       // window start
    b.hosts[0]->send_at(1105 * us - to_last_bit, b.ct_frame(100, 2, traffic_class::tt));       // second in period 1
    b.hosts[0]->send_at(2110 * us - to_last_bit, b.ct_frame(100, 3, traffic_class::tt));       // window end (inclusive)
    b.hosts[0]->send_at(3110 * us + 1 - to_last_bit, b.ct_frame(100, 4, traffic_class::tt));   // 1 ps late
    b.hosts[0]->send_at(4000 * us, b.ct_frame(999, 5, traffic_class::tt));                       // unknown CT-ID
    sc_core::sc_start(to_sc(10 * ps_per_ms));

    ASSERT_EQ(seqs(b.hosts[1]->inbox), (std::vector<std::uint32_t>{1, 3}));
    // Sent at the scheduled offset of the period of arrival: k*1 ms + 200 us.
    EXPECT_EQ(b.hosts[1]->inbox[0].last_bit, 1200 * us + wire64 + prop);
    EXPECT_EQ(b.hosts[1]->inbox[1].last_bit, 2200 * us + wire64 + prop);
    ASSERT_EQ(b.rec.drops.size(), 4u);
    EXPECT_EQ(b.rec.drops[0].seq, 0u);
    EXPECT_EQ(b.rec.drops[0].why, drop_reason::tt_outside_window);
    EXPECT_EQ(b.rec.drops[1].seq, 2u);
    EXPECT_EQ(b.rec.drops[1].why, drop_reason::tt_duplicate);
    EXPECT_EQ(b.rec.drops[2].seq, 4u);
    EXPECT_EQ(b.rec.drops[2].why, drop_reason::tt_outside_window);
    EXPECT_EQ(b.rec.drops[3].seq, 5u);
    EXPECT_EQ(b.rec.drops[3].why, drop_reason::unknown_ct_id);
}

// A multicast VL leaves on each of its egress ports (TT: at that port's own send offset),
// and a VL's ports are its own, not its neighbour's in the table (each VL's ports are a run of
// one array shared by all VLs).
TEST(tte_switch, multicast_vls_leave_on_each_of_their_ports_at_their_own_offsets) {
    switch_params p = base_params();
    // TT 100: period 1 ms, window [100 us, 110 us], out on port 1 at 200 us and port 2 at 300 us.
    p.tt.push_back({100, ps_per_ms, 100 * us, 110 * us, {{1, 200 * us}, {2, 300 * us}}});
    // TT 101 (from h1): out on port 0 only, at 400 us.
    p.tt.push_back({101, ps_per_ms, 100 * us, 110 * us, {{0, 400 * us}}});
    // RC 200 to ports 1 and 2, RC 201 to port 0 only (no policing, no shaping).
    p.rc.push_back({200, 0, 0, 0, 16, {1, 2}});
    p.rc.push_back({201, 0, 0, 0, 16, {0}});
    switch_bench b(p);
    const ps_t to_last_bit = wire64 + prop;
    b.hosts[0]->send_at(1105 * us - to_last_bit, b.ct_frame(100, 0, traffic_class::tt));
    b.hosts[1]->send_at(1105 * us - to_last_bit, b.ct_frame(101, 1, traffic_class::tt));
    b.hosts[0]->send_at(5000 * us, b.ct_frame(200, 2, traffic_class::rc));
    b.hosts[1]->send_at(6000 * us, b.ct_frame(201, 3, traffic_class::rc));
    sc_core::sc_start(to_sc(10 * ps_per_ms));

    ASSERT_EQ(seqs(b.hosts[1]->inbox), (std::vector<std::uint32_t>{0, 2}));
    ASSERT_EQ(seqs(b.hosts[2]->inbox), (std::vector<std::uint32_t>{0, 2}));
    ASSERT_EQ(seqs(b.hosts[0]->inbox), (std::vector<std::uint32_t>{1, 3}));
    // TT: the period of arrival (1 ms) plus each port's offset; RC: after the technology latency.
    EXPECT_EQ(b.hosts[1]->inbox[0].last_bit, 1200 * us + wire64 + prop);
    EXPECT_EQ(b.hosts[2]->inbox[0].last_bit, 1300 * us + wire64 + prop);
    EXPECT_EQ(b.hosts[0]->inbox[0].last_bit, 1400 * us + wire64 + prop);
    const ps_t rc_hop = wire64 + prop + latency + wire64 + prop;
    EXPECT_EQ(b.hosts[1]->inbox[1].last_bit, 5000 * us + rc_hop);
    EXPECT_EQ(b.hosts[2]->inbox[1].last_bit, 5000 * us + rc_hop);
    EXPECT_EQ(b.hosts[0]->inbox[1].last_bit, 6000 * us + rc_hop);
    EXPECT_TRUE(b.rec.drops.empty());
}

TEST(tte_switch, best_effort_floods_unknown_destinations_then_uses_learned_ports) {
    switch_bench b(base_params());
    const std::uint64_t A = 0x0a0000000001, B = 0x0a0000000002;
    b.hosts[0]->send_at(0, b.be_frame(A, B, 0));            // B unknown: flooded to h1 and h2
    b.hosts[1]->send_at(100 * us, b.be_frame(B, A, 1));     // A learned on port 0: only h0
    b.hosts[0]->send_at(200 * us, b.be_frame(A, B, 2));     // B learned on port 1: only h1
    b.hosts[0]->send_at(300 * us, b.be_frame(A, A, 3));     // destination behind the ingress port
    sc_core::sc_start(to_sc(ps_per_ms));

    EXPECT_EQ(seqs(b.hosts[0]->inbox), (std::vector<std::uint32_t>{1}));
    EXPECT_EQ(seqs(b.hosts[1]->inbox), (std::vector<std::uint32_t>{0, 2}));
    EXPECT_EQ(seqs(b.hosts[2]->inbox), (std::vector<std::uint32_t>{0}));
    ASSERT_EQ(b.rec.drops.size(), 1u);
    EXPECT_EQ(b.rec.drops[0].seq, 3u);
    EXPECT_EQ(b.rec.drops[0].why, drop_reason::no_route);
    // Store and forward: wire + prop + 8 us + wire + prop after the first bit.
    EXPECT_EQ(b.hosts[2]->inbox[0].last_bit, wire64 + prop + latency + wire64 + prop);
}

} // namespace
} // namespace tte
