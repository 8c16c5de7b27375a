// topologies/two_node_loop.yaml: a counter task on node a sends a state message on TT VL 200
// through switch sw to a counter task on node b. Each TEST runs one simulation (its own
// process). Expected times, by hand from the scenario (all perfect clocks, k = 0, 1, ...):
//   producer (a): release k ms; scheduler 2 us, then context switch 5 us (the CPU was idle:
//     dispatching a job other than the one holding it) -> start k ms + 7 us; WCET 100 us ->
//     finish (the value is published to the end system) at k ms + 107 us.
//   VL 200 (64 B, offset 200 us): on the wire 64 B + 8 B preamble/SFD = 576 bit at
//     100 Mbit/s = 5.76 us. a sends its first bit at k ms + 200 us, last at 205.76 us;
//     propagation 20 m = 100 ns -> sw has the last bit at 205.86 us; window [205.86, 205.86]
//     (precision 0, timely block), sw sends at window end + 8 us = 213.86 us, last bit
//     219.62 us; propagation 10 m = 50 ns -> b delivers at 219.67 us.
//   consumer (b): release k ms + 300 us, start k ms + 307 us, finish 357 us. It reads at its
//     start the value delivered at k ms + 219.67 us, which a's job of the same period wrote
//     (107 us < 200 us < 219.67 us < 307 us): consumer job j reads counter j, sent (j-1) ms + 7 us.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "cosim/elab/simulation.h"
#include "cosim/scenario/loader.h"
#include "tests/e2e/e2e_support.h"
#include "tests/support/bench.h"

namespace tte {
namespace {

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;
constexpr ps_t ms = ps_per_ms;

struct event {
    std::string pe, task;
    rtos::task_event_kind kind;
    std::uint32_t job;
    ps_t when;
};
struct task_log : rtos::task_observer {
    std::vector<event> events;
    void on_task_event(const rtos::task_info& t, const rtos::task_event& e) override {
        events.push_back({t.pe, t.name, e.kind, e.job, e.when});
    }
    std::vector<event> of(const std::string& task, rtos::task_event_kind k) const {
        std::vector<event> out;
        for (const auto& e : events)
            if (e.task == task && e.kind == k) out.push_back(e);
        return out;
    }
};

struct loop_run {
    cosim::scenario scenario;
    std::unique_ptr<cosim::simulation> sim;
    test::recorder rec;
    task_log tasks;

