// Issue 8 "Determinism": the same scenario and seed give byte-identical outputs — pcap, every
// CSV, the sync trace, the VCD, the plots — across runs, across --out directories and working
// directories; another seed draws other clock drifts and so changes the traces.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "tests/e2e/e2e_support.h"
#include "tests/support/test_paths.h"

namespace tte::test {
namespace {

namespace fs = std::filesystem;

const char* const scenario_args = " --quiet --duration '2 s' --set traces.sync=true";

std::set<std::string> files_in(const std::string& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

// run.txt without the two lines that are not the simulation's: wall/CPU time and the output path.
std::string run_txt_without_host_lines(const std::string& path) {
    std::string kept;
    for (const std::string& line : split(read_file(path), '\n'))
        if (line.rfind("simulated ", 0) != 0 && line.rfind("outputs in ", 0) != 0) kept += line + "\n";
    return kept;
}

// The "Clock drift at the end (ppm):" line of run.txt.
std::string drift_line(const std::string& path) {
    for (const std::string& line : split(read_file(path), '\n'))
        if (line.rfind("Clock drift", 0) == 0) return line;
    return "";
}

TEST(determinism, same_seed_identical_outputs_across_out_dirs_and_seed_changes_drifts) {
    const std::string scenario = source_path("topologies/acc_10ms_sync.yaml");
    // a: an absolute --out; b: a relative --out, from another working directory, nested deeper.
    const std::string a = scratch_dir("determinism_a");
    const std::string b_parent = scratch_dir("determinism_b");
    const std::string b = b_parent + "/nested/deeper/out";
    const std::string c = scratch_dir("determinism_seed2");
    std::string log;
    ASSERT_EQ(ttesim("run '" + scenario + "'" + scenario_args + " --out '" + a + "'", &log), 0) << log;
    ASSERT_EQ(run_command("cd '" + b_parent + "' && '" + ttesim_binary() + "' run '" + scenario + "'" + scenario_args +
                              " --out nested/deeper/out",
                          &log),
              0)
        << log;
    ASSERT_EQ(ttesim("run '" + scenario + "'" + scenario_args + " --seed 2 --out '" + c + "'", &log), 0) << log;

    const auto names = files_in(a);
    EXPECT_EQ(names, files_in(b));
    for (const char* expected : {"rt.sw.pcap", "sync.csv", "signals.csv", "tasks.csv", "tasks.vcd", "latency.csv",
                                 "drops.csv", "summary.json", "plant.json", "timing.svg", "velocity.svg", "run.txt"})
        EXPECT_EQ(names.count(expected), 1u) << expected << " missing from the run's outputs";
    for (const std::string& name : names) {
        if (name == "run.txt") {
            EXPECT_EQ(run_txt_without_host_lines(a + "/" + name), run_txt_without_host_lines(b + "/" + name));
            continue;
        }
        const std::string x = read_file(a + "/" + name);
        EXPECT_FALSE(x.empty()) << name;
        EXPECT_TRUE(x == read_file(b + "/" + name)) << name << " differs between --out directories";
    }
    // The VCD header carries no wall-clock date (SystemC writes one; the run blanks it).
    const std::string vcd = read_file(a + "/tasks.vcd");
    ASSERT_EQ(vcd.rfind("$date\n", 0), 0u);
    const std::size_t end = vcd.find("$end");
    ASSERT_NE(end, std::string::npos);
    EXPECT_EQ(vcd.substr(6, end - 6).find_first_not_of(" \n"), std::string::npos) << vcd.substr(0, end);

    // Seed 2: other drifts (every device's), hence other clock corrections and captures.
    const std::string d1 = drift_line(a + "/run.txt"), d2 = drift_line(c + "/run.txt");
    ASSERT_FALSE(d1.empty());
    const auto f1 = split(d1, ' '), f2 = split(d2, ' ');
    ASSERT_EQ(f1.size(), f2.size());
    ASSERT_EQ(f1.size(), 6u + 2 * 5);   // five devices
    for (std::size_t i = 6; i + 1 < f1.size(); i += 2) {   // "Clock drift at the end (ppm): name value ..."
        EXPECT_EQ(f1[i], f2[i]);
        EXPECT_NE(f1[i + 1], f2[i + 1]) << "drift of " << f1[i] << " unchanged by the seed";
    }
    EXPECT_NE(read_file(a + "/sync.csv"), read_file(c + "/sync.csv"));
    EXPECT_NE(read_file(a + "/rt.sw.pcap"), read_file(c + "/rt.sw.pcap"));
}

} // namespace
} // namespace tte::test
