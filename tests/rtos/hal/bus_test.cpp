// The HAL and the intra-node TLM-2.0 bus: address decoding relative to each target's base,
// latency and arbitration, unmapped addresses, the network extension, IRQ collection, and
// messages over the bus to a network interface.
#include <gtest/gtest.h>

#include <cstring>

#include <tlm_utils/simple_target_socket.h>

#include "rtos/hal/bus.h"
#include "rtos/hal/bus_message_port.h"
#include "rtos/hal/hal.h"
#include "rtos/hal/loopback_nic.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

// A memory target that records what reached it.
class memory_target : public sc_core::sc_module {
  public:
    tlm_utils::simple_target_socket<memory_target> socket;
    struct access {
        bool write;
        std::uint64_t address;
        std::uint32_t size;
        ps_t issued, effective;   // now, now + delay
        bool has_extension;
        std::uint16_t vl;
    };
    std::vector<access> log;
    std::vector<std::uint8_t> bytes;

    memory_target(sc_core::sc_module_name n, std::size_t size) : sc_core::sc_module(n), socket("socket"), bytes(size) {
        socket.register_b_transport(this, &memory_target::b_transport);
        socket.register_transport_dbg(this, &memory_target::transport_dbg);
    }

  private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
        const auto* ext = gp.get_extension<network_extension>();
        log.push_back({gp.is_write(), gp.get_address(), gp.get_data_length(), now_ps(),
                       now_ps() + static_cast<ps_t>(delay.value()), ext != nullptr, ext ? ext->vl : std::uint16_t(0)});
        transport_dbg(gp);
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
    }
    unsigned int transport_dbg(tlm::tlm_generic_payload& gp) {
        std::uint8_t* mem = bytes.data() + gp.get_address();
        if (gp.is_write()) std::memcpy(mem, gp.get_data_ptr(), gp.get_data_length());
        else std::memcpy(gp.get_data_ptr(), mem, gp.get_data_length());
        return gp.get_data_length();
    }
};

struct irq_sink : sc_core::sc_module, irq_if {
    std::vector<std::pair<std::uint32_t, ps_t>> got;
    explicit irq_sink(sc_core::sc_module_name n) : sc_core::sc_module(n) {}
    void raise(std::uint32_t line) override { got.emplace_back(line, now_ps()); }
};

// A test driver: runs `script` as a thread at time 0.
class driver : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(driver);
    std::function<void()> script;
    explicit driver(sc_core::sc_module_name n) : sc_core::sc_module(n) { SC_THREAD(run); }

  private:
    void run() { script(); }
};

constexpr ps_t latency = 100 * ps_per_ns;

struct node {
    hal h{"hal"};
    bus b{"bus", {latency}};
    memory_target a{"a", 0x100}, c{"c", 0x10};
    driver d{"driver"};
    node() {
        h.bus_socket.bind(b.in);
        b.connect(a.socket, 0x1000, 0x100, "a");
        b.connect(c.socket, 0x2000, 0x10, "c");
    }
};

TEST(bus, decodes_relative_to_the_base_and_adds_its_latency) {
    node n;
    bus_result w, r, bad, late;
    double back = 0, from_a = -1;
    n.d.script = [&] {
        const double v = 3.25;
        w = n.h.write(0x2008, reinterpret_cast<const std::uint8_t*>(&v), 8);
        wait(to_sc(us(1)));
        r = n.h.read(0x2008, reinterpret_cast<std::uint8_t*>(&back), 8);
        bad = n.h.read(0x3000, reinterpret_cast<std::uint8_t*>(&back), 8);
        wait(to_sc(us(1)));
        late = n.h.read(0x10f8, reinterpret_cast<std::uint8_t*>(&from_a), 8);
    };
    sc_core::sc_start(to_sc(us(5)));
    EXPECT_TRUE(w.ok());
    EXPECT_EQ(w.delay, latency);
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(back, 3.25);     // written to c and read back
    EXPECT_EQ(from_a, 0.0);    // a's bytes are still zero
    EXPECT_EQ(bad.status, tlm::TLM_ADDRESS_ERROR_RESPONSE);
    EXPECT_TRUE(late.ok());
    ASSERT_EQ(n.c.log.size(), 2u);
    EXPECT_EQ(n.c.log[0].address, 8u);   // relative to 0x2000
    EXPECT_TRUE(n.c.log[0].write);
    EXPECT_EQ(n.c.log[0].effective, latency);
    EXPECT_EQ(n.c.log[1].issued, us(1));
    ASSERT_EQ(n.a.log.size(), 1u);
    EXPECT_EQ(n.a.log[0].address, 0xf8u);
    EXPECT_EQ(n.h.transactions(), 4u);
    EXPECT_EQ(n.b.transactions(), 4u);
}

