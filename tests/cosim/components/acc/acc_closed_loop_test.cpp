// The ACC of paper §5.2 in a plain closed loop with the vehicle plant (acc_loop.h: sampled,
// zero-order hold, plant at 1 ms with the wrapper's semantics), in the paper's scenario:
// lead at 130 m and 60 km/h (speeds up to 90 km/h at 45..55 s, slows to 50 km/h at
// 75..85 s), host at 0 m and 65 km/h, set speed 80 km/h, radar 100 m, 100 s.
//
// The four behaviours the paper expects are asserted for the ideal 10 ms loop, for the
// same loop with one more period of actuation delay, and for the point-mass plant. The
// oscillation figures (half peak-to-peak of v_host minus its centred 2 s moving average,
// 25..44 s) are recorded as test properties; see plant/README.md for their discussion.
#include <gtest/gtest.h>

#include <algorithm>

#include "tests/cosim/components/acc/acc_loop.h"

namespace tte::components::test {
namespace {

constexpr double kmh = 3.6;

void expect_paper_behaviour(const loop_trace& tr, const std::string& what) {
    SCOPED_TRACE(what);
    // (1) No target at first: speeds up to 80 km/h and holds it, never above 80.5.
    ASSERT_EQ(tr.target[at(1)], 0);
    EXPECT_GT(tr.v_host[at(10)] * kmh, 78.5);
    EXPECT_LT(*std::max_element(tr.v_host.begin(), tr.v_host.end()) * kmh, 80.5);
    // (2) Behind the slower lead it settles at the time-gap distance (error < 1 m at 40 s)
    // at the lead's speed.
    EXPECT_EQ(tr.target[at(40)], 1);
    EXPECT_EQ(tr.spacing_mode[at(40)], 1);
    EXPECT_LT(std::abs(tr.gap[at(40)] - tr.desired_gap[at(40)]), 1.0);
    EXPECT_LT(std::abs(tr.v_host[at(40)] - tr.v_lead[at(40)]) * kmh, 0.5);
    // (3) The lead speeds up to 90 km/h: the host follows, up to its 80 km/h.
    EXPECT_GT(tr.v_host[at(60)] * kmh, 79);
    for (std::size_t i = at(45); i <= at(75); ++i) ASSERT_LT(tr.v_host[i] * kmh, 80.5) << "t " << tr.t[i];
    // (4) The lead slows to 50 km/h: the host slows with it and keeps the gap.
    EXPECT_LT(std::abs(tr.v_host[at(100)] - tr.v_lead[at(100)]) * kmh, 1.5);
    EXPECT_LT(std::abs(tr.gap[at(100)] - tr.desired_gap[at(100)]), 1.0);
    EXPECT_EQ(tr.spacing_mode[at(100)], 1);
    // Never closer than 80 % of the desired gap while following, and no collision.
    for (std::size_t i = 0; i < tr.t.size(); ++i) {
        ASSERT_GT(tr.gap[i], 0) << "collision at " << tr.t[i];
        if (tr.spacing_mode[i] && tr.t[i] > 30) {
            ASSERT_GT(tr.gap[i], 0.8 * tr.desired_gap[i]) << "t " << tr.t[i];
        }
    }
}

TEST(AccClosedLoop, Ideal10msLoopOnTheOdeCar) {
    loop_config c;
    const loop_trace tr = run_loop(c);
    expect_paper_behaviour(tr, "10 ms, no delay, ode");
    RecordProperty("oscillation_kmh", std::to_string(oscillation_kmh(tr, 25, 44)));
}

TEST(AccClosedLoop, OnePeriodOfActuationDelayStillBehaves) {
    loop_config c;
    c.delay_us = 10000;
    const loop_trace tr = run_loop(c);
    expect_paper_behaviour(tr, "10 ms + 10 ms delay, ode");
    RecordProperty("oscillation_kmh", std::to_string(oscillation_kmh(tr, 25, 44)));
}

TEST(AccClosedLoop, PointMassPlantBehavesTheSame) {
    loop_config c;
    c.model = plant::host_model::longitudinal;
    expect_paper_behaviour(run_loop(c), "10 ms, no delay, longitudinal");
    c.delay_us = 10000;
    expect_paper_behaviour(run_loop(c), "10 ms + 10 ms delay, longitudinal");
}

TEST(AccClosedLoop, OscillationFigures) {
    // The three timings of the paper (unsynchronised 10 ms ~ one period of extra delay,
    // synchronised 10 ms, 5 ms on the faster network), with the lower level's
    // acceleration feedback on, retuned for 5 ms (gain 2 -> 4: half the loop delay allows
    // twice the feedback bandwidth at the same phase margin).
    struct run_case {
        const char* name;
        std::int64_t period_us, delay_us;
        double feedback;
    };
    const run_case cases[] = {{"10ms_delay10ms", 10000, 10000, 2}, {"10ms", 10000, 0, 2}, {"5ms_delay0.5ms", 5000, 500, 4}};
    double figures[3];
    for (int i = 0; i < 3; ++i) {
        loop_config c;
        c.period_us = cases[i].period_us;
        c.delay_us = cases[i].delay_us;
        c.acc.accel_feedback_gain = cases[i].feedback;
        const loop_trace tr = run_loop(c);
        expect_paper_behaviour(tr, cases[i].name);
        figures[i] = oscillation_kmh(tr, 25, 44);
        RecordProperty(std::string("oscillation_kmh_") + cases[i].name, std::to_string(figures[i]));
        std::printf("oscillation %-16s %.5f km/h\n", cases[i].name, figures[i]);
        // No sustained oscillation in any timing: far below the paper's 0.7 km/h HIL figure.
        EXPECT_LT(figures[i], 0.1);
    }
}

TEST(AccClosedLoop, Deterministic) {
    loop_config c;
    c.duration_s = 30;
    const loop_trace a = run_loop(c), b = run_loop(c);
    EXPECT_EQ(a.v_host, b.v_host);
    EXPECT_EQ(a.gap, b.gap);
}

} // namespace
} // namespace tte::components::test
