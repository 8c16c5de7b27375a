// The task trace writers: CSV rows in report order, and VCD signals through sc_trace.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rtos/kernel/rtos.h"
#include "rtos/trace/task_trace_csv.h"
#include "rtos/trace/task_trace_vcd.h"
#include "tests/rtos/rtos_test_support.h"
#include "tests/support/test_paths.h"

namespace tte::rtos::test {
namespace {

TEST(task_trace, csv_rows) {
    std::ostringstream out;
    task_trace_csv csv(out);
    rtos pe("pe", a_and_b());
    pe.set_observer(&csv);
    sc_core::sc_start(to_sc(ms(5)));
    EXPECT_EQ(out.str(),
              "time_ps,pe,task,event,job,deadline_ps,execution_ps\n"
              "0,pe,A,release,1,10000000000,1000000000\n"
              "0,pe,(kernel),scheduling,,,20000000\n"
              "20000000,pe,(kernel),context_switch,,,5000000\n"
              "25000000,pe,A,start,1,10000000000,1000000000\n"
              "500000000,pe,B,release,1,10500000000,1000000000\n"
              "500000000,pe,(kernel),scheduling,,,20000000\n"
              "1045000000,pe,A,finish,1,10000000000,1000000000\n"
              "1045000000,pe,(kernel),scheduling,,,20000000\n"
              "1065000000,pe,(kernel),context_switch,,,5000000\n"
              "1070000000,pe,B,start,1,10500000000,1000000000\n"
              "2070000000,pe,B,finish,1,10500000000,1000000000\n"
              "2070000000,pe,(kernel),scheduling,,,20000000\n");
}

TEST(task_trace, vcd_signals_with_a_hub) {
    const std::string dir = tte::test::scratch_dir("rtos_task_trace_vcd");
    sc_core::sc_trace_file* file = sc_core::sc_create_vcd_trace_file((dir + "/tasks").c_str());
    rtos pe("pe", a_and_b());
    task_trace_vcd vcd(file, pe);
    task_recorder rec;
    task_observer_hub hub;
    hub.add(&vcd);
    hub.add(&rec);
    pe.set_observer(&hub);
    sc_core::sc_start(to_sc(ms(5)));
    sc_core::sc_close_vcd_trace_file(file);

    std::ifstream in(dir + "/tasks.vcd");
    ASSERT_TRUE(in.good());
    std::stringstream text;
    text << in.rdbuf();
    const std::string vcd_text = text.str();
    EXPECT_NE(vcd_text.find("state"), std::string::npos);
    EXPECT_NE(vcd_text.find("deadline_misses"), std::string::npos);
    EXPECT_NE(vcd_text.find("$enddefinitions"), std::string::npos);
    // Time stamps of the state changes are there (1 ps resolution): A starts at 25 us.
    EXPECT_NE(vcd_text.find("#25000000\n"), std::string::npos);
    EXPECT_EQ(rec.events.size(), 6u);   // the hub fed both observers
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// SystemC stamps the wall-clock date into the header: blanked, same length, nothing else touched.
TEST(task_trace, vcd_date_is_blanked_in_place) {
    const std::string dir = tte::test::scratch_dir("rtos_vcd_date");
    const std::string header = "$date\n     Dec 13, 2026       15:17:50\n$end\n\n$version\n SystemC\n$end\n";
    const std::string body = "#0\nb0 aaaaa\n#1000\nb1 aaaaa\n";
    write(dir + "/a.vcd", header + body);
    blank_vcd_date(dir + "/a.vcd");
    EXPECT_EQ(slurp(dir + "/a.vcd"),
              "$date\n                                \n$end\n\n$version\n SystemC\n$end\n" + body);
    // Without a $date block (or with no $end after it) the file is left alone.
    write(dir + "/b.vcd", "$version\n SystemC\n$end\n" + body);
    blank_vcd_date(dir + "/b.vcd");
    EXPECT_EQ(slurp(dir + "/b.vcd"), "$version\n SystemC\n$end\n" + body);
    write(dir + "/c.vcd", "$date\n     Dec 13");
    blank_vcd_date(dir + "/c.vcd");
    EXPECT_EQ(slurp(dir + "/c.vcd"), "$date\n     Dec 13");
    EXPECT_THROW(blank_vcd_date(dir + "/missing/x.vcd"), std::runtime_error);
}

} // namespace
} // namespace tte::rtos::test
