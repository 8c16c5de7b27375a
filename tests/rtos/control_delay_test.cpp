// Control delay, sensor sample -> actuator write, across two nodes joined by a stand-in
// network (paper §3.1.1, "Clock synchronization": with the PE synchronised to the network's
// global time the delay is constant; with independent clocks it varies, by up to the sum of
// the periods of the computation and the communication).
//
//   node A: sensor (synchronised with PE A) --IRQ--> ISR "fetch" --shm x--> task "produce"
//           --bus--> NIC ─┐
//                         │ loopback network: TT slot every 1 ms at 300 us (global time),
//                         │ latency 20 us
//   node B: NIC --bus--> task "actuate" --bus--> actuator (plant variable y)
//
// Both PEs: S = 2 us, C = 1 us; both buses 100 ns. All periods 1 ms.
#include <gtest/gtest.h>

#include <algorithm>

#include "rtos/hal/bus.h"
#include "rtos/hal/bus_message_port.h"
#include "rtos/hal/hal.h"
#include "rtos/hal/loopback_nic.h"
#include "rtos/io/actuator.h"
#include "rtos/io/sensor.h"
#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

constexpr ps_t T = ms(1);
constexpr message_id msg = 0x40;
constexpr std::uint64_t sensor_base = 0x100, actuator_base = 0x200, nic_base = 0x8000;

struct control_loop {
    clock_plant plant;
    local_clock global;   // the network's time base (perfect)
    loopback_message_port network;
    rtos pe_a, pe_b;
    hal hal_a{"a_hal"}, hal_b{"b_hal"};
    bus bus_a{"a_bus", {100 * ps_per_ns}}, bus_b{"b_bus", {100 * ps_per_ns}};
    loopback_nic nic_a{"a_nic", network}, nic_b{"b_nic", network};
    sensor sense;
    actuator act{"b_actuator", {"y"}, plant};
    bus_message_port port_a{hal_a, nic_base, {{msg, traffic_class::tt, msg, 8}}};
    bus_message_port port_b{hal_b, nic_base, {{msg, traffic_class::tt, msg, 8}}};

    static rtos_params node_a() {
        rtos_params p;
        p.scheduling_overhead = us(2);
        p.context_switch = us(1);
        p.isrs = {{"fetch", 1, us(10), 0, [](job_context& ctx) {
                       ctx.write("x", ctx.device_read_value(sensor_base + sensor::value_register).value_or(-1));
                   }}};
        p.tasks = {{"produce", T, us(200), 0, us(50), 0, execution_model::wcet, 1,
                    [](job_context& ctx) { ctx.send_value(msg, ctx.read("x")); }}};
        return p;
    }
    static rtos_params node_b() {
        rtos_params p;
        p.scheduling_overhead = us(2);
        p.context_switch = us(1);
        p.tasks = {{"actuate", T, us(400), 0, us(30), 0, execution_model::wcet, 1, [](job_context& ctx) {
                        if (auto v = ctx.latest_value(msg)) ctx.device_write_value(actuator_base, *v);
                    }}};
        return p;
    }

    // `a`, `b`: the PE clocks; null = synchronised with the network's global time.
    control_loop(const local_clock* a, const local_clock* b)
        : pe_a("a_pe", node_a(), a ? pe_clock::independent(*a) : pe_clock::synchronised(global)),
          pe_b("b_pe", node_b(), b ? pe_clock::independent(*b) : pe_clock::synchronised(global)),
          sense("a_sensor", {"x", T, us(100), 1}, plant, pe_clock::synchronised(pe_a.clock().base())) {
        network.configure(msg, {us(20), T, us(300), &global});
        pe_a.hal_port.bind(hal_a);
        hal_a.cpu.bind(pe_a.irq_in);
        sense.irq.bind(hal_a.irq_in);
        hal_a.bus_socket.bind(bus_a.in);
        bus_a.connect(sense.socket, sensor_base, sensor::register_bytes, "sensor");
        bus_a.connect(nic_a.socket, nic_base, 0x100, "nic");
        pe_a.set_message_port(&port_a);

        pe_b.hal_port.bind(hal_b);
        hal_b.cpu.bind(pe_b.irq_in);
        hal_b.bus_socket.bind(bus_b.in);
        bus_b.connect(act.socket, actuator_base, 8, "actuator");
        bus_b.connect(nic_b.socket, nic_base, 0x100, "nic");
        pe_b.set_message_port(&port_b);
    }

    // Write time minus the sample instant the written value carries.
    std::vector<ps_t> delays() const {
        std::vector<ps_t> d;
        for (const auto& [when, value] : plant.y_writes) d.push_back(when - static_cast<ps_t>(value));
        return d;
    }
};

// Synchronised, per period k (us from k ms):
//   A: 100 sample + IRQ; S, C; fetch 103..113, x committed at 113.
//      200 produce released; S, C; 203..253; the message write reaches the NIC at 253.1.
//   network: slot at 300 carries it; readable at 320.
//   B: 400 actuate released; S, C; starts 403 and reads it; finishes 433; the actuator
//      write lands at 433.1.
//   delay = 433.1 - 100 = 333.1 us, every period.
TEST(control_delay, synchronised_pe_gives_a_constant_delay) {
    control_loop loop(nullptr, nullptr);
    sc_core::sc_start(to_sc(200 * T));
    const std::vector<ps_t> d = loop.delays();
    ASSERT_EQ(d.size(), 200u);
    for (std::size_t k = 0; k < d.size(); ++k) EXPECT_EQ(d[k], 333'100'000) << "period " << k;
    EXPECT_EQ(loop.plant.y_writes[7].first, 7 * T + 433'100'000);
    EXPECT_EQ(loop.pe_a.stats().deadline_misses + loop.pe_b.stats().deadline_misses, 0u);
}

// Independent: PE A runs 400 ppm fast, PE B 300 ppm slow, the network on global time. The
// slot samples A's output (its age at the slot is in [0, T_A)) and B samples the network's
// (age at B's read in [0, T_net)), so the delay drifts through a range of nearly
// T_A + T_net. 4000 periods let both phases sweep a full period (400 and 300 ns a period).
TEST(control_delay, independent_clocks_make_it_vary_within_the_sum_of_the_periods) {
    const local_clock clock_a(400'000), clock_b(-300'000);
    control_loop loop(&clock_a, &clock_b);
    sc_core::sc_start(to_sc(4000 * T));
    const std::vector<ps_t> d = loop.delays();
    ASSERT_GT(d.size(), 3990u);
    const auto [lo, hi] = std::minmax_element(d.begin(), d.end());
    const ps_t t_comp = clock_a.sim_at(T) + 1;   // one period of A in simulation time, rounded up
    const ps_t t_comm = T;                       // the network runs on global time
    // The least possible delay is the chain without waiting: at least the 333.1 - 300 + ...
    // pieces in simulation time that never shrink (execution, overheads, bus, latency).
    EXPECT_GE(*lo, us(153) + us(20) + us(33));
    EXPECT_LE(*hi - *lo, t_comp + t_comm);
    EXPECT_GT(*hi - *lo, T);   // it really varies: by more than a whole period
    std::vector<ps_t> distinct(d);
    std::sort(distinct.begin(), distinct.end());
    EXPECT_GT(std::unique(distinct.begin(), distinct.end()) - distinct.begin(), 1000);
    EXPECT_EQ(loop.pe_a.stats().deadline_misses + loop.pe_b.stats().deadline_misses, 0u);
    RecordProperty("min_delay_ps", std::to_string(*lo));
    RecordProperty("max_delay_ps", std::to_string(*hi));
}

} // namespace
} // namespace tte::rtos::test
