// topologies/star.yaml is CoRE4INET's small_network With_Crosstraffic scenario; these tests
// check it against the figures of shared/docs/reference-scenarios.md, by running ttesim.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

// latency.csv columns: class,vl,source,destination,count,min_ps,mean_ps,max_ps,jitter_ps,stddev_ps
constexpr int col_count = 4, col_min = 5, col_max = 7;

TEST(star, hundred_seconds_deliver_the_reference_frame_counts_and_constant_tt_latency) {
    const std::string out = scratch_dir("star_100s");
    std::string log;
    ASSERT_EQ(ttesim("run topologies/star.yaml --quiet --set 'traces.pcap=[]' --out '" + out + "'", &log), 0) << log;
    auto rows = latency_rows(out + "/latency.csv");
    // Reference: vl_100 20,000 to node2 and to node3; vl_102 10,000 to node2; RC 100,000.
    ASSERT_TRUE(rows.count("TT 100 node1 node2")) << read_file(out + "/latency.csv");
    EXPECT_EQ(rows["TT 100 node1 node2"][col_count], "20000");
    EXPECT_EQ(rows["TT 100 node1 node3"][col_count], "20000");
    EXPECT_EQ(rows["TT 102 node1 node2"][col_count], "10000");
    EXPECT_EQ(rows["RC 101 node2 node3"][col_count], "100000");
    // TT latency, first bit at node1 to last bit at the receiver, is the same for every frame:
    // switch sends at 1024.96 us (VL 100) / 2049.96 us (VL 102) after sends at 1000 / 2025 us,
    // then 5.76 us on the wire + 50 ns (node2, 10 m) or 25 ns (node3, 5 m):
    // VL 100 -> node2: 24.96 + 5.76 + 0.05 = 30.77 us; -> node3: 30.745 us; VL 102 -> node2: 30.77 us.
    for (const auto& [key, expected] : std::map<std::string, std::string>{
             {"TT 100 node1 node2", "30770000"}, {"TT 100 node1 node3", "30745000"}, {"TT 102 node1 node2", "30770000"}}) {
        EXPECT_EQ(rows[key][col_min], expected) << key;
        EXPECT_EQ(rows[key][col_max], expected) << key;
    }
    // BE: 1518 B frames with gaps uniform in [200, 500] us: 100 s / 350 us = 285,714 per flow
    // (reference: about 285,600); the draw is random, so allow 0.5 %.
    for (const char* key : {"BE 0 node1 node2", "BE 1 node2 node3", "BE 2 node3 node1"}) {
        ASSERT_TRUE(rows.count(key)) << key;
        const double n = std::atof(rows[key][col_count].c_str());
        EXPECT_NEAR(n, 285714.0, 285714.0 * 0.005) << key;
    }
    // The reference run has no drops.
    EXPECT_NE(read_file(out + "/run.txt").find("no drops"), std::string::npos) << read_file(out + "/run.txt");
}

// Fields of every packet of a capture, one line per packet, tab-separated.
std::vector<std::vector<std::string>> tshark_fields(const std::string& pcap, const std::string& fields) {
    std::string out;
    // tshark's warnings (e.g. about running as root) go to stderr: keep them out of the fields.
    const int rc = run_command("(tshark -r '" + pcap + "' -o tte.ct_marker_value:0x03040506 -o tte.ct_mask_value:0xffffffff -T fields " +
                                   fields + " 2>/dev/null)",
                               &out);
    EXPECT_EQ(rc, 0) << out;
    std::vector<std::vector<std::string>> rows;
    for (const auto& line : split(out, '\n'))
        if (!line.empty()) rows.push_back(split(line, '\t'));
    return rows;
}

