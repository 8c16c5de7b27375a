// `ttesim validate` and `ttesim delays` as a user runs them: the analytical and reference
// suites pass and leave a report, a wrong expected value fails the run (exit 1), an unknown
// suite is bad input (exit 2); delays between two captures of a real run, and bad captures.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

TEST(validate, analytical_and_reference_suites_pass_and_write_the_report) {
    const std::string dir = scratch_dir("validate_suites");
    std::string out;
    ASSERT_EQ(ttesim("validate analytical reference --out '" + dir + "'", &out), 0) << out;
    EXPECT_NE(out.find("suite analytical"), std::string::npos) << out;
    EXPECT_NE(out.find("suite reference"), std::string::npos) << out;
    EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
    const std::string report = read_file(dir + "/report.md");
    ASSERT_FALSE(report.empty());
    for (const char* c : {"tt_1hop_10M_64B", "tt_1hop_1G_1518B", "tt_2switch_100M_64B", "rc_1hop_100M_64B_unloaded",
                          "rc_1hop_100M_64B_be_load_bound", "star_vl100_send_to_send_max", "star_vl100_latency_node2",
                          "star_100s_rc_vl101_node3", "slope_100M_1064B_minus_64B", "tt_3switch_100M_64B",
                          "tt_4switch_100M_1518B", "be_1hop_100M_64B_contention_bound", "be_line_rate_100M_1518B_count_50ms",
                          "tttech_switch_1G_1518B_at_bound", "fig6_step_124B_minus_123B", "fig6_slope_1518B_minus_124B"})
        EXPECT_NE(report.find(std::string("| ") + c + " |"), std::string::npos) << c << "\n" << report;
    EXPECT_NE(report.find("24.960000 us"), std::string::npos) << report;
    EXPECT_NE(report.find("90.080000 us"), std::string::npos) << report;   // the Fig. 6 step
    EXPECT_NE(report.find("All cases pass."), std::string::npos) << report;
}

TEST(validate, unknown_suite_is_bad_input) {
    std::string out;
    EXPECT_EQ(ttesim("validate no_such_suite --out '" + scratch_dir("validate_unknown") + "'", &out), 2);
    EXPECT_NE(out.find("unknown suite 'no_such_suite'"), std::string::npos) << out;
    EXPECT_EQ(ttesim("validate --help", &out), 0);
    EXPECT_NE(out.find("PASS/FAIL"), std::string::npos) << out;
}

// A suite whose expected value is off by one picosecond, and one with a broken case: a
// timing rule the model does not follow must show as FAIL and exit 1.
TEST(validate, a_wrong_expectation_fails_with_exit_one) {
    const std::string dir = scratch_dir("validate_wrong");
    std::filesystem::create_directories(dir + "/suites/wrong");
    std::ofstream(dir + "/suites/wrong/README.md") << "# wrong\n";
    std::ofstream(dir + "/suites/wrong/suite.yaml")
        << "title: off by one picosecond\n"
           "cases:\n"
           "  - { name: tt_1hop_100M_64B_plus_1ps, scenario: '" << source_path("validation/analytical/one_hop.yaml")
        << "',\n      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,\n"
           "      expected: 19.620001 us, tolerance: 0 ps }\n"
           "  - { name: tt_1hop_100M_64B_right, scenario: '" << source_path("validation/analytical/one_hop.yaml")
        << "',\n      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,\n"
           "      expected: 19.62 us, tolerance: 0 ps }\n";
    std::string out;
    EXPECT_EQ(ttesim("validate wrong --suites '" + dir + "/suites' --out '" + dir + "/out'", &out), 1) << out;
    EXPECT_NE(out.find("FAIL"), std::string::npos) << out;
    EXPECT_NE(out.find("1/2 passed"), std::string::npos) << out;
    const std::string report = read_file(dir + "/out/report.md");
    EXPECT_NE(report.find("**FAIL**"), std::string::npos) << report;

    std::ofstream(dir + "/suites/wrong/suite.yaml") << "cases: []\n";
    EXPECT_EQ(ttesim("validate wrong --suites '" + dir + "/suites' --out '" + dir + "/out'", &out), 2) << out;
    EXPECT_NE(out.find("suite.yaml"), std::string::npos) << out;
}

