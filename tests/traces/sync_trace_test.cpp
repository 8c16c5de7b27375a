// sync_trace fed by hand: the per-device summaries (only devices that reported, in index
// order), which clock steps count as corrections, and the CSV rows.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "tests/support/test_paths.h"
#include "traces/sync_trace.h"

namespace tte::traces {
namespace {

network_names eight_devices() {
    network_names n;
    for (int i = 0; i < 8; ++i) n.devices.push_back({"dev" + std::to_string(i), false, {}});
    return n;
}

TEST(sync_trace, only_devices_that_reported_have_a_summary) {
    const network_names names = eight_devices();
    sync_trace t("", names);
    EXPECT_EQ(t.device(0), nullptr);
    t.on_clock_step(5, 100, "adopt", 1'000);
    t.on_sync_state(2, sync_state::integrate, sync_state::sync, "enough", 2'000);
    EXPECT_EQ(t.device(0), nullptr);
    EXPECT_EQ(t.device(7), nullptr);
    EXPECT_EQ(t.device(300), nullptr);   // beyond every device: none, and no crash
    ASSERT_NE(t.device(5), nullptr);
    ASSERT_NE(t.device(2), nullptr);
    EXPECT_EQ(t.device(5)->clock_steps, 1u);
    EXPECT_EQ(t.device(5)->transitions, 0u);
    EXPECT_EQ(t.device(2)->state, sync_state::sync);
    EXPECT_EQ(t.device(2)->transitions, 1u);
}

TEST(sync_trace, a_correction_is_a_step_after_entering_sync_and_a_restart_is_counted) {
    const network_names names = eight_devices();
    sync_trace t("", names);
    t.on_clock_step(3, -9'000, "integrate", 500);               // not synchronised: no correction
    t.on_sync_state(3, sync_state::integrate, sync_state::sync, "x", 1'000);
    t.on_clock_step(3, 7'000, "adopt", 1'000);                  // at the instant of entering SYNC: no correction
    t.on_clock_step(3, -40, "correction", 2'000);
    t.on_clock_step(3, 25, "correction", 3'000);
    t.on_sync_state(3, sync_state::sync, sync_state::stable, "x", 4'000);
    t.on_sync_state(3, sync_state::stable, sync_state::integrate, "lost", 5'000);
    t.on_clock_step(3, 900, "integrate", 6'000);                // out of sync again: no correction
    const auto* d = t.device(3);
    ASSERT_NE(d, nullptr);
    EXPECT_EQ(d->clock_steps, 5u);
    EXPECT_EQ(d->largest_step_in_sync, 40);
    EXPECT_EQ(d->first_stable, 4'000);
    EXPECT_EQ(d->restarts, 1u);
    EXPECT_EQ(d->transitions, 3u);
    EXPECT_EQ(d->state, sync_state::integrate);
}

TEST(sync_trace, the_summary_lists_reporting_devices_in_index_order_and_the_file_has_every_row) {
    const network_names names = eight_devices();
    const std::string path = test::scratch_dir("sync_trace_rows") + "/sync.csv";
    sync_trace t(path, names);
    t.on_sync_state(6, sync_state::integrate, sync_state::stable, "six", 10);
    t.on_clock_step(1, -12, "one", 20);
    t.precision_sample(30, 480, 2);
    t.fault_marker(40, "dev1-dev6", true, "link down");
    std::ostringstream summary;
    t.print_summary(summary);
    const std::string s = summary.str();
    const auto one = s.find("dev1"), six = s.find("dev6");
    ASSERT_NE(one, std::string::npos) << s;
    ASSERT_NE(six, std::string::npos) << s;
    EXPECT_LT(one, six) << s;
    for (const char* absent : {"dev0", "dev2", "dev3", "dev4", "dev5", "dev7"})
        EXPECT_EQ(s.find(absent), std::string::npos) << absent << " never reported:\n" << s;
    t.close();
    std::ifstream in(path);
    std::stringstream file;
    file << in.rdbuf();
    EXPECT_EQ(file.str(),
              "time_ps,device,event,from,to,value_ps,reason\n"
              "10,dev6,state,INTEGRATE,STABLE,0,\"six\"\n"
              "20,dev1,clock,,,-12,\"one\"\n"
              "30,*,precision,,2,480,\"\"\n"
              "40,dev1-dev6,fault,,start,0,\"link down\"\n");
}

// Rows wait in the trace's own buffer: a write that fails when it is finally handed to the
// file (a full disk) is still an error naming the file at close().
TEST(sync_trace, a_failed_write_is_an_error_naming_the_file) {
    const network_names names = eight_devices();
    sync_trace t("/dev/full", names);
    t.on_clock_step(1, 5, "x", 10);
    try {
        t.close();
        FAIL() << "close() on /dev/full did not throw";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
    }
}

TEST(sync_trace, no_summary_before_any_report) {
    const network_names names = eight_devices();
    sync_trace t("", names);
    std::ostringstream summary;
    t.print_summary(summary);
    EXPECT_EQ(summary.str(), "");
}

} // namespace
} // namespace tte::traces