TEST(star, pcap_traces_decode_with_tshark_and_show_the_scheduled_one_hop_latency) {
    if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
    const std::string out = scratch_dir("star_pcap");
    std::string log;
    ASSERT_EQ(ttesim("run topologies/star.yaml --quiet --duration '50 ms' --out '" + out + "'", &log), 0) << log;
    // Critical frames in 50 ms. node1 sends VL 100 at 1, 6 .. 46 ms (10) and VL 102 at 2.025 ..
    // 42.025 ms (5): 15. switch1 sees those 15 arrive, sends VL 100 on to two ports (20) and VL 102
    // (5), and relays the RC frames produced at 0 .. 49 ms (50 in, 50 out): 140.
    for (const auto& [point, expected_critical] : {std::pair{"switch1", 140}, std::pair{"node1", 15}}) {
        const std::string file = out + "/" + point + ".pcap";
        const auto rows = tshark_fields(file, "-e frame.time_epoch -e eth.dst -e tte.ctid -e frame.len -e _ws.malformed");
        ASSERT_GT(rows.size(), 100u) << file;
        double last = 0;
        int critical = 0;
        for (const auto& r : rows) {
            ASSERT_GE(r.size(), 4u);
            const double t = std::atof(r[0].c_str());
            EXPECT_GE(t, last) << file << ": timestamps must not decrease";
            last = t;
            if (r.size() > 4) {
                EXPECT_TRUE(r[4].empty()) << file << ": malformed packet at " << r[0];
            }
            const bool ct = r[1].rfind("03:04:05:06", 0) == 0;
            if (ct) {
                ++critical;
                const long ctid = std::strtol(r[2].c_str(), nullptr, 0);   // tshark prints it in hex
                EXPECT_TRUE(ctid == 100 || ctid == 101 || ctid == 102) << "CT frame without a valid tte.ctid: " << r[2];
                EXPECT_EQ(r[3], "64");
            } else {
                EXPECT_TRUE(r[2].empty());
                EXPECT_EQ(r[3], "1518");
            }
        }
        EXPECT_EQ(critical, expected_critical) << file;
    }
    // Send to send: node1 sends VL 100 at 1000 us; switch1 receives its first bit 100 ns later
    // (20 m) and sends it on at 1024.96 us to node2 and node3 — 24.96 us after node1.
    const auto n1 = tshark_fields(out + "/node1.pcap", "-Y tte.ctid==100 -e frame.time_epoch");
    const auto sw = tshark_fields(out + "/switch1.pcap", "-Y tte.ctid==100 -e frame.time_epoch");
    ASSERT_GE(n1.size(), 1u);
    ASSERT_GE(sw.size(), 3u);
    EXPECT_EQ(n1[0][0], "0.001000000");
    EXPECT_EQ(sw[0][0], "0.001000100");
    EXPECT_EQ(sw[1][0], "0.001024960");
    EXPECT_EQ(sw[2][0], "0.001024960");
    // Period 0 repeats every 5 ms.
    EXPECT_EQ(n1[1][0], "0.006000000");
}

TEST(star, same_seed_gives_identical_traces_and_another_seed_changes_them) {
    const std::string a = scratch_dir("star_seed_a"), b = scratch_dir("star_seed_b"), c = scratch_dir("star_seed_c");
    std::string log;
    const std::string run = "run topologies/star.yaml --quiet --duration '200 ms' --out ";
    ASSERT_EQ(ttesim(run + "'" + a + "'", &log), 0) << log;
    ASSERT_EQ(ttesim(run + "'" + b + "'", &log), 0) << log;
    ASSERT_EQ(ttesim(run + "'" + c + "' --seed 2", &log), 0) << log;
    for (const char* f : {"/switch1.pcap", "/node1.pcap", "/latency.csv"}) {
        const std::string fa = read_file(a + f);
        EXPECT_FALSE(fa.empty()) << f;
        EXPECT_EQ(fa, read_file(b + f)) << f << " differs between two runs with the same seed";
    }
    EXPECT_NE(read_file(a + "/switch1.pcap"), read_file(c + "/switch1.pcap")) << "seed 2 drew the same BE gaps";
}

} // namespace
} // namespace tte::test