// Three transactions issued at the same instant: the bus serialises them (arbitration in
// call order), the k-th completes k * latency later; one issued after the bus is free again
// takes one latency.
TEST(bus, serialises_transactions_that_overlap) {
    node n;
    std::vector<ps_t> delays;
    n.d.script = [&] {
        std::uint8_t x = 0;
        for (int i = 0; i < 3; ++i) delays.push_back(n.h.write(0x1000 + i, &x, 1).delay);
        wait(to_sc(us(1)));
        delays.push_back(n.h.write(0x1000, &x, 1).delay);
    };
    sc_core::sc_start(to_sc(us(5)));
    EXPECT_EQ(delays, (std::vector<ps_t>{latency, 2 * latency, 3 * latency, latency}));
}

TEST(bus, carries_the_network_extension) {
    node n;
    n.d.script = [&] {
        network_extension ext;
        ext.cls = traffic_class::rc;
        ext.vl = 0x321;
        std::uint8_t x = 7;
        n.h.write(0x1004, &x, 1, &ext);
        n.h.write(0x1005, &x, 1);
    };
    sc_core::sc_start(to_sc(us(1)));
    ASSERT_EQ(n.a.log.size(), 2u);
    EXPECT_TRUE(n.a.log[0].has_extension);
    EXPECT_EQ(n.a.log[0].vl, 0x321);
    EXPECT_FALSE(n.a.log[1].has_extension);   // the HAL removed it after the call
    EXPECT_EQ(n.a.bytes[4], 7);
    EXPECT_EQ(n.b.address_map().size(), 2u);
}

TEST(hal, collects_irqs_of_all_peripherals) {
    hal h("hal");
    irq_sink cpu("cpu");
    irq_source s1("s1", 1, {us(10), us(30)}), s2("s2", 2, {us(20)});
    h.cpu.bind(cpu);
    s1.irq.bind(h.irq_in);
    s2.irq.bind(h.irq_in);
    sc_core::sc_start(to_sc(us(50)));
    EXPECT_EQ(cpu.got, (std::vector<std::pair<std::uint32_t, ps_t>>{{1, us(10)}, {2, us(20)}, {1, us(30)}}));
    EXPECT_EQ(h.irqs(1), 2u);
    EXPECT_EQ(h.irqs(2), 1u);
}

// send() is a write with the VL in the extension; latest() a read of the NIC's buffer. With
// a bus latency of 100 ns the write reaches the loopback network at 100 ns after it was
// issued, and the network's own latency (1 us) makes it readable at 1.1 us.
TEST(bus_message_port, messages_travel_over_the_bus_to_the_network_interface) {
    loopback_message_port network;
    network.configure(0x55, {us(1)});
    hal h("hal");
    bus b("bus", {latency});
    loopback_nic nic("nic", network);
    driver d("driver");
    h.bus_socket.bind(b.in);
    b.connect(nic.socket, 0x8000, 0x100, "nic");
    bus_message_port port(h, 0x8000, {{7, traffic_class::tt, 0x55, 16}});
    message_view before, after;
    double value = 0;
    d.script = [&] {
        const double v = 42.5;
        port.send(7, reinterpret_cast<const std::uint8_t*>(&v), sizeof v);
        wait(to_sc(us(1)));
        before = port.latest(7);
        wait(to_sc(ps_per_ns * 100));
        after = port.latest(7);
        if (after.valid()) std::memcpy(&value, after.data, sizeof value);
    };
    sc_core::sc_start(to_sc(us(5)));
    EXPECT_FALSE(before.valid());
    ASSERT_TRUE(after.valid());
    EXPECT_EQ(after.size, sizeof(double));
    EXPECT_EQ(after.received, us(1) + latency);
    EXPECT_EQ(value, 42.5);
    EXPECT_EQ(network.sent(0x55), 1u);
}

} // namespace
} // namespace tte::rtos::test
