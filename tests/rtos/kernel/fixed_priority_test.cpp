// Three fixed-priority tasks and an ISR that preempts twice, without kernel overheads: the
// schedule below is worked out by hand (times in us; T3 needs 4000, T2 3000, T1 1000).
//
//      0  T3 released, starts.
//    500  IRQ: the ISR preempts T3 (T3 has run 500, 3500 left); ISR runs to 750.
//    750  T3 resumes.
//   1000  T2 released, preempts T3 (T3 ran 250 more: 3250 left).
//   2000  T1 released, preempts T2 (T2 ran 1000: 2000 left).
//   2500  IRQ: the ISR preempts T1 (T1 ran 500: 500 left); ISR to 2750.
//   2750  T1 resumes, finishes at 3250.
//   3250  T2 resumes, finishes at 5250.
//   5250  T3 resumes, finishes at 8500.
//  11000  T2 released, starts; 12000 T1 preempts it (2000 left); T1 finishes 13000;
//  13000  T2 resumes, finishes 15000.
#include <gtest/gtest.h>

#include "tests/rtos/kernel/three_tasks.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;
std::string at(ps_t t, const char* task, k kind) { return task_recorder::line(t, task, kind); }

const std::vector<std::string> fixed_priority_schedule = {
    at(0, "T3", k::release),          at(0, "T3", k::start),
    at(us(500), "ISR", k::release),   at(us(500), "T3", k::preempt),   at(us(500), "ISR", k::start),
    at(us(750), "ISR", k::finish),    at(us(750), "T3", k::resume),
    at(us(1000), "T2", k::release),   at(us(1000), "T3", k::preempt),  at(us(1000), "T2", k::start),
    at(us(2000), "T1", k::release),   at(us(2000), "T2", k::preempt),  at(us(2000), "T1", k::start),
    at(us(2500), "ISR", k::release),  at(us(2500), "T1", k::preempt),  at(us(2500), "ISR", k::start),
    at(us(2750), "ISR", k::finish),   at(us(2750), "T1", k::resume),
    at(us(3250), "T1", k::finish),    at(us(3250), "T2", k::resume),
    at(us(5250), "T2", k::finish),    at(us(5250), "T3", k::resume),
    at(us(8500), "T3", k::finish),
    at(us(11000), "T2", k::release),  at(us(11000), "T2", k::start),
    at(us(12000), "T1", k::release),  at(us(12000), "T2", k::preempt), at(us(12000), "T1", k::start),
    at(us(13000), "T1", k::finish),   at(us(13000), "T2", k::resume),
    at(us(15000), "T2", k::finish),
};

TEST(fixed_priority, three_tasks_and_an_isr_preempting_twice) {
    three_task_bench b(three_tasks(scheduler_kind::fixed_priority));
    b.run(ms(19));
    EXPECT_EQ(b.rec.lines(), fixed_priority_schedule);
    EXPECT_EQ(b.pe.stats().preemptions, 5u);
    EXPECT_EQ(b.pe.stats().deadline_misses, 0u);
    EXPECT_EQ(b.pe.stats().irqs, 2u);
    EXPECT_EQ(b.h.irqs(isr_line), 2u);
    EXPECT_EQ(b.pe.stats().completions, 7u);   // T1 x2, T2 x2, T3, ISR x2
    EXPECT_TRUE(b.rec.phases.empty());         // no overheads configured: no kernel time
}

// Rate monotonic gives T1 and T2 (10 ms) priority over T3 (20 ms), T1 before T2 (listed
// first): the same order as the explicit priorities, hence the same schedule.
TEST(fixed_priority, rate_monotonic_assignment_gives_the_same_schedule) {
    rtos_params p = three_tasks(scheduler_kind::rate_monotonic);
    for (auto& t : p.tasks) t.priority = 0;   // to be assigned
    three_task_bench b(p);
    EXPECT_EQ(b.pe.priority(0), 3);
    EXPECT_EQ(b.pe.priority(1), 2);
    EXPECT_EQ(b.pe.priority(2), 1);
    b.run(ms(19));
    EXPECT_EQ(b.rec.lines(), fixed_priority_schedule);
}

} // namespace
} // namespace tte::rtos::test
