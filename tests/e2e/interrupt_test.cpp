// Interrupted runs and failing outputs (issue 8, part 6): SIGINT/SIGTERM stop the simulation at
// the current time with every trace complete and readable, the summary written, exit 1; an
// output that cannot be created or written is a clear error naming it, never a silently
// truncated file.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/e2e/e2e_support.h"
#include "tests/support/test_paths.h"

namespace tte::test {
namespace {

// Starts a long run in the background, sends `signal` after `after` seconds, returns its exit status.
int interrupted_run(const std::string& scenario, const std::string& dir, const char* signal, const char* after) {
    const std::string cmd = "cd '" + source_path("") + "' && ( '" + ttesim_binary() + "' run " + scenario +
                            " --quiet --duration '1000 s' --out '" + dir + "' & pid=$!; sleep " + after + "; kill -" +
                            signal + " $pid; wait $pid )";
    return run_command(cmd);
}

bool ends_with_newline(const std::string& s) { return !s.empty() && s.back() == '\n'; }

TEST(interrupt, sigint_stops_cleanly_with_complete_outputs) {
    const std::string dir = scratch_dir("interrupt_int");
    EXPECT_EQ(interrupted_run("topologies/acc_10ms_sync.yaml", dir, "INT", "1.5"), 1);
    const std::string summary = read_file(dir + "/run.txt");
    EXPECT_NE(summary.find("(interrupted)"), std::string::npos) << summary;
    for (const char* csv : {"signals.csv", "tasks.csv", "latency.csv", "drops.csv"}) {
        const std::string text = read_file(dir + "/" + csv);
        EXPECT_TRUE(ends_with_newline(text)) << csv << " is cut in the middle of a line";
    }
    // About 1.5 s of wall time simulate a few seconds: thousands of plant steps recorded.
    EXPECT_GT(split(read_file(dir + "/signals.csv"), '\n').size(), 1000u);
    EXPECT_EQ(split(read_file(dir + "/drops.csv"), '\n').at(0), "time_ps,device,port,event,class,vl,seq,reason,fault");
    EXPECT_NE(read_file(dir + "/plant.json").find("\"interrupted\": true"), std::string::npos);
    EXPECT_NE(read_file(dir + "/timing.svg").find("</svg>"), std::string::npos);
    // The capture is a complete pcap: our reader and tshark read it to the end.
    std::string out;
    EXPECT_EQ(ttesim("delays '" + dir + "/rt.sw.pcap'", &out), 0) << out;
    if (have_tshark()) {
        EXPECT_EQ(run_command("tshark -r '" + dir + "/rt.sw.pcap' -c 1000000 > /dev/null 2>&1"), 0);
    }
}

TEST(interrupt, sigterm_too) {
    const std::string dir = scratch_dir("interrupt_term");
    EXPECT_EQ(interrupted_run("topologies/star.yaml", dir, "TERM", "1"), 1);
    EXPECT_NE(read_file(dir + "/run.txt").find("(interrupted)"), std::string::npos);
    std::string out;
    EXPECT_EQ(ttesim("delays '" + dir + "/node1.pcap'", &out), 0) << out;
}

// The synchronisation trace keeps its rows in a buffer of its own: an interrupted run still
// ends it with whole rows, every one of the seven fields.
TEST(interrupt, the_sync_trace_ends_with_whole_rows) {
    const std::string dir = scratch_dir("interrupt_sync");
    EXPECT_EQ(interrupted_run("topologies/sync_medium.yaml", dir, "INT", "1"), 1);
    const std::string text = read_file(dir + "/sync.csv");
    ASSERT_TRUE(ends_with_newline(text)) << "sync.csv is cut in the middle of a line";
    const auto rows = split(text, '\n');
    // About 1 s of wall time simulates tens of simulated seconds: thousands of clock steps.
    ASSERT_GT(rows.size(), 10000u);
    EXPECT_EQ(rows.at(0), "time_ps,device,event,from,to,value_ps,reason");
    for (std::size_t i = rows.size() - 100; i < rows.size(); ++i) {
        if (rows[i].empty()) continue;   // after the final newline
        EXPECT_EQ(split(rows[i], ',').size(), 7u) << "row " << i << ": " << rows[i];
    }
}

TEST(interrupt, an_output_directory_that_cannot_be_made_is_an_error_before_the_run) {
    std::string out;
    EXPECT_EQ(ttesim("run topologies/two_node_loop.yaml --out /proc/ttesim-no-such-dir", &out), 1);
    EXPECT_NE(out.find("cannot create output directory '/proc/ttesim-no-such-dir'"), std::string::npos) << out;
}

// A full disk: the signal trace goes to /dev/full, whose every write fails with ENOSPC.
TEST(interrupt, a_full_disk_is_an_error_naming_the_file) {
    const std::string dir = scratch_dir("interrupt_full");
    std::filesystem::create_symlink("/dev/full", dir + "/signals.csv");
    std::string out;
    EXPECT_EQ(ttesim("run topologies/acc_ideal.yaml --duration '2 s' --out '" + dir + "'", &out), 1) << out;
    EXPECT_NE(out.find("cannot write '" + dir + "/signals.csv'"), std::string::npos) << out;
}

} // namespace
} // namespace tte::test
