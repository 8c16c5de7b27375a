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

// The kernel line of run.txt: "kernel: N delta cycles, ...".
std::uint64_t delta_cycles(const std::string& path) {
    for (const std::string& line : split(read_file(path), '\n'))
        if (line.rfind("kernel: ", 0) == 0) return std::stoull(line.substr(8));
    return 0;
}

// "..., N calendar events (M ahead of the kernel)" of the kernel line: (N, M).
std::pair<std::uint64_t, std::uint64_t> calendar_counts(const std::string& path) {
    for (const std::string& line : split(read_file(path), '\n')) {
        if (line.rfind("kernel: ", 0) != 0) continue;
        const std::size_t events = line.find(" calendar events (");
        if (events == std::string::npos) return {0, 0};
        const std::size_t start = line.rfind(' ', events - 1) + 1;
        return {std::stoull(line.substr(start, events - start)),
                std::stoull(line.substr(events + std::string(" calendar events (").size()))};
    }
    return {0, 0};
}

// Running ahead (ttethernet/core/calendar.h) serves network events between two kernel
// activities without returning to the kernel; it must change no output. Checked on a
// co-simulation (RTOS nodes on synchronised clocks, plant, sensors: SystemC processes
// interleaved with the network), a network with pcap captures, and scripted faults (a link
// cut and an SM restart acting from SystemC processes).
TEST(determinism, running_ahead_changes_no_output) {
    struct one_case {
        const char* name;
        const char* file;
        const char* args;
    };
    const one_case cases[] = {
        {"acc", "topologies/acc_10ms_sync.yaml", " --quiet --duration '2 s' --set traces.sync=true"},
        {"star", "topologies/star.yaml", " --quiet --duration '500 ms'"},
        {"link_cut", "validation/faults/link_cut.yaml", " --quiet"},
        {"restart", "validation/faults/restart.yaml", " --quiet"},
    };
    for (const one_case& c : cases) {
        const std::string ahead = scratch_dir(std::string("ahead_") + c.name);
        const std::string plain = scratch_dir(std::string("plain_") + c.name);
        const std::string run = "run '" + source_path(c.file) + "'" + c.args;
        std::string log;
        ASSERT_EQ(ttesim(run + " --out '" + ahead + "'", &log), 0) << c.name << ": " << log;
        ASSERT_EQ(ttesim(run + " --no-run-ahead --out '" + plain + "'", &log), 0) << c.name << ": " << log;
        const auto names = files_in(ahead);
        EXPECT_EQ(names, files_in(plain)) << c.name;
        EXPECT_GE(names.size(), 4u) << c.name;
        for (const std::string& name : names) {
            if (name == "run.txt") continue;
            const std::string x = read_file(ahead + "/" + name);
            EXPECT_FALSE(x.empty()) << c.name << "/" << name;
            EXPECT_TRUE(x == read_file(plain + "/" + name)) << c.name << "/" << name << " differs when running ahead";
        }
        // run.txt: the same but for the kernel line, whose delta cycles running ahead saves.
        const auto without_kernel_line = [](const std::string& path) {
            std::string kept;
            for (const std::string& line : split(run_txt_without_host_lines(path), '\n'))
                if (line.rfind("kernel: ", 0) != 0) kept += line + "\n";
            return kept;
        };
        EXPECT_EQ(without_kernel_line(ahead + "/run.txt"), without_kernel_line(plain + "/run.txt")) << c.name;
        const std::uint64_t d_ahead = delta_cycles(ahead + "/run.txt"), d_plain = delta_cycles(plain + "/run.txt");
        EXPECT_GT(d_plain, 0u) << c.name;
        EXPECT_LT(d_ahead, d_plain * 3 / 4) << c.name << ": running ahead saved few kernel delta cycles";
        // The same calendar events either way; only where they were served differs.
        const auto [events_ahead_mode, served_ahead] = calendar_counts(ahead + "/run.txt");
        const auto [events_plain_mode, served_ahead_plain] = calendar_counts(plain + "/run.txt");
        EXPECT_GT(events_plain_mode, 0u) << c.name;
        EXPECT_EQ(events_ahead_mode, events_plain_mode) << c.name;
        EXPECT_GT(served_ahead, events_ahead_mode / 2) << c.name;
        EXPECT_EQ(served_ahead_plain, 0u) << c.name;
    }
}

} // namespace
} // namespace tte::test
