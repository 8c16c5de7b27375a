// One node: PE + HAL + bus (latency 100 ns) + sensor (active, IRQ 1) + actuator (passive).
// The sensor samples plant variable x; the ISR fetches the sample by a bus read into shared
// memory; the control task copies it to the actuator, which sets plant variable y.
#include <gtest/gtest.h>

#include "rtos/hal/bus.h"
#include "rtos/hal/hal.h"
#include "rtos/io/actuator.h"
#include "rtos/io/map_plant_variables.h"
#include "rtos/io/sensor.h"
#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

constexpr std::uint64_t sensor_base = 0x100, actuator_base = 0x200;

// Per period k (times from k ms, us), with S = 2, C = 1:
//   100    the sensor samples x and raises IRQ 1; S 100..102, C 102..103;
//   103    the ISR starts and reads the sensor register over the bus; finishes 113 (WCET 10)
//          and commits shared variable x; S 113..115, idle;
//   200    ctl released; S, C; starts 203 and reads x; finishes 253 (WCET 50) and writes the
//          actuator; the write reaches it 100 ns later: y is set at 253.1 with x of 100.
TEST(sensor_actuator, sample_fetch_compute_actuate_through_the_bus) {
    clock_plant plant;
    rtos_params p;
    p.scheduling_overhead = us(2);
    p.context_switch = us(1);
    p.isrs = {{"fetch", 1, us(10), 0, [](job_context& ctx) {
                   ctx.write("x", ctx.device_read_value(sensor_base + sensor::value_register).value_or(-1));
               }}};
    p.tasks = {{"ctl", ms(1), us(200), 0, us(50), 0, execution_model::wcet, 1, [](job_context& ctx) {
                    ctx.device_write_value(actuator_base, ctx.read("x"));
                }}};
    rtos pe("pe", p);
    hal h("hal");
    bus b("bus", {100 * ps_per_ns});
    sensor s("sensor", {"x", ms(1), us(100), 1}, plant, pe_clock::synchronised(pe.clock().base()));
    actuator a("actuator", {"y"}, plant);
    pe.hal_port.bind(h);
    h.cpu.bind(pe.irq_in);
    s.irq.bind(h.irq_in);
    h.bus_socket.bind(b.in);
    b.connect(s.socket, sensor_base, sensor::register_bytes, "sensor");
    b.connect(a.socket, actuator_base, 8, "actuator");
    task_recorder rec;
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(5)));

    ASSERT_EQ(plant.y_writes.size(), 5u);
    for (std::size_t k = 0; k < 5; ++k) {
        const ps_t period = static_cast<ps_t>(k) * ms(1);
        EXPECT_EQ(plant.y_writes[k].first, period + us(253) + 100 * ps_per_ns) << k;
        EXPECT_EQ(plant.y_writes[k].second, static_cast<double>(period + us(100))) << k;
    }
    EXPECT_EQ(rec.times("fetch", task_event_kind::start)[2], ms(2) + us(103));
    EXPECT_EQ(rec.times("fetch", task_event_kind::finish)[2], ms(2) + us(113));
    EXPECT_EQ(s.samples(), 5u);
    EXPECT_EQ(s.sampled_at(), ms(4) + us(100));
    EXPECT_EQ(a.writes(), 5u);
    EXPECT_EQ(a.last_write(), ms(4) + us(253) + 100 * ps_per_ns);
    EXPECT_EQ(pe.memory().written_at(*pe.memory().find("x")), ms(4) + us(113));
    EXPECT_EQ(h.irqs(1), 5u);
    EXPECT_EQ(pe.stats().deadline_misses, 0u);
}

// A sensor on its own clock (40 ppm slow) samples at that clock's instants.
TEST(sensor_actuator, independent_sensor_clock) {
    map_plant_variables plant;
    plant.define("x", 1.5);
    const local_clock slow(-40'000);
    sensor s("sensor", {"x", ms(1), us(250), 3}, plant, pe_clock::independent(slow));
    sc_core::sc_start(to_sc(us(3500)));
    EXPECT_EQ(s.samples(), 4u);   // local 0.25, 1.25, 2.25, 3.25 ms: the last at sim 3.25013 ms
    EXPECT_EQ(s.sampled_at(), slow.sim_at(us(3250)));
    EXPECT_EQ(s.sampled_at(), 3'250'130'006);   // 3.25 ms / (1 - 40e-6), rounded up
    EXPECT_EQ(s.value(), 1.5);
}

// A sensor on a corrected clock (a synchronised PE's), period 10 ms, offset 1 ms, each
// correction followed by follow_clock() as the end system's clock listener does, and by
// clock_changed() when it answers false. Samples: local 1 ms at 1 ms (armed at 0.95 ms,
// clock_arm_margin early, then exactly); local 11 ms is then armed at 10.95 ms. Steps:
//   2 ms  -30 us: the sample moves to 11.03 ms, after the armed instant: in time (true);
//   5 ms  +70 us: to 10.96 ms, still after 10.95 ms (true);
//   8 ms  +20 us: to 10.94 ms, before it (false): re-armed, the sample comes at 10.94 ms.
class clock_stepper : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(clock_stepper);
    clock_stepper(sc_core::sc_module_name n, local_clock& ref, sensor& s) : sc_core::sc_module(n), ref_(ref), s_(s) {
        SC_THREAD(run);
    }
    std::vector<bool> followed;

  private:
    void step(ps_t at, ps_t delta) {
        wait(to_sc(at - now_ps()));
        ref_.correct(now_ps(), delta);
        followed.push_back(s_.follow_clock());
        if (!followed.back()) s_.clock_changed();
    }
    void run() {
        step(ms(2), -us(30));
        step(ms(5), us(70));
        step(ms(8), us(20));
    }
    local_clock& ref_;
    sensor& s_;
};

TEST(sensor_actuator, corrections_that_keep_the_armed_sample_in_time_do_not_re_arm_it) {
    map_plant_variables plant;
    plant.define("x", 2.5);
    local_clock reference;
    sensor s("sensor", {"x", ms(10), ms(1), 1}, plant, pe_clock::synchronised(reference));
    clock_stepper stepper("stepper", reference, s);
    sc_core::sc_start(to_sc(ms(12)));
    EXPECT_EQ(s.samples(), 2u);
    EXPECT_EQ(s.sampled_at(), us(10940));
    EXPECT_EQ(stepper.followed, (std::vector<bool>{true, true, false}));
}

} // namespace
} // namespace tte::rtos::test
