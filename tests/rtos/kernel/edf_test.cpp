// The task set of fixed_priority_test under earliest deadline first (deadline = period), no
// kernel overheads. The order differs from fixed priority at 2000 us: T1 (deadline 12000)
// does not preempt T2 (deadline 11000). Times in us:
//
//      0  T3 released (deadline 20000), starts.
//    500  IRQ: the ISR preempts T3 (3500 left); ISR to 750.
//    750  T3 resumes.
//   1000  T2 released (deadline 11000), preempts T3 (deadline 20000; 3250 left).
//   2000  T1 released (deadline 12000): later than T2's, T2 runs on.
//   2500  IRQ: the ISR preempts T2 (T2 ran 1500: 1500 left); ISR to 2750.
//   2750  T2 resumes, finishes at 4250.
//   4250  T1 starts, finishes at 5250.
//   5250  T3 resumes, finishes at 8500.
//  11000  T2 released (deadline 21000), starts; 12000 T1 released (deadline 22000): T2 runs
//         on and finishes at 14000; T1 runs 14000..15000.
#include <gtest/gtest.h>

#include "tests/rtos/kernel/three_tasks.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;
std::string at(ps_t t, const char* task, k kind) { return task_recorder::line(t, task, kind); }

TEST(edf, same_task_set_in_deadline_order) {
    three_task_bench b(three_tasks(scheduler_kind::edf));
    b.run(ms(19));
    const std::vector<std::string> expected = {
        at(0, "T3", k::release),          at(0, "T3", k::start),
        at(us(500), "ISR", k::release),   at(us(500), "T3", k::preempt),   at(us(500), "ISR", k::start),
        at(us(750), "ISR", k::finish),    at(us(750), "T3", k::resume),
        at(us(1000), "T2", k::release),   at(us(1000), "T3", k::preempt),  at(us(1000), "T2", k::start),
        at(us(2000), "T1", k::release),
        at(us(2500), "ISR", k::release),  at(us(2500), "T2", k::preempt),  at(us(2500), "ISR", k::start),
        at(us(2750), "ISR", k::finish),   at(us(2750), "T2", k::resume),
        at(us(4250), "T2", k::finish),    at(us(4250), "T1", k::start),
        at(us(5250), "T1", k::finish),    at(us(5250), "T3", k::resume),
        at(us(8500), "T3", k::finish),
        at(us(11000), "T2", k::release),  at(us(11000), "T2", k::start),
        at(us(12000), "T1", k::release),
        at(us(14000), "T2", k::finish),   at(us(14000), "T1", k::start),
        at(us(15000), "T1", k::finish),
    };
    EXPECT_EQ(b.rec.lines(), expected);
    EXPECT_STREQ(b.pe.policy().name(), "edf");
    EXPECT_EQ(b.pe.stats().preemptions, 3u);
    EXPECT_EQ(b.pe.stats().deadline_misses, 0u);
    // The deadlines reported with the releases are release + period.
    for (const record& r : b.rec.events) {
        if (r.kind == k::release && r.task == "T1") {
            EXPECT_EQ(r.deadline, r.when + ms(10));
        }
    }
}

} // namespace
} // namespace tte::rtos::test
