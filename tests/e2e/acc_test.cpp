// The ACC case study end to end (issue 5): the four variants of topologies/ for their full
// 100 s, checked against the driving behaviours of paper §5.2, the time-gap policy, the
// platform's deadlines and each other. Expected values come from the scenario (set speed
// 80 km/h, time gap 1.5 s, standstill 5 m, lead profile), not from earlier runs.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "tests/e2e/e2e_support.h"
#include "tests/support/test_paths.h"

namespace tte::test {
namespace {

struct run_result {
    std::vector<double> t, v_host, v_lead, gap;   // km/h for speeds
    YAML::Node plant;
};

run_result run_variant(const std::string& name, const std::string& extra = "") {
    const std::string dir = scratch_dir("acc_" + name);
    std::string out;
    const int rc = ttesim("run " + source_path("topologies/" + name + ".yaml") + " --quiet --out " + dir + extra, &out);
    EXPECT_EQ(rc, 0) << out;
    run_result r;
    r.plant = YAML::LoadFile(dir + "/plant.json");
    const auto lines = split(read_file(dir + "/signals.csv"), '\n');
    const auto header = split(lines.at(0), ',');
    auto col = [&header](const std::string& n) {
        return static_cast<std::size_t>(std::find(header.begin(), header.end(), n) - header.begin());
    };
    const std::size_t cv = col("plant.v_host"), cl = col("plant.v_lead"), cg = col("plant.gap");
    for (std::size_t i = 1; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        const auto f = split(lines[i], ',');
        r.t.push_back(std::stod(f[0]));
        r.v_host.push_back(3.6 * std::stod(f.at(cv)));
        r.v_lead.push_back(3.6 * std::stod(f.at(cl)));
        r.gap.push_back(std::stod(f.at(cg)));
    }
    return r;
}

// Value at time `s` (samples every 1 ms from 1 ms).
double at(const std::vector<double>& x, double s) { return x.at(static_cast<std::size_t>(std::lround(s * 1000)) - 1); }
double max_between(const std::vector<double>& x, double a, double b) {
    double m = -1e300;
    for (double s = a; s <= b; s += 0.001) m = std::max(m, at(x, s));
    return m;
}
double desired_gap(double v_kmh) { return 5.0 + 1.5 * v_kmh / 3.6; }

void expect_driving_behaviours(const run_result& r, const std::string& name) {
    SCOPED_TRACE(name);
    ASSERT_EQ(r.t.size(), 100000u);
    // (1) No target at first (lead 130 m ahead, radar 100 m): up to the set speed and never above it.
    EXPECT_LE(max_between(r.v_host, 0.001, 100), 80.0 + 0.05);
    EXPECT_GT(max_between(r.v_host, 0.001, 15), 79.0);
    // (2) Behind the slower lead (60 km/h until 50 s): its speed at the time-gap distance.
    EXPECT_NEAR(at(r.v_host, 45), 60.0, 0.2);
    EXPECT_NEAR(at(r.gap, 45), desired_gap(at(r.v_host, 45)), 1.0);
    // (3) The lead speeds up to 90 km/h (50-60 s) and holds until 75 s: the host follows up to 80 km/h only.
    EXPECT_LE(max_between(r.v_host, 50, 75), 80.0 + 0.05);
    EXPECT_GT(at(r.v_host, 74), 79.0);
    EXPECT_GT(at(r.v_lead, 74), 89.9);
    // (4) The lead slows to 50 km/h (75-85 s): the host slows with it and keeps the gap.
    EXPECT_NEAR(at(r.v_host, 100), 50.0, 1.0);
    EXPECT_NEAR(at(r.gap, 100), desired_gap(at(r.v_host, 100)), 1.5);
    // No collision: the gap never closes below the standstill distance.
    EXPECT_GT(*std::min_element(r.gap.begin(), r.gap.end()), 5.0);
    EXPECT_EQ(r.plant["collision"].as<int>(), 0);
    EXPECT_EQ(r.plant["deadline_misses"].as<int>(), 0);
}

// One test runs all four (each ~1-5 s CPU): the ordering needs them side by side.
TEST(acc, four_variants_drive_as_the_paper_describes_and_order_by_platform_delay) {
    const run_result ideal = run_variant("acc_ideal");
    const run_result hil = run_variant("acc_10ms");
    const run_result sync = run_variant("acc_10ms_sync");
    const run_result fast = run_variant("acc_5ms");
    expect_driving_behaviours(ideal, "acc_ideal");
    expect_driving_behaviours(hil, "acc_10ms");
    expect_driving_behaviours(sync, "acc_10ms_sync");
    expect_driving_behaviours(fast, "acc_5ms");
    const double o_ideal = ideal.plant["oscillation_kmh"].as<double>();
    const double o_hil = hil.plant["oscillation_kmh"].as<double>();
    const double o_sync = sync.plant["oscillation_kmh"].as<double>();
    const double o_fast = fast.plant["oscillation_kmh"].as<double>();
    // Paper §5.2-5.3: the unsynchronised RT target (control delay ~14 ms instead of ~4 ms)
    // oscillates most, the synchronised 10 ms design less, the 5 ms design least (the sensor
    // noise each sample carries is held half as long). With the scenarios' seed 1.
    EXPECT_GT(o_hil, 1.2 * o_sync) << o_hil << " vs " << o_sync;
    EXPECT_GT(o_sync, 1.2 * o_fast) << o_sync << " vs " << o_fast;
    // The reference samples every 10 ms too, so it is no better than the 5 ms design.
    EXPECT_GT(o_ideal, o_fast) << o_ideal << " vs " << o_fast;
}

// Same scenario and seed: byte-identical signals, tasks and pcap; another seed draws other
// drifts, which move the synchronised clocks and so the frame times in the capture.
TEST(acc, same_seed_same_outputs) {
    auto files = [](const std::string& tag, const std::string& extra) {
        const std::string dir = scratch_dir("acc_det_" + tag);
        EXPECT_EQ(ttesim("run " + source_path("topologies/acc_10ms.yaml") + " --quiet --duration '3 s' --out " + dir + extra), 0);
        return std::vector<std::string>{read_file(dir + "/signals.csv"), read_file(dir + "/tasks.csv"),
                                        read_file(dir + "/rt.sw.pcap")};
    };
    const auto a = files("a", ""), b = files("b", ""), c = files("c", " --seed 7");
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_FALSE(a[i].empty());
        EXPECT_EQ(a[i], b[i]) << "output " << i << " differs between two runs with the same seed";
    }
    EXPECT_NE(a[2], c[2]) << "a different seed left the capture unchanged";
}

// Paper Fig. 13: the timing diagram of the synchronised set-up, every task meeting its deadline.
TEST(acc, timing_diagram_of_the_synchronised_setup) {
    const std::string dir = scratch_dir("acc_timing");
    ASSERT_EQ(ttesim("run " + source_path("topologies/acc_10ms_sync.yaml") + " --quiet --duration '1 s' --out " + dir), 0);
    const std::string svg = read_file(dir + "/timing.svg");
    for (const char* task : {"InputHandler", "OutputHandler", "InstrClstrSens", "InstrClstrAct", "UpperLevelController",
                             "LowLevelController", "SpeedIsr", "RadarIsr"})
        EXPECT_NE(svg.find(task), std::string::npos) << task;
    EXPECT_EQ(svg.find("#d62728"), std::string::npos) << "a deadline was missed";
    EXPECT_NE(read_file(dir + "/tasks.vcd").find("UpperLevelController"), std::string::npos);
}

// Release times of one task from tasks.csv, in ps.
std::vector<long long> releases(const std::string& csv, const std::string& pe, const std::string& task) {
    std::vector<long long> out;
    for (const std::string& line : split(csv, '\n')) {
        const auto f = split(line, ',');
        if (f.size() >= 4 && f[1] == pe && f[2] == task && f[3] == "release") out.push_back(std::stoll(f[0]));
    }
    return out;
}

// Issue 4 "clock synchronisation of the PE", under the real AS6802 service: the PEs of ecu2 and
// ecu3 run on their end systems' clocks, which drift by 5..50 ppm and are stepped every
// integration cycle; their releases stay on the global time base (UpperLevelController at 2 ms,
// LowLevelController at 3 ms of every period: 1 ms apart to within 1 us, the order of the
// synchronisation precision). The RT target of acc_10ms runs on its own clock (35 ppm, phase
// 5 ms): its releases are exactly where that clock alone puts them.
TEST(acc, synchronised_and_independent_pe_clocks) {
    const std::string dir = scratch_dir("acc_clocks");
    ASSERT_EQ(ttesim("run " + source_path("topologies/acc_10ms.yaml") + " --quiet --duration '10 s' --out " + dir), 0);
    const std::string csv = read_file(dir + "/tasks.csv");
    const auto upper = releases(csv, "net.ecu2_pe", "UpperLevelController");
    const auto lower = releases(csv, "net.ecu3_pe", "LowLevelController");
    ASSERT_GE(upper.size(), 999u);
    ASSERT_EQ(upper.size(), lower.size());
    long long worst = 0;
    for (std::size_t k = 0; k < upper.size(); ++k) worst = std::max(worst, std::llabs(lower[k] - upper[k] - 1'000'000'000LL));
    EXPECT_LT(worst, 1'000'000LL) << "worst deviation from 1 ms: " << worst << " ps";
    // Independent: local = 5 ms + sim (1 + 35e-6); InputHandler at local 200 us + k 10 ms. The first
    // release at or after local 5 ms is 10.2 ms; sim_at(L) = ceil((L - 5 ms) * 1e9 / (1e9 + 35000)).
    const auto input = releases(csv, "net.rt_pe", "InputHandler");
    ASSERT_GE(input.size(), 999u);
    for (std::size_t j = 0; j < input.size(); ++j) {
        const __int128 local = 10'200'000'000LL + static_cast<__int128>(j) * 10'000'000'000LL;
        const __int128 num = (local - 5'000'000'000LL) * 1'000'000'000LL, den = 1'000'035'000LL;
        const long long expected = static_cast<long long>((num + den - 1) / den);
        ASSERT_EQ(input[j], expected) << "job " << j + 1;
    }
}

} // namespace
} // namespace tte::test
