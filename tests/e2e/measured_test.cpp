// The measured suite's edges, run as a user would: without root it says why it skipped and
// exits 0 (nothing measured, nothing faked); a bad suite file is bad input; and delays from
// dumpcap's captures of the live network equal those from our own captures of the same
// frames (needs root and ip netns; skipped otherwise).
#include <gtest/gtest.h>

#include <sstream>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

namespace fs = std::filesystem;

bool can_run_live() {
    return geteuid() == 0 && run_command("ip netns list >/dev/null 2>&1") == 0;
}

// The flow lines of a `ttesim delays` table (without the summary line, which counts records).
std::string flow_lines(const std::string& table) {
    std::string out;
    for (const auto& l : split(table, '\n'))
        if (l.rfind("TT ", 0) == 0 || l.rfind("BE ", 0) == 0 || l.rfind("RC ", 0) == 0) out += l + "\n";
    return out;
}

TEST(measured, without_root_the_suite_is_skipped_with_the_reason_and_exit_zero) {
    if (geteuid() != 0 || run_command("command -v setpriv >/dev/null") != 0)
        GTEST_SKIP() << "needs root to drop to an unprivileged user (setpriv)";
    const std::string dir = scratch_dir("measured_unprivileged");
    fs::permissions(dir, fs::perms::all);
    std::string out;
    const int rc = run_command("cd '" + source_path("") + "' && setpriv --reuid=65534 --regid=65534 --clear-groups '" +
                                   ttesim_binary() + "' validate measured --out '" + dir + "/out'",
                               &out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("SKIPPED: not root"), std::string::npos) << out;
    EXPECT_EQ(out.find("PASS"), std::string::npos) << out;   // no result of any kind
    const std::string report = read_file(dir + "/out/report.md");
    EXPECT_NE(report.find("**Skipped:** not root"), std::string::npos) << report;
}

TEST(measured, a_bad_measured_suite_file_is_bad_input) {
    const std::string dir = scratch_dir("measured_bad");
    fs::create_directories(dir + "/suites/m");
    for (const char* f : {"live.sh", "equivalent.yaml", "README.md"})
        fs::copy_file(source_path(std::string("validation/measured/") + f), dir + "/suites/m/" + f);
    std::ofstream(dir + "/suites/m/suite.yaml") << "kind: measured\nlive: live.sh\nscenario: equivalent.yaml\n"
                                                   "sizes: [64 B, 32 B]\nframes_per_size: 100\nperiod: 1 ms\n"
                                                   "offset: 100 us\ncalibrate_at: 64 B\nslope_tolerance: 5 %\n"
                                                   "mean_tolerance: 10 %\n";
    std::string out;
    EXPECT_EQ(ttesim("validate m --suites '" + dir + "/suites' --out '" + dir + "/out'", &out), 2) << out;
    EXPECT_NE(out.find("suite.yaml:4:"), std::string::npos) << out;
    EXPECT_NE(out.find("'32 B' is not a frame size"), std::string::npos) << out;
}

TEST(measured, dumpcap_captures_give_the_same_delays_as_ours) {
    if (!can_run_live()) GTEST_SKIP() << "needs root and ip netns";
    if (run_command("command -v dumpcap >/dev/null") != 0) GTEST_SKIP() << "dumpcap is not installed";
    const std::string dir = scratch_dir("measured_dumpcap");
    const std::string bin = fs::path(ttesim_binary()).parent_path().string();
    std::string out;
    // 3 sizes x 100 frames: about 2 s of traffic.
    ASSERT_EQ(run_command("'" + source_path("validation/measured/live.sh") + "' --bin '" + bin + "' --out '" + dir +
                              "' --sizes 64,600,1518 --count 300 --dumpcap",
                          &out),
              0)
        << out;
    std::string ours, theirs;
    ASSERT_EQ(ttesim("delays '" + dir + "/rx.pcap' --from-send-stamp", &ours), 0) << ours;
    ASSERT_EQ(ttesim("delays '" + dir + "/rx_dumpcap.pcapng' --from-send-stamp", &theirs), 0) << theirs;
    EXPECT_NE(ours.find("TT 1518"), std::string::npos) << ours;
    EXPECT_EQ(flow_lines(ours), flow_lines(theirs)) << ours << "\n---\n" << theirs;
    // Two captures: our sender-side capture against either receiver capture.
    ASSERT_EQ(ttesim("delays '" + dir + "/tx.pcap' '" + dir + "/rx.pcap'", &ours), 0) << ours;
    ASSERT_EQ(ttesim("delays '" + dir + "/tx.pcap' '" + dir + "/rx_dumpcap.pcapng'", &theirs), 0) << theirs;
    EXPECT_EQ(flow_lines(ours), flow_lines(theirs)) << ours << "\n---\n" << theirs;
    // Most frames matched: a capture may start some frames late (under load, and in the
    // sanitizer build of .ci/sanitize, where the capture tools start 2-5x slower: 83 of 100
    // seen there); the comparison above is what this test is about.
    for (const std::string& line : split(ours, '\n'))
        if (line.rfind("TT ", 0) == 0) {
            std::istringstream f(line.substr(3));
            std::string size;
            long count = 0;
            f >> size >> count;
            EXPECT_GE(count, 75) << line;
        }
}

} // namespace
} // namespace tte::test
