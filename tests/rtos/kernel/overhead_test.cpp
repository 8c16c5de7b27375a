// Kernel overheads charged where they belong: scheduling overhead S = 20 us on every
// scheduler invocation (release, IRQ, finished job), context switch C = 5 us whenever a job
// other than the one holding the CPU is dispatched. During both the CPU executes no job.
#include <gtest/gtest.h>

#include "tests/rtos/kernel/three_tasks.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;
using kp = kernel_phase;
std::string at(ps_t t, const char* task, k kind) { return task_recorder::line(t, task, kind); }
constexpr ps_t S = us(20), C = us(5);

// The set of fixed_priority_test with S and C. Times in us (T3 needs 4000, T2 3000, T1 1000):
//      0  T3 released; S 0..20, C 20..25; T3 starts at 25.
//    500  IRQ; T3 ran 475 (3525 left); S 500..520, T3 preempted at 520; C; ISR 525..775.
//    775  S 775..795, C; T3 resumes at 800.
//   1000  T2 released; T3 ran 200 (3325 left); S; T3 preempted 1020; C; T2 starts 1025.
//   2000  T1 released; T2 ran 975 (2025 left); S; T2 preempted 2020; C; T1 starts 2025.
//   2500  IRQ; T1 ran 475 (525 left); S; T1 preempted 2520; C; ISR 2525..2775.
//   2775  S, C; T1 resumes 2800, finishes 2800 + 525 = 3325.
//   3325  S, C; T2 resumes 3350, finishes 3350 + 2025 = 5375.
//   5375  S, C; T3 resumes 5400, finishes 5400 + 3325 = 8725; S 8725..8745, idle.
//  11000  T2 released; S, C; starts 11025. 12000 T1 released; T2 ran 975; T2 preempted
//         12020; T1 12025..13025; S, C; T2 resumes 13050, finishes 13050 + 2025 = 15075.
TEST(overheads, three_tasks_and_an_isr) {
    three_task_bench b(three_tasks(scheduler_kind::fixed_priority, S, C));
    b.run(ms(19));
    const std::vector<std::string> expected = {
        at(0, "T3", k::release),          at(us(25), "T3", k::start),
        at(us(500), "ISR", k::release),   at(us(520), "T3", k::preempt),   at(us(525), "ISR", k::start),
        at(us(775), "ISR", k::finish),    at(us(800), "T3", k::resume),
        at(us(1000), "T2", k::release),   at(us(1020), "T3", k::preempt),  at(us(1025), "T2", k::start),
        at(us(2000), "T1", k::release),   at(us(2020), "T2", k::preempt),  at(us(2025), "T1", k::start),
        at(us(2500), "ISR", k::release),  at(us(2520), "T1", k::preempt),  at(us(2525), "ISR", k::start),
        at(us(2775), "ISR", k::finish),   at(us(2800), "T1", k::resume),
        at(us(3325), "T1", k::finish),    at(us(3350), "T2", k::resume),
        at(us(5375), "T2", k::finish),    at(us(5400), "T3", k::resume),
        at(us(8725), "T3", k::finish),
        at(us(11000), "T2", k::release),  at(us(11025), "T2", k::start),
        at(us(12000), "T1", k::release),  at(us(12020), "T2", k::preempt), at(us(12025), "T1", k::start),
        at(us(13025), "T1", k::finish),   at(us(13050), "T2", k::resume),
        at(us(15075), "T2", k::finish),
    };
    EXPECT_EQ(b.rec.lines(), expected);

    // The kernel lane of the first period: one S per invocation, a C per dispatch.
    std::vector<std::tuple<kp, ps_t, ps_t>> phases;
    for (const auto& p : b.rec.phases)
        if (p.begin < ms(10)) phases.emplace_back(p.kind, p.begin, p.end);
    const std::vector<std::tuple<kp, ps_t, ps_t>> expected_phases = {
        {kp::scheduling, 0, us(20)},            {kp::context_switch, us(20), us(25)},
        {kp::scheduling, us(500), us(520)},     {kp::context_switch, us(520), us(525)},
        {kp::scheduling, us(775), us(795)},     {kp::context_switch, us(795), us(800)},
        {kp::scheduling, us(1000), us(1020)},   {kp::context_switch, us(1020), us(1025)},
        {kp::scheduling, us(2000), us(2020)},   {kp::context_switch, us(2020), us(2025)},
        {kp::scheduling, us(2500), us(2520)},   {kp::context_switch, us(2520), us(2525)},
        {kp::scheduling, us(2775), us(2795)},   {kp::context_switch, us(2795), us(2800)},
        {kp::scheduling, us(3325), us(3345)},   {kp::context_switch, us(3345), us(3350)},
        {kp::scheduling, us(5375), us(5395)},   {kp::context_switch, us(5395), us(5400)},
        {kp::scheduling, us(8725), us(8745)},
    };
    EXPECT_EQ(phases, expected_phases);
}

