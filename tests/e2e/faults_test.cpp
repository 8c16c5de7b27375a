// Scripted faults as a user sees them: `ttesim validate faults` prints the whole matrix and
// passes; a corrupting link leaves records Wireshark flags as bad FCS; fault markers in
// sync.csv and the fault column of drops.csv. Expected counts are derived in
// validation/faults/README.md.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "tests/e2e/e2e_support.h"

namespace tte::test {
namespace {

TEST(faults_e2e, validate_faults_prints_every_row_of_the_matrix_and_passes) {
    const std::string dir = scratch_dir("validate_faults");
    std::string out;
    ASSERT_EQ(ttesim("validate faults --jobs 2 --out '" + dir + "'", &out), 0) << out;
    EXPECT_NE(out.find("fault"), std::string::npos);
    EXPECT_NE(out.find("observed"), std::string::npos) << out;
    EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
    // Every case of suite.yaml is a row of the matrix, with PASS.
    const std::string suite = read_file(source_path("validation/faults/suite.yaml"));
    const std::regex name_re("- \\{ name: ([a-z0-9_]+),");
    int rows = 0;
    for (auto it = std::sregex_iterator(suite.begin(), suite.end(), name_re); it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[1];
        const std::regex row_re(" " + name + " .* PASS\n");
        EXPECT_TRUE(std::regex_search(out, row_re)) << name << " missing or not PASS";
        ++rows;
    }
    EXPECT_GE(rows, 50);
    EXPECT_NE(out.find(std::to_string(rows) + "/" + std::to_string(rows) + " passed"), std::string::npos) << out;
    const std::string report = read_file(dir + "/report.md");
    EXPECT_NE(report.find("| fault | case | expected | observed | result | source |"), std::string::npos);
    EXPECT_NE(report.find("| babbling RC idiot (es1, VL 20) | babble_rc_policed | = 2000 | 2000 | PASS |"), std::string::npos)
        << report;
}

TEST(faults_e2e, a_corrupted_frame_is_flagged_by_tshark_and_named_in_drops_csv) {
    const std::string dir = scratch_dir("faults_corrupt");
    std::string out;
    ASSERT_EQ(ttesim("run validation/faults/corrupt.yaml --quiet --out '" + dir + "' --set 'traces.pcap=[es3]'", &out), 0)
        << out;
    // drops.csv: 25 rows bad_fcs at es3, each naming the fault (README row corrupt_dropped).
    int named = 0;
    for (const auto& line : split(read_file(dir + "/drops.csv"), '\n'))
        if (line.find(",es3,sw1,drop,") != std::string::npos) {
            EXPECT_NE(line.find(",bad_fcs,link sw1-es3 corrupts 1 frame in 4"), std::string::npos) << line;
            ++named;
        }
    EXPECT_EQ(named, 25);
    // No synchronisation here: sync.csv holds just the fault's two markers.
    EXPECT_EQ(read_file(dir + "/sync.csv"),
              "time_ps,device,event,from,to,value_ps,reason\n"
              "20500000000,sw1-es3,fault,,start,0,\"link sw1-es3 corrupts 1 frame in 4\"\n"
              "60500000000,sw1-es3,fault,,end,0,\"link sw1-es3 corrupts 1 frame in 4\"\n");
    if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
    std::string bad, good;
    ASSERT_EQ(run_command("tshark -r '" + dir + "/es3.pcap' -o eth.fcs:Always -o eth.check_fcs:TRUE -Y 'eth.fcs.status == 0'"
                          " -T fields -e frame.number 2>/dev/null | wc -l",
                          &bad),
              0);
    ASSERT_EQ(run_command("tshark -r '" + dir + "/es3.pcap' -o eth.fcs:Always -o eth.check_fcs:TRUE -Y 'eth.fcs.status == 1'"
                          " -T fields -e frame.number 2>/dev/null | wc -l",
                          &good),
              0);
    EXPECT_EQ(std::stoi(bad), 25);
    // Received at es3 intact: 90 + 90 + 45 (es3 sends nothing).
    EXPECT_EQ(std::stoi(good), 225);
}

// Seeded corruption: the same seed drops the same frames, another seed others; the count is
// Binomial(100, 0.25) (mean 25, sigma 4.3): within 10..40 for any seed but a 1-in-10^4 one.
TEST(faults_e2e, seeded_corruption_is_deterministic_per_seed) {
    const std::string dir = scratch_dir("faults_corrupt_p");
    std::string text = read_file(source_path("validation/faults/corrupt.yaml"));
    const std::string every = "corrupt: { every: 4 }";
    ASSERT_NE(text.find(every), std::string::npos);
    text.replace(text.find(every), every.size(), "corrupt: { probability: 25 % }");
    {
        std::ofstream f(dir + "/p.yaml");
        f << text;
    }
    const auto drops = [&](const std::string& out, int seed) {
        std::string log;
        EXPECT_EQ(ttesim("run '" + dir + "/p.yaml' --quiet --seed " + std::to_string(seed) + " --out '" + dir + "/" + out + "'",
                         &log),
                  0)
            << log;
        return read_file(dir + "/" + out + "/drops.csv");
    };
    const std::string a = drops("a", 1), b = drops("b", 1), c = drops("c", 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    for (const std::string* d : {&a, &c}) {
        int n = 0;
        for (const auto& line : split(*d, '\n'))
            if (line.find(",bad_fcs,link sw1-es3 corrupts frames with probability 25 %") != std::string::npos) ++n;
        EXPECT_GE(n, 10);
        EXPECT_LE(n, 40);
        EXPECT_EQ(static_cast<std::size_t>(n) + 1, split(*d, '\n').size()) << "the header and these rows only";
    }
}

TEST(faults_e2e, every_fault_start_and_end_is_a_marker_in_sync_csv) {
    const std::string dir = scratch_dir("faults_markers");
    std::string out;
    ASSERT_EQ(ttesim("run validation/faults/link_cut.yaml --quiet --out '" + dir + "'", &out), 0) << out;
    const std::string csv = read_file(dir + "/sync.csv");
    EXPECT_NE(csv.find("30250000000,cm1-sm5,fault,,start,0,\"link cm1-sm5 down\"\n"), std::string::npos) << csv.substr(0, 400);
    EXPECT_NE(csv.find("50250000000,cm1-sm5,fault,,end,0,\"link cm1-sm5 down\"\n"), std::string::npos);
    // Every link_down drop names the cut; nothing else is blamed on it.
    for (const auto& line : split(read_file(dir + "/drops.csv"), '\n')) {
        if (line.empty() || line.rfind("time_ps", 0) == 0) continue;
        const bool cut = line.find(",link_down,") != std::string::npos;
        EXPECT_EQ(line.find("link cm1-sm5 down") != std::string::npos, cut) << line;
    }
}

} // namespace
} // namespace tte::test
