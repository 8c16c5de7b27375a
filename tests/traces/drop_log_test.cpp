// The drop trace: one CSV row per drop or abort, with the reason.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_paths.h"
#include "tests/traces/trace_test_frames.h"
#include "traces/drop_log.h"

namespace tte {
namespace {

std::string read_all(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(drop_log, writes_one_row_per_drop_and_abort_with_reason_and_port) {
    const network_names names = test::test_network();
    frame_pool pool;
    const std::string path = test::scratch_dir("drop_log") + "/drops.csv";
    {
        traces::drop_log log(path, names);
        auto f = test::be_frame(pool, 3, 1518, 42);
        log.on_drop({test::sw0, 1}, *f, drop_reason::queue_full, 1'234'567);
        log.on_abort({test::sw0, 0}, *f, 1'000'000, 2'000'000);
        log.on_transmit({test::sw0, 0}, *f, 0, 1);   // not a drop: no row
        EXPECT_EQ(log.rows(), 2u);
        log.close();
    }
    const auto& sw = names.devices[test::sw0];
    EXPECT_EQ(read_all(path), "time_ps,device,port,event,class,vl,seq,reason,fault\n"
                       "1234567," + sw.name + "," + sw.ports[1].peer + ",drop,BE,3,42,queue_full,\n"
                       "2000000," + sw.name + "," + sw.ports[0].peer + ",abort,BE,3,42,,\n");
}

TEST(drop_log, the_fault_column_names_what_the_lookup_says_and_stays_empty_otherwise) {
    const network_names names = test::test_network();
    frame_pool pool;
    const std::string path = test::scratch_dir("drop_log_fault") + "/drops.csv";
    {
        traces::drop_log log(path, names);
        // The lookup blames link faults only, and sees every drop's port, frame and time.
        log.set_fault_lookup([](port_id at, const frame& f, drop_reason why, ps_t when) -> const char* {
            return why == drop_reason::link_down && at.port == 1 && f.seq == 42 && when == 5 ? "link x-y down" : nullptr;
        });
        auto f = test::be_frame(pool, 3, 64, 42);
        log.on_drop({test::sw0, 1}, *f, drop_reason::link_down, 5);
        log.on_drop({test::sw0, 1}, *f, drop_reason::queue_full, 6);
        log.close();
    }
    const auto& sw = names.devices[test::sw0];
    EXPECT_EQ(read_all(path), "time_ps,device,port,event,class,vl,seq,reason,fault\n"
                       "5," + sw.name + "," + sw.ports[1].peer + ",drop,BE,3,42,link_down,link x-y down\n"
                       "6," + sw.name + "," + sw.ports[1].peer + ",drop,BE,3,42,queue_full,\n");
}

TEST(drop_log, unwritable_path_names_the_file) {
    const network_names names = test::test_network();
    try {
        traces::drop_log log("/nonexistent-dir/drops.csv", names);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/drops.csv"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace tte