    explicit loop_run(const std::string& out_dir = "") {
        auto r = cosim::load_scenario_file(test::source_path("topologies/two_node_loop.yaml"));
        if (!r.ok()) {
            std::string all;
            for (const auto& d : r.errors) all += d.to_string() + "\n";
            throw std::invalid_argument(all);
        }
        scenario = std::move(*r.value);
        cosim::run_options ro;
        ro.out_dir = out_dir;
        sim = std::make_unique<cosim::simulation>(scenario, ro);
        sim->top().attach(&rec);
        sim->top().nodes().attach(&tasks);
        sim->top().nodes().record_reads(true);
    }
    void run() {
        std::ostringstream log;
        sim->run(log);
    }
    std::uint16_t dev(const std::string& n) const { return static_cast<std::uint16_t>(scenario.device_index(n)); }
};

constexpr int periods = 10;   // duration 10 ms

TEST(two_node_loop, the_producer_finishes_at_release_plus_overheads_plus_wcet) {
    loop_run r;
    r.run();
    const auto starts = r.tasks.of("producer", rtos::task_event_kind::start);
    const auto finishes = r.tasks.of("producer", rtos::task_event_kind::finish);
    ASSERT_EQ(finishes.size(), static_cast<std::size_t>(periods));
    for (int k = 0; k < periods; ++k) {
        EXPECT_EQ(starts[static_cast<std::size_t>(k)].when, k * ms + 7 * us) << k;       // 2 us + 5 us
        EXPECT_EQ(finishes[static_cast<std::size_t>(k)].when, k * ms + 107 * us) << k;   // + WCET 100 us
        EXPECT_EQ(finishes[static_cast<std::size_t>(k)].job, static_cast<std::uint32_t>(k + 1));
    }
    const auto b_starts = r.tasks.of("consumer", rtos::task_event_kind::start);
    ASSERT_EQ(b_starts.size(), static_cast<std::size_t>(periods));
    for (int k = 0; k < periods; ++k) EXPECT_EQ(b_starts[static_cast<std::size_t>(k)].when, k * ms + 307 * us) << k;
    EXPECT_EQ(r.sim->top().nodes().pe(0).stats().deadline_misses, 0u);
    EXPECT_EQ(r.sim->top().nodes().pe(1).stats().deadline_misses, 0u);
}

TEST(two_node_loop, the_frame_takes_the_exact_hop_times) {
    loop_run r;
    r.run();
    const auto from_a = r.rec.sent_by(r.dev("a"), traffic_class::tt, 200);
    const auto from_sw = r.rec.sent_by(r.dev("sw"), traffic_class::tt, 200);
    const auto at_b = r.rec.delivered_to(r.dev("b"), traffic_class::tt, 200);
    ASSERT_EQ(from_a.size(), static_cast<std::size_t>(periods));
    ASSERT_EQ(from_sw.size(), static_cast<std::size_t>(periods));
    ASSERT_EQ(at_b.size(), static_cast<std::size_t>(periods));
    for (int k = 0; k < periods; ++k) {
        const auto i = static_cast<std::size_t>(k);
        EXPECT_EQ(from_a[i].first_bit, k * ms + 200 * us) << k;              // the VL offset
        EXPECT_EQ(from_a[i].last_bit, k * ms + 205 * us + 760 * ns) << k;    // + 5.76 us
        EXPECT_EQ(from_sw[i].first_bit, k * ms + 213 * us + 860 * ns) << k;  // + 100 ns + 8 us
        EXPECT_EQ(from_sw[i].last_bit, k * ms + 219 * us + 620 * ns) << k;   // + 5.76 us
        EXPECT_EQ(at_b[i].when, k * ms + 219 * us + 670 * ns) << k;          // + 50 ns
    }
    EXPECT_TRUE(r.rec.drops.empty());
}

TEST(two_node_loop, the_consumer_reads_the_value_written_in_the_same_period) {
    loop_run r;
    r.run();
    const auto& reads = r.sim->top().nodes().reads();
    ASSERT_EQ(reads.size(), static_cast<std::size_t>(periods));
    for (int k = 0; k < periods; ++k) {
        const cosim::counter_read& x = reads[static_cast<std::size_t>(k)];
        EXPECT_EQ(x.node, "b");
        EXPECT_EQ(x.task, "consumer");
        EXPECT_EQ(x.vl, 200);
        EXPECT_EQ(x.job, static_cast<std::uint32_t>(k + 1));
        EXPECT_EQ(x.at, k * ms + 307 * us) << k;
        ASSERT_TRUE(x.valid) << k;
        EXPECT_EQ(x.counter, static_cast<std::uint64_t>(k + 1)) << k;          // producer job k+1
        EXPECT_EQ(x.sent, k * ms + 7 * us) << k;                                // its start
        EXPECT_EQ(x.received, k * ms + 219 * us + 670 * ns) << k;               // delivery at b
    }
}

TEST(two_node_loop, out_writes_the_task_trace) {
    const std::string dir = test::scratch_dir("two_node_loop_out");
    {
        loop_run r(dir);
        r.run();
    }
    const std::string csv = test::read_file(dir + "/tasks.csv");
    std::istringstream in(csv);
    std::string line;
    int finishes = 0;
    while (std::getline(in, line))
        if (line.find(",finish,") != std::string::npos) ++finishes;
    EXPECT_EQ(finishes, 2 * periods) << csv.substr(0, 400);
}

} // namespace
} // namespace tte
