// `ttesim bench --quick` as CI runs it: it completes, and bench.json holds the reference,
// every case with traces off and with pcap on every port, and every target. No figure is
// compared with a time limit here (the targets are the benchmark's business); the test
// checks that the figures are complete and consistent with each other.
#include <gtest/gtest.h>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

TEST(bench, quick_run_writes_every_case_and_target) {
    const std::string dir = scratch_dir("bench_quick");
    std::string out;
    ASSERT_EQ(ttesim("bench --quick --out '" + dir + "'", &out), 0) << out;
    EXPECT_NE(out.find("Reference: bare SystemC kernel"), std::string::npos) << out;
    EXPECT_NE(out.find("Targets (issue 7)"), std::string::npos) << out;
    EXPECT_NE(read_file(dir + "/bench.txt").find("frame-hops"), std::string::npos);

    const YAML::Node j = YAML::LoadFile(dir + "/bench.json");
    EXPECT_TRUE(j["quick"].as<bool>());
    const double ref = j["reference"]["events_per_cpu_s"].as<double>();
    ASSERT_GT(ref, 0);
    EXPECT_NEAR(ref, j["reference"]["notifications"].as<double>() / j["reference"]["cpu_s"].as<double>(), ref * 1e-6);

    const std::set<std::string> cases = {"star",      "star_sync", "sync_medium", "acc_10ms",
                                         "acc_5ms",   "scale_16",  "scale_128",   "scale_1024"};
    std::map<std::string, int> seen;
    for (const auto& r : j["runs"]) {
        const std::string name = r["case"].as<std::string>() + "/" + r["traces"].as<std::string>();
        SCOPED_TRACE(name);
        ++seen[name];
        EXPECT_TRUE(r["ok"].as<bool>());
        const double hops = r["frame_hops"].as<double>(), cpu = r["cpu_s"].as<double>();
        EXPECT_GT(hops, 0);
        EXPECT_GT(cpu, 0);
        EXPECT_GT(r["wall_s"].as<double>(), 0);
        EXPECT_GT(r["simulated_s"].as<double>(), 0);
        EXPECT_GT(r["delta_cycles"].as<double>(), 0);
        EXPECT_GT(r["activations"].as<double>(), 0);
        EXPECT_GT(r["peak_rss_kib"].as<double>(), 0);
        EXPECT_GT(r["end_systems"].as<double>(), 0);
        EXPECT_NEAR(r["frame_hops_per_cpu_s"].as<double>(), hops / cpu, hops / cpu * 1e-6);
        // The ratio is against the bench's reference, the fastest of all reference runs, the one
        // measured just before this run among them.
        EXPECT_NEAR(r["ratio_to_reference"].as<double>(), hops / cpu / ref, hops / cpu / ref * 1e-6);
        const double before = r["reference_before_events_per_cpu_s"].as<double>();
        EXPECT_GT(before, 0);
        EXPECT_LE(before, ref * (1 + 1e-9));
        EXPECT_NEAR(r["simulated_s_per_wall_s"].as<double>(),
                    r["simulated_s"].as<double>() / r["wall_s"].as<double>(), 1e-6 * r["simulated_s_per_wall_s"].as<double>());
        if (r["traces"].as<std::string>() == "pcap") {
            EXPECT_GT(r["pcap_bytes"].as<double>(), 0);
        } else {
            EXPECT_EQ(r["pcap_bytes"].as<double>(), 0);
        }
    }
    for (const auto& c : cases) {
        for (const char* mode : {"off", "pcap"}) EXPECT_EQ(seen[c + "/" + mode], 1) << c << "/" << mode;
    }
    EXPECT_EQ(seen.size(), 2 * cases.size());
    // The same case simulates the same traffic with and without captures.
    std::map<std::string, double> hops_off;
    for (const auto& r : j["runs"])
        if (r["traces"].as<std::string>() == "off") hops_off[r["case"].as<std::string>()] = r["frame_hops"].as<double>();
    for (const auto& r : j["runs"]) {
        if (r["traces"].as<std::string>() != "pcap") continue;
        EXPECT_EQ(r["frame_hops"].as<double>(), hops_off[r["case"].as<std::string>()]) << r["case"].as<std::string>();
    }

    // Growth with size: CPU per hop at 1024 end systems over CPU per hop at 16.
    std::map<std::string, double> ns_off;
    for (const auto& r : j["runs"])
        if (r["traces"].as<std::string>() == "off") ns_off[r["case"].as<std::string>()] = r["cpu_ns_per_frame_hop"].as<double>();
    bool growth_seen = false;
    for (const auto& t : j["targets"]) {
        if (t["target"].as<std::string>() != "scale_1024 / scale_16, traces off: CPU per frame-hop") continue;
        growth_seen = true;
        const double expected = ns_off["scale_1024"] / ns_off["scale_16"];
        EXPECT_NEAR(t["value"].as<double>(), expected, expected * 1e-6);
    }
    EXPECT_TRUE(growth_seen);

    // Every target was evaluated (all its cases ran) and carries a verdict.
    ASSERT_GE(j["targets"].size(), 6u + cases.size());
    for (const auto& t : j["targets"]) {
        SCOPED_TRACE(t["target"].as<std::string>());
        ASSERT_FALSE(t["value"].IsNull());
        const double v = t["value"].as<double>(), limit = t["limit"].as<double>();
        EXPECT_EQ(t["met"].as<bool>(), t["at_least"].as<bool>() ? v >= limit : v <= limit);
    }
    // The generated scenarios stay for the user to rerun; the captures are gone.
    EXPECT_TRUE(std::filesystem::exists(dir + "/scenarios/scale_1024.yaml"));
    EXPECT_FALSE(std::filesystem::exists(dir + "/pcap"));
}

