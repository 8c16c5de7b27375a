// The direct path between a port and its link (eth_direct): after elaboration a sender calls
// its receiver's own entry point instead of b_transport through the socket, when the
// receiver has one; a receiver without one (test_host) is still served through the socket.
// Either way a frame arrives at the same instant: its last bit, wire time + propagation after
// its first bit left (worked out by hand below).
#include <gtest/gtest.h>

#include "tests/support/test_host.h"
#include "ttethernet/link/link.h"
#include "ttethernet/port/egress_port.h"

namespace tte {
namespace {

constexpr ps_t ns = ps_per_ns;

struct inbox_owner : frame_receiver {
    std::vector<std::pair<frame_ref, ps_t>> got;
    void receive(std::uint16_t, frame_ref f, ps_t, ps_t last_bit) override { got.emplace_back(std::move(f), last_bit); }
};

// A port that sends into a link that ends at a test host, and a host that sends into a link
// that ends at a port: host -> link ab -> port, port -> link ba -> host.
struct wires : sc_core::sc_module {
    frame_pool pool;
    local_clock clock;
    inbox_owner owner;
    test::test_host host{"host"};
    link_half ab{"ab", {100'000'000, 500 * ns}};
    link_half ba{"ba", {100'000'000, 500 * ns}};
    egress_port port{"port", port_params{}, port_id{0, 0}, owner, clock, true};
    explicit wires(sc_core::sc_module_name n) : sc_core::sc_module(n) {
        host.tx.bind(ab.in);
        ab.out.bind(port.rx);
        port.tx.bind(ba.in);
        ba.out.bind(host.rx);
    }
    frame_ref make(std::uint16_t size) {
        frame_ref f = pool.acquire();
        f->size = size;
        return f;
    }
};

TEST(direct_path, models_are_reached_directly_a_test_host_through_its_socket) {
    wires w("w");
    w.host.send_at(10'000 * ns, w.make(100));
    sc_core::sc_start(sc_core::SC_ZERO_TIME);   // elaboration resolves the peers
    const eth_direct to_link = direct_peer(w.port.tx.operator->());
    const eth_direct to_port = direct_peer(w.ab.out.operator->());
    const eth_direct to_host = direct_peer(w.ba.out.operator->());
    EXPECT_NE(to_link.fn, nullptr);
    EXPECT_EQ(to_link.self, static_cast<void*>(&w.ba));
    EXPECT_NE(to_port.fn, nullptr);
    EXPECT_EQ(to_port.self, static_cast<void*>(&w.port));
    EXPECT_EQ(to_host.fn, nullptr);

    // 100 B at 100 Mbit/s: (100 + 8) B x 80 ns = 8.64 us on the wire, + 0.5 us propagation.
    w.port.send_tt(w.make(100));   // at 0: first bit leaves now
    sc_core::sc_start(to_sc(100'000 * ns));
    ASSERT_EQ(w.owner.got.size(), 1u);   // host -> link (socket) -> port (direct)
    EXPECT_EQ(w.owner.got[0].second, 10'000 * ns + 8'640 * ns + 500 * ns);
    ASSERT_EQ(w.host.inbox.size(), 1u);   // port -> link (direct) -> host (socket)
    EXPECT_EQ(w.host.inbox[0].last_bit, 8'640 * ns + 500 * ns);
}

} // namespace
} // namespace tte
