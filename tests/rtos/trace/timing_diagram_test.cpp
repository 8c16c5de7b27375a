// The Fig. 13-style timing diagram, and the VCD tracer's per-PE filtering.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rtos/kernel/rtos.h"
#include "rtos/trace/task_trace_vcd.h"
#include "rtos/trace/timing_diagram.h"
#include "tests/rtos/rtos_test_support.h"
#include "tests/support/test_paths.h"

namespace tte::rtos::test {
namespace {

std::size_t count(const std::string& text, const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(timing_diagram, lanes_jobs_and_runs_in_the_window) {
    rtos pe("pe", a_and_b());
    timing_diagram d(0, ms(12));
    pe.set_observer(&d);
    sc_core::sc_start(to_sc(ms(12)));
    ASSERT_EQ(d.lanes().size(), 2u);
    const auto& a = d.lanes()[0];
    const auto& b = d.lanes()[1];
    EXPECT_EQ(a.task, "A");
    EXPECT_EQ(b.task, "B");
    // Second jobs: A released at 10 ms, B at 10.5 ms; both fit before 12 ms.
    ASSERT_EQ(a.jobs.size(), 2u);
    ASSERT_EQ(b.jobs.size(), 2u);
    ASSERT_EQ(a.jobs[0].runs.size(), 1u);
    EXPECT_EQ(a.jobs[0].runs[0], std::make_pair(us(25), us(1045)));
    EXPECT_EQ(a.jobs[0].deadline, ms(10));
    EXPECT_EQ(b.jobs[0].runs[0], std::make_pair(us(1070), us(2070)));
    EXPECT_EQ(b.jobs[0].release, us(500));
    EXPECT_EQ(d.misses_in_window(), 0u);
    const std::string svg = d.svg("t");
    // 4 job boxes, 4 release ticks + 2 deadline lines in the window (10 ms, 10.5 ms; 20 ms and 20.5 ms are outside).
    EXPECT_EQ(count(svg, "fill=\"#1f77b4\""), 4u);
    EXPECT_EQ(count(svg, "stroke-dasharray"), 2u);
    EXPECT_EQ(count(svg, "<svg"), 1u);
    EXPECT_EQ(count(svg, "</svg>"), 1u);
}

TEST(timing_diagram, window_excludes_jobs_released_before_it) {
    rtos pe("pe", a_and_b());
    timing_diagram d(ms(10), ms(11));
    pe.set_observer(&d);
    sc_core::sc_start(to_sc(ms(12)));
    ASSERT_EQ(d.lanes()[0].jobs.size(), 1u);   // A's second job only
    EXPECT_EQ(d.lanes()[0].jobs[0].release, ms(10));
    EXPECT_EQ(d.lanes()[1].jobs.size(), 1u);   // B's second job, released 10.5 ms, still running at 11 ms
    EXPECT_TRUE(d.lanes()[1].jobs[0].runs.empty());
}

// One hub feeds every tracer; each VCD tracer must ignore the other PEs' events. PE q's only
// task is released at 3 ms: if p's tracer took it, p's state signal would change at 3 ms.
TEST(task_trace_vcd, ignores_events_of_other_pes) {
    const std::string dir = tte::test::scratch_dir("rtos_vcd_filter");
    sc_core::sc_trace_file* file = sc_core::sc_create_vcd_trace_file((dir + "/tasks").c_str());
    rtos p("p", a_and_b());
    rtos_params qp;
    qp.tasks = {{"A", ms(10), ms(3), 0, us(100), 0, execution_model::wcet, 1, {}}};
    rtos q("q", qp);
    task_trace_vcd vcd(file, p);
    task_observer_hub hub;
    hub.add(&vcd);
    p.set_observer(&hub);
    q.set_observer(&hub);
    sc_core::sc_start(to_sc(ms(5)));
    sc_core::sc_close_vcd_trace_file(file);
    std::ifstream in(dir + "/tasks.vcd");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("#25000000\n"), std::string::npos);      // p.A starts
    EXPECT_EQ(text.str().find("#3000000000\n"), std::string::npos);    // q.A's release: not p's
}

} // namespace
} // namespace tte::rtos::test