// --repeat: the reference and every case run N times; each figure is the fastest run's, and
// every run's time is in bench.json.
TEST(bench, repeat_reports_the_fastest_of_every_sample) {
    const std::string dir = scratch_dir("bench_repeat");
    std::string out;
    ASSERT_EQ(ttesim("bench --quick --case star --repeat 3 --out '" + dir + "'", &out), 0) << out;
    EXPECT_NE(out.find("(run 3 of 3)"), std::string::npos) << out;
    const YAML::Node j = YAML::LoadFile(dir + "/bench.json");
    EXPECT_EQ(j["repeat"].as<int>(), 3);
    const auto fastest = [](const YAML::Node& samples) {
        double m = samples[0].as<double>();
        for (const auto& v : samples) m = std::min(m, v.as<double>());
        return m;
    };
    // The reference: the fastest of 3 runs at the start and the one before each of the 6 case
    // runs (a quarter of the work each).
    const YAML::Node ref = j["reference"];
    ASSERT_EQ(ref["first_runs_cpu_s"].size(), 3u);
    EXPECT_EQ(ref["runs"].as<int>(), 3 + 2 * 3);
    double fastest_rate = ref["first_runs_notifications"].as<double>() / fastest(ref["first_runs_cpu_s"]);
    for (const auto& r : j["runs"]) {
        ASSERT_EQ(r["reference_before_samples"].size(), 3u);
        for (const auto& v : r["reference_before_samples"]) fastest_rate = std::max(fastest_rate, v.as<double>());
    }
    EXPECT_NEAR(ref["events_per_cpu_s"].as<double>(), fastest_rate, fastest_rate * 1e-6);
    ASSERT_EQ(j["runs"].size(), 2u);
    for (const auto& r : j["runs"]) {
        SCOPED_TRACE(r["traces"].as<std::string>());
        ASSERT_EQ(r["cpu_s_samples"].size(), 3u);
        ASSERT_EQ(r["wall_s_samples"].size(), 3u);
        EXPECT_EQ(r["cpu_s"].as<double>(), fastest(r["cpu_s_samples"]));
        for (const auto& v : r["cpu_s_samples"]) EXPECT_GT(v.as<double>(), 0);
    }
}

// Without --repeat, a case with a run shorter than 0.1 s wall among its first three runs 10
// times instead of 3 (a few tens of milliseconds move too much with the machine's load for
// three samples). Whether star.yaml's 10 s is that short depends on the build (sanitizers)
// and the machine's load (the first run can be long and the second short): the rule is
// checked against the samples recorded.
TEST(bench, short_runs_without_repeat_get_ten_samples) {
    const std::string dir = scratch_dir("bench_short");
    std::string out;
    ASSERT_EQ(ttesim("bench --case star --traces off --out '" + dir + "'", &out), 0) << out;
    const YAML::Node j = YAML::LoadFile(dir + "/bench.json");
    EXPECT_EQ(j["repeat"].as<int>(), 3);
    EXPECT_FALSE(j["repeat_given"].as<bool>());
    EXPECT_EQ(j["short_run_repeats"].as<int>(), 10);
    ASSERT_EQ(j["runs"].size(), 1u);
    const YAML::Node walls = j["runs"][0]["wall_s_samples"];
    ASSERT_GE(walls.size(), 3u);
    bool short_run = false;
    std::string first_three;
    for (std::size_t k = 0; k < 3; ++k) {
        short_run = short_run || walls[k].as<double>() < j["short_run_wall_s"].as<double>();
        first_three += " " + walls[k].as<std::string>();
    }
    EXPECT_EQ(walls.size(), short_run ? 10u : 3u) << "first runs" << first_three << " s wall";
    EXPECT_EQ(j["runs"][0]["cpu_s_samples"].size(), walls.size());
}

TEST(bench, usage_errors_exit_two) {
    std::string out;
    EXPECT_EQ(ttesim("bench --case no_such_case --out '" + scratch_dir("bench_usage") + "'", &out), 2);
    EXPECT_NE(out.find("unknown case 'no_such_case'"), std::string::npos) << out;
    EXPECT_EQ(ttesim("bench --traces sometimes", &out), 2);
    EXPECT_EQ(ttesim("bench --repeat 0", &out), 2);
    EXPECT_NE(out.find("--repeat must be 1..100"), std::string::npos) << out;
    EXPECT_EQ(ttesim("bench --help", &out), 0);
    EXPECT_NE(out.find("--quick"), std::string::npos) << out;
    EXPECT_EQ(ttesim("bench --list", &out), 0);
    EXPECT_NE(out.find("scale_1024"), std::string::npos) << out;
}

} // namespace
} // namespace tte::test
