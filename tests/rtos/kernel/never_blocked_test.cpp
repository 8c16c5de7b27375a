// A TT task never blocks (paper §3.1.1, Fig. 3): reading a message that has not arrived, or
// has stopped arriving, returns at once (nothing yet / the last value), and the job runs
// from its release to release + WCET with no other state than ready -> running -> idle.
//
// Producer P (PE "p"): period 1 ms, offset 0, WCET 100 us; sends message 0x10 = its job
// number, but only in jobs 1..3. The loopback network makes a message readable 50 us after
// it was sent (P finishes at k ms + 100 us: readable at k ms + 150 us).
// Consumer Q (PE "q"): period 1 ms, offset 100 us, WCET 200 us; reads 0x10.
//   job 1 at 100 us: nothing yet; job 2 at 1100 us: 1; job 3: 2; job 4: 3; then 3 forever.
#include <gtest/gtest.h>

#include "rtos/kernel/loopback_message_port.h"
#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;

TEST(never_blocked, reading_a_missing_or_stale_message_does_not_wait) {
    loopback_message_port network;
    network.configure(0x10, {us(50)});
    std::vector<double> seen;

    rtos_params pp;
    pp.tasks = {{"P", ms(1), 0, 0, us(100), 0, execution_model::wcet, 1, [](job_context& ctx) {
                     if (ctx.job() <= 3) ctx.send_value(0x10, ctx.job());
                 }}};
    rtos_params qp;
    qp.tasks = {{"Q", ms(1), us(100), 0, us(200), 0, execution_model::wcet, 1, [&](job_context& ctx) {
                     seen.push_back(ctx.latest_value(0x10).value_or(-1));
                 }}};
    rtos p("p", pp), q("q", qp);
    p.set_message_port(&network);
    q.set_message_port(&network);
    task_recorder rec;
    q.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(10)));

    EXPECT_EQ(seen, (std::vector<double>{-1, 1, 2, 3, 3, 3, 3, 3, 3, 3}));
    EXPECT_EQ(network.sent(0x10), 3u);
    // Every job: released, started at once, finished exactly WCET later; nothing else.
    ASSERT_EQ(rec.events.size(), 30u);
    for (std::size_t j = 0; j < 10; ++j) {
        const ps_t release = static_cast<ps_t>(j) * ms(1) + us(100);
        EXPECT_EQ(rec.events[3 * j].kind, k::release);
        EXPECT_EQ(rec.events[3 * j + 1].kind, k::start);
        EXPECT_EQ(rec.events[3 * j + 2].kind, k::finish);
        EXPECT_EQ(rec.events[3 * j].when, release);
        EXPECT_EQ(rec.events[3 * j + 1].when, release);
        EXPECT_EQ(rec.events[3 * j + 2].when, release + us(200));
    }
    EXPECT_EQ(q.state(0), task_state::idle);
}

// Fig. 3 as a table: every TT edge, and no edge into a waiting state.
TEST(never_blocked, the_state_table_has_no_blocking_edge) {
    for (const task_state_edge& e : task_state_table) {
        EXPECT_TRUE(e.to == task_state::idle || e.to == task_state::ready || e.to == task_state::running ||
                    e.to == task_state::preempted);
        // Only the dispatcher makes a task running; only the activator makes it ready.
        if (e.to == task_state::ready) {
            EXPECT_EQ(e.on, task_transition::activate);
        }
    }
    EXPECT_EQ(next_state(task_state::idle, task_transition::activate), task_state::ready);
    EXPECT_EQ(next_state(task_state::ready, task_transition::dispatch), task_state::running);
    EXPECT_EQ(next_state(task_state::running, task_transition::preempt), task_state::preempted);
    EXPECT_EQ(next_state(task_state::preempted, task_transition::resume), task_state::running);
    EXPECT_EQ(next_state(task_state::running, task_transition::terminate), task_state::idle);
    EXPECT_FALSE(next_state(task_state::idle, task_transition::dispatch));
    EXPECT_FALSE(next_state(task_state::ready, task_transition::preempt));
    EXPECT_FALSE(next_state(task_state::preempted, task_transition::terminate));
    EXPECT_FALSE(next_state(task_state::running, task_transition::activate));
}

} // namespace
} // namespace tte::rtos::test
