// The wrapper's time semantics (paper Fig. 4, made deterministic): step k runs at k dt; a
// read at t sees every step with k dt <= t; a write at t is used from the next step on.
// Checked against counting_plant, whose state after each step is known exactly. One
// elaboration per TEST (each runs in its own process).
#include <gtest/gtest.h>

#include <vector>

#include <systemc>

#include "plant/wrapper/plant_module.h"
#include "plant/vehicle/vehicle_pair.h"
#include "tests/plant/core/counting_plant.h"

namespace tte::plant::test {
namespace {

using sc_core::sc_start;
using sc_core::wait;

constexpr ps_t ms = ps_per_ms;
constexpr ps_t us = ps_per_us;

// Runs `body` as a thread of its own module, to completion of `duration`.
template <typename F>
void run(ps_t duration, F body) {
    struct stimulus : sc_core::sc_module {
        SC_HAS_PROCESS(stimulus);
        F f;
        stimulus(sc_core::sc_module_name n, F b) : sc_core::sc_module(n), f(b) { SC_THREAD(go); }
        void go() { f(); }
    };
    stimulus s("stimulus", body);
    sc_start(to_sc(duration));
}

TEST(PlantModule, ReadAtAStepInstantSeesThatStep) {
    counting_plant p;
    plant_module m("plant", p);
    const auto n = *m.find("n"), t = *m.find("t");
    std::vector<double> seen;
    run(20 * ms, [&] {
        seen.push_back(m.get(n));        // 0: initial state
        wait(to_sc(3 * ms));
        seen.push_back(m.get(n));        // 3 ms: step 3 executed
        seen.push_back(m.get(t));
        wait(to_sc(400 * us));
        seen.push_back(m.get(n));        // 3.4 ms: still step 3
        wait(to_sc(599 * us + 999 * 1000 + 999));
        seen.push_back(m.get(n));        // 4 ms - 1 ps: still step 3
        wait(to_sc(1));
        seen.push_back(m.get(n));        // 4 ms: step 4
    });
    EXPECT_EQ(seen, (std::vector<double>{0, 3, 0.003, 3, 3, 4}));
}

TEST(PlantModule, WriteAtAStepInstantAffectsTheNextStep) {
    counting_plant p;
    plant_module m("plant", p);
    const auto u = *m.find("u"), s = *m.find("s");
    std::vector<double> seen;
    run(20 * ms, [&] {
        wait(to_sc(2 * ms));
        m.set(u, 1);                     // at 2 ms: step 2 (already executed) used u = 0
        seen.push_back(m.get(s));        // 0
        wait(to_sc(1 * ms));
        seen.push_back(m.get(s));        // 3 ms: step 3 used u = 1
        wait(to_sc(500 * us));
        m.set(u, 10);                    // at 3.5 ms: used by step 4 (3..4 ms)
        seen.push_back(m.get(s));        // 1
        wait(to_sc(500 * us));
        seen.push_back(m.get(s));        // 4 ms: 1 + 10
        wait(to_sc(2 * ms));
        seen.push_back(m.get(s));        // 6 ms: 1 + 3 x 10
    });
    EXPECT_EQ(seen, (std::vector<double>{0, 1, 1, 11, 31}));
}

TEST(PlantModule, SameInstantReadAndWriteDoNotDependOnOrder) {
    // At 5 ms the write comes first (the reader waits a delta), at 8 ms the read comes
    // first (the writer waits a delta): either way the read sees step k with the old input.
    counting_plant p;
    plant_module m("plant", p);
    const auto u = *m.find("u"), s = *m.find("s");
    std::vector<double> reads;
    struct two : sc_core::sc_module {
        SC_HAS_PROCESS(two);
        std::function<void()> a, b;
        two(sc_core::sc_module_name n, std::function<void()> fa, std::function<void()> fb)
            : sc_core::sc_module(n), a(std::move(fa)), b(std::move(fb)) {
            SC_THREAD(run_a);
            SC_THREAD(run_b);
        }
        void run_a() { a(); }
        void run_b() { b(); }
    };
    two t(
        "two",
        [&] {   // writer
            wait(to_sc(5 * ms));
            m.set(u, 1);
            wait(to_sc(3 * ms));
            wait(sc_core::SC_ZERO_TIME);
            m.set(u, 100);
        },
        [&] {   // reader
            wait(to_sc(5 * ms));
            wait(sc_core::SC_ZERO_TIME);
            reads.push_back(m.get(s));
            wait(to_sc(3 * ms));
            reads.push_back(m.get(s));
            wait(to_sc(1 * ms));
            reads.push_back(m.get(s));
        });
    sc_start(to_sc(20 * ms));
    // 5 ms: steps 1..5 with u = 0. 8 ms: steps 6, 7, 8 with u = 1. 9 ms: step 9 with u = 100.
    EXPECT_EQ(reads, (std::vector<double>{0, 3, 103}));
}

TEST(PlantModule, AdvancesWithoutReadersAndFinishCatchesUp) {
    counting_plant p;
    plant_module m("plant", p, {ms, 10 * ms});
    std::vector<double> times;
    m.set_observer([&](double t, const plant& q) {
        EXPECT_DOUBLE_EQ(q.get(counting_plant::t), t);   // k dt, vs the plant's sum of k steps
        times.push_back(t);
    });
    sc_start(to_sc(25 * ms));
    EXPECT_EQ(m.steps_done(), 20u);   // the sweeps at 0, 10 and 20 ms
    m.finish();
    EXPECT_EQ(m.steps_done(), 25u);
    ASSERT_EQ(times.size(), 25u);
    for (std::size_t k = 0; k < times.size(); ++k) EXPECT_DOUBLE_EQ(times[k], (k + 1) * 1e-3);
    m.finish();   // idempotent
    EXPECT_EQ(m.steps_done(), 25u);
}

TEST(PlantModule, OtherStepSize) {
    counting_plant p;
    plant_module m("plant", p, {250 * us, 1 * ms});
    double n = -1, t = -1;
    run(5 * ms, [&] {
        wait(to_sc(1 * ms + 600 * us));
        n = m.get(*m.find("n"));
        t = m.get(*m.find("t"));
    });
    EXPECT_EQ(n, 6);   // 1.6 ms / 0.25 ms = 6.4
    EXPECT_DOUBLE_EQ(t, 6 * 250e-6);
}

TEST(PlantModule, BadAccessIsAnError) {
    counting_plant p;
    plant_module m("plant", p);
    std::vector<std::string> errors;
    static std::vector<std::string>* sink = nullptr;
    sink = &errors;
    sc_core::sc_report_handler::set_handler([](const sc_core::sc_report& r, const sc_core::sc_actions&) {
        if (r.get_severity() == sc_core::SC_ERROR) sink->push_back(r.get_msg());
    });
    m.set(*m.find("n"), 3);
    m.set(*m.find("u"), std::numeric_limits<double>::quiet_NaN());
    m.get(42);
    sc_core::sc_report_handler::set_handler(sc_core::sc_report_handler::default_handler);
    ASSERT_EQ(errors.size(), 3u);
    EXPECT_NE(errors[0].find("n is an output"), std::string::npos);
    EXPECT_NE(errors[1].find("u: value must be finite"), std::string::npos);
    EXPECT_NE(errors[2].find("no variable with handle 42"), std::string::npos);
    EXPECT_EQ(p.get(counting_plant::u), 0);
}

TEST(PlantModule, DrivesTheVehiclePairLikeAPlainLoop) {
    // Throttle written at 200 ms, read at 1 s: the same as stepping by hand (200 steps at
    // throttle 0, then 800 at 0.5).
    const auto params = paper_acc_scenario(host_model::longitudinal);
    vehicle_pair reference(params);
    for (int k = 0; k < 1000; ++k) {
        if (k == 200) reference.set(vehicle_pair::throttle, 0.5);
        reference.step(1e-3);
    }
    vehicle_pair car(params);
    plant_module m("plant", car);
    double v = 0, gap = 0;
    run(2 * 1000 * ms, [&] {
        wait(to_sc(200 * ms));
        m.set(*m.find("throttle"), 0.5);
        wait(to_sc(800 * ms));
        v = m.get(*m.find("v_host"));
        gap = m.get(*m.find("gap"));
    });
    EXPECT_EQ(v, reference.get(vehicle_pair::v_host));
    EXPECT_EQ(gap, reference.get(vehicle_pair::gap));
}

TEST(PlantModule, PeriodsShorterThanTheStepAreRejected) {
    EXPECT_EQ(plant_module::check_period(ms, ms), "");
    EXPECT_EQ(plant_module::check_period(10 * ms, ms), "");
    const std::string e = plant_module::check_period(500 * us, ms);
    EXPECT_NE(e.find("shorter than the plant step"), std::string::npos);
    EXPECT_NE(e.find("500000000 ps"), std::string::npos);
    EXPECT_NE(plant_module::check_period(ms, 0), "");
}

} // namespace
} // namespace tte::plant::test
