// The PE clock of a node (scenario `nodes.<es>.rtos.clock`): synchronized with its end
// system's clock, the RTOS follows every change of that clock (here the drift walk of
// network.clock; a synchronisation step goes through the same tte_device clock listener);
// independent, it releases on its own drifting clock. Each TEST runs one simulation.
// The walk steps every 310 us of local time, so that no step falls on a release instant
// (k ms) within the run: at a common instant the kernel may run either first, and a release
// after the step sees the new rate extrapolated backwards, not the clock's history.
#include <gtest/gtest.h>

#include "tests/support/bench.h"

namespace tte {
namespace {

constexpr ps_t ms = ps_per_ms;

const char* const scenario_text = R"(name: nodes_clock
duration: 20 ms
network:
  cluster_cycle: 1 ms
  clock: { min_ppm: 50 ppm, max_ppm: 100 ppm, walk: { every: 310 us, step: 20 ppm, max: 200 ppm } }
  devices:
    - { name: a,  kind: end_system }
    - { name: b,  kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 20 m }
    - { ends: [b, sw], length: 10 m }
nodes:
  a:
    rtos: { clock: synchronized }
    tasks: [ { name: sync_task, period: 1 ms, wcet: 10 us } ]
  b:
    rtos: { clock: independent, drift: 100 ppm }
    tasks: [ { name: own_task, period: 1 ms, wcet: 10 us } ]
)";

// At each release: the simulation time and the local time of the PE's clock then.
struct releases : rtos::task_observer {
    cosim::node_set* nodes = nullptr;
    struct one {
        std::string task;
        ps_t when, local, local_before;
    };
    std::vector<one> list;
    void on_task_event(const rtos::task_info& t, const rtos::task_event& e) override {
        if (e.kind != rtos::task_event_kind::release) return;
        const rtos::pe_clock& c = nodes->find(t.pe == "net.a_pe" ? "a" : "b")->clock();
        list.push_back({t.name, e.when, c.local_at(e.when), e.when > 0 ? c.local_at(e.when - 1) : -1});
    }
};

TEST(nodes_clock, a_synchronized_pe_releases_on_its_end_systems_clock_through_every_drift_step) {
    test::bench b(scenario_text);
    releases r;
    r.nodes = &b.top().nodes();
    b.top().nodes().attach(&r);
    b.run();
    int k = 0;
    bool moved = false;
    for (const auto& x : r.list) {
        if (x.task != "sync_task") continue;
        // The first picosecond at which the end system's local time reaches k ms.
        EXPECT_GE(x.local, k * ms) << k;
        EXPECT_LT(x.local_before, k * ms) << k;
        moved = moved || x.when != k * ms;
        ++k;
    }
    EXPECT_GE(k, 20);   // 20 or 21 (local 20 ms before the end when the clock runs fast)
    EXPECT_LE(k, 21);
    EXPECT_TRUE(moved);   // the clock drifts: releases are not at k ms of simulation time
    const auto& es_clock = b.top().device(static_cast<std::size_t>(b.device("a"))).clock();
    EXPECT_EQ(&r.nodes->find("a")->clock().base(), &es_clock);
}

TEST(nodes_clock, an_independent_pe_releases_on_its_own_drifting_clock) {
    test::bench b(scenario_text);
    releases r;
    r.nodes = &b.top().nodes();
    b.top().nodes().attach(&r);
    b.run();
    const rtos::pe_clock& c = r.nodes->find("b")->clock();
    EXPECT_FALSE(c.is_synchronised());
    int k = 0;
    for (const auto& x : r.list) {
        if (x.task != "own_task") continue;
        EXPECT_EQ(x.when, c.sim_at(k * ms)) << k;
        // +100 ppm: local time runs fast, so local k ms comes k * 100 ns early (to the ps).
        if (k > 0) {
            EXPECT_LT(x.when, k * ms) << k;
        }
        ++k;
    }
    EXPECT_EQ(k, 21);   // local 20 ms comes 2 us before the end of the 20 ms run
}

} // namespace
} // namespace tte