// Two tasks A and B (period 10 ms, WCET 1000 us each), S = 20 us, C = 5 us.
struct two_task_bench {
    task_recorder rec;
    rtos pe;
    two_task_bench(int prio_a, ps_t offset_b, int prio_b)
        : pe("pe", params(prio_a, offset_b, prio_b)) {
        pe.set_observer(&rec);
    }
    static rtos_params params(int prio_a, ps_t offset_b, int prio_b) {
        rtos_params p;
        p.scheduling_overhead = S;
        p.context_switch = C;
        p.tasks = {{"A", ms(10), 0, 0, us(1000), 0, execution_model::wcet, prio_a, {}},
                   {"B", ms(10), offset_b, 0, us(1000), 0, execution_model::wcet, prio_b, {}}};
        return p;
    }
};

// A lower-priority release while A runs costs A one S and no context switch:
//     0  A released; S 0..20, C 20..25; A starts 25.
//   500  B released (lower); S 500..520; A continues (475 done, 525 left), finishes 1045.
//  1045  S 1045..1065, C 1065..1070; B starts 1070, finishes 2070; S 2070..2090.
TEST(overheads, lower_priority_release_costs_the_running_job_one_scheduling_overhead) {
    two_task_bench b(2, us(500), 1);
    sc_core::sc_start(to_sc(ms(5)));
    const std::vector<std::string> expected = {
        at(0, "A", k::release),       at(us(25), "A", k::start),   at(us(500), "B", k::release),
        at(us(1045), "A", k::finish), at(us(1070), "B", k::start), at(us(2070), "B", k::finish),
    };
    EXPECT_EQ(b.rec.lines(), expected);
    EXPECT_EQ(b.pe.stats().scheduler_runs, 4u);
    EXPECT_EQ(b.pe.stats().context_switches, 2u);
}

// A release during the scheduling phase is seen by that phase's decision (one S, not two):
//     0  A released; S 0..20.  10  B released (higher): the decision at 20 takes B.
//    20  C 20..25; B 25..1025; S, C; A starts 1050, finishes 2050.
TEST(overheads, release_during_scheduling_is_part_of_that_decision) {
    two_task_bench b(1, us(10), 2);
    sc_core::sc_start(to_sc(ms(5)));
    const std::vector<std::string> expected = {
        at(0, "A", k::release),       at(us(10), "B", k::release), at(us(25), "B", k::start),
        at(us(1025), "B", k::finish), at(us(1050), "A", k::start), at(us(2050), "A", k::finish),
    };
    EXPECT_EQ(b.rec.lines(), expected);
    EXPECT_EQ(b.pe.stats().scheduler_runs, 3u);   // at 0, 1025, 2050
}

// A release during a context switch is served right after it: the switched-in job gets the
// CPU (its body runs) and the scheduler runs at once:
//     0  A released; S 0..20, C 20..25.  22  B released (higher), during the switch.
//    25  A starts (no execution yet); S 25..45; A preempted at 45; C; B 50..1050.
//  1050  S, C; A resumes 1075 with all 1000 us left, finishes 2075.
TEST(overheads, release_during_a_context_switch_is_served_after_it) {
    two_task_bench b(1, us(22), 2);
    sc_core::sc_start(to_sc(ms(5)));
    const std::vector<std::string> expected = {
        at(0, "A", k::release),       at(us(22), "B", k::release),  at(us(25), "A", k::start),
        at(us(45), "A", k::preempt),  at(us(50), "B", k::start),    at(us(1050), "B", k::finish),
        at(us(1075), "A", k::resume), at(us(2075), "A", k::finish),
    };
    EXPECT_EQ(b.rec.lines(), expected);
}

} // namespace
} // namespace tte::rtos::test