// The line of `case` in a validate table ("" if absent).
std::string table_line(const std::string& out, const std::string& name) {
    for (const auto& l : split(out, '\n'))
        if (l.find("  " + name + " ") != std::string::npos) return l;
    return "";
}

// Breaking a timing rule of the model makes the suite fail: ttesim-mutant-no-ifg is ttesim
// built with egress ports that free the transmitter after the frame instead of after frame +
// IFG (CMakeLists.txt, egress_port.cpp). Back-to-back 1518 B frames then come 122.08 us
// apart instead of 123.04 us, 408 frames arrive in 50 ms instead of 405, and the analytical
// suite says so and exits 1. TT latencies do not contain the IFG, so those cases still pass.
TEST(validate, a_model_without_the_inter_frame_gap_fails_the_analytical_suite) {
    const std::string mutant = std::filesystem::path(ttesim_binary()).parent_path().string() + "/ttesim-mutant-no-ifg";
    ASSERT_TRUE(std::filesystem::exists(mutant)) << mutant;
    std::string out;
    const int rc = run_command("cd '" + source_path("") + "' && '" + mutant + "' validate analytical --jobs 2 --out '" +
                                   scratch_dir("validate_no_ifg") + "'",
                               &out);
    EXPECT_EQ(rc, 1) << out;
    const std::string line = table_line(out, "be_line_rate_100M_1518B_count_50ms");
    EXPECT_NE(line.find("FAIL"), std::string::npos) << out;
    EXPECT_NE(line.find("408"), std::string::npos) << line;
    EXPECT_NE(table_line(out, "tt_1hop_100M_64B").find("PASS"), std::string::npos) << out;
    // The real model passes the same case.
    ASSERT_EQ(ttesim("validate analytical --jobs 2 --out '" + scratch_dir("validate_with_ifg") + "'", &out), 0) << out;
    EXPECT_NE(table_line(out, "be_line_rate_100M_1518B_count_50ms").find("PASS"), std::string::npos) << out;
}

TEST(delays, between_the_sender_and_the_switch_port_of_a_star_run) {
    const std::string dir = scratch_dir("delays_star");
    std::string out;
    ASSERT_EQ(ttesim("run topologies/star.yaml --quiet --duration '20 ms' --out '" + dir +
                         "' --set 'traces.pcap=[node1, switch1.node2]'",
                     &out),
              0)
        << out;
    ASSERT_EQ(ttesim("delays '" + dir + "/node1.pcap' '" + dir + "/switch1.node2.pcap' --csv '" + dir + "/d.csv'", &out),
              0)
        << out;
    EXPECT_NE(out.find("TT 100"), std::string::npos) << out;
    EXPECT_NE(out.find("24.960000"), std::string::npos) << out;
    const auto lines = split(read_file(dir + "/d.csv"), '\n');
    ASSERT_GE(lines.size(), 2u);
    EXPECT_EQ(lines[0], "flow,class,vl,count,min_ps,mean_ps,max_ps,jitter_ps,unmatched_a,unmatched_b");
    EXPECT_EQ(lines[1], "TT 100,TT,100,4,24960000,24960000.000,24960000,0,0,0");
}

TEST(delays, bad_captures_exit_two_naming_the_file) {
    const std::string dir = scratch_dir("delays_bad");
    std::ofstream(dir + "/notes.txt") << "not a capture\n";
    std::string out;
    EXPECT_EQ(ttesim("delays '" + dir + "/notes.txt' '" + dir + "/notes.txt'", &out), 2);
    EXPECT_NE(out.find("notes.txt"), std::string::npos) << out;
    EXPECT_EQ(ttesim("delays '" + dir + "/missing.pcap'", &out), 2);
    EXPECT_NE(out.find("missing.pcap"), std::string::npos) << out;
    EXPECT_EQ(ttesim("delays", &out), 2);
    EXPECT_EQ(ttesim("delays --help", &out), 0);
}

} // namespace
} // namespace tte::test
