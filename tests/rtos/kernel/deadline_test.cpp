// Deadline misses of an over-utilised set (U = 0.6 + 0.5 = 1.1), fixed priority, no overheads:
//   A: priority 2, period 10 ms, WCET 6 ms;  B: priority 1, period 10 ms, WCET 5 ms.
// B starts when A finishes (6 ms) and has done 4 ms of 5 at its deadline (10 ms).
#include <gtest/gtest.h>

#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;
std::string at(ps_t t, const char* task, k kind) { return task_recorder::line(t, task, kind); }

rtos_params over_utilised(overrun_policy policy) {
    rtos_params p;
    p.overrun = policy;
    p.tasks = {{"A", ms(10), 0, 0, ms(6), 0, execution_model::wcet, 2, {}},
               {"B", ms(10), 0, 0, ms(5), 0, execution_model::wcet, 1,
                [](job_context& ctx) { ctx.write("b_out", ctx.job()); }}};
    return p;
}

TEST(deadline, utilisation_of_the_set_exceeds_one) {
    EXPECT_DOUBLE_EQ(utilisation(over_utilised(overrun_policy::skip_release)), 1.1);
}

// Skip policy: the miss at 10 ms is reported at that instant; B's release at 10 ms finds the
// late job still active and is skipped; A preempts B, and B finishes late at 17 ms:
//    0 A, B released; A 0..6; B 6..10 (4 done).  10 B misses; A released, B's release
//    skipped; A preempts B; A 10..16; B 16..17.  20 both released again; the same repeats
//    with a miss at 30, 50, 70, 90 ms.
TEST(deadline, miss_is_detected_and_the_late_job_finishes) {
    task_recorder rec;
    rtos pe("pe", over_utilised(overrun_policy::skip_release));
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(95)));
    const std::vector<std::string> first_period = {
        at(0, "A", k::release),           at(0, "B", k::release),           at(0, "A", k::start),
        at(ms(6), "A", k::finish),        at(ms(6), "B", k::start),
        at(ms(10), "B", k::deadline_miss), at(ms(10), "A", k::release),      at(ms(10), "B", k::release_skipped),
        at(ms(10), "B", k::preempt),      at(ms(10), "A", k::start),
        at(ms(16), "A", k::finish),       at(ms(16), "B", k::resume),       at(ms(17), "B", k::finish),
    };
    EXPECT_EQ(rec.lines(ms(20)), first_period);
    EXPECT_EQ(rec.times("B", k::deadline_miss), (std::vector<ps_t>{ms(10), ms(30), ms(50), ms(70), ms(90)}));
    EXPECT_EQ(pe.stats().deadline_misses, 5u);
    EXPECT_EQ(pe.deadline_misses(1), 5u);
    EXPECT_EQ(pe.deadline_misses(0), 0u);
    EXPECT_EQ(pe.stats().skipped_releases, 5u);
    // The miss reports the deadline that passed.
    for (const record& r : rec.events) {
        if (r.kind == k::deadline_miss) {
            EXPECT_EQ(r.deadline, r.when);
        }
    }
    // Late jobs still publish their outputs when they finish.
    EXPECT_EQ(pe.memory().writes(*pe.memory().find("b_out")), rec.times("B", k::finish).size());
}

// Abort policy: the late job is stopped at its deadline and its outputs are discarded, so
// the next release finds B idle; B then misses every period (A 10..16, B 16..20: 4 of 5).
TEST(deadline, abort_policy_stops_the_late_job) {
    task_recorder rec;
    rtos pe("pe", over_utilised(overrun_policy::abort_at_deadline));
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(95)));
    const std::vector<std::string> around_10ms = {
        at(ms(10), "B", k::deadline_miss), at(ms(10), "B", k::abort), at(ms(10), "A", k::release),
        at(ms(10), "B", k::release),       at(ms(10), "A", k::start),
    };
    std::vector<std::string> got;
    for (const std::string& l : rec.lines(ms(10) + 1))
        if (l.rfind(std::to_string(ms(10)) + " ", 0) == 0) got.push_back(l);
    EXPECT_EQ(got, around_10ms);
    EXPECT_EQ(pe.stats().deadline_misses, 9u);   // 10, 20, ..., 90 ms
    EXPECT_EQ(pe.stats().aborts, 9u);
    EXPECT_EQ(pe.stats().skipped_releases, 0u);
    EXPECT_EQ(rec.times("B", k::finish).size(), 0u);
    EXPECT_EQ(pe.memory().find("b_out").has_value() ? pe.memory().writes(*pe.memory().find("b_out")) : 0u, 0u);
}

} // namespace
} // namespace tte::rtos::test
