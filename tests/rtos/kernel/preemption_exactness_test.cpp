// The execution time of a job is exact to the picosecond however often it is preempted
// (the paper's cancel-and-re-notify method, in integer ps).
//
// H: priority 2, period P = 1 000 003 ps, WCET c = 333 331 ps, released at 0, P, 2P, ...
// L: priority 1, period 20 ms, WCET W = 7 777 777 777 ps, released at 0.
#include <gtest/gtest.h>

#include <map>

#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;
constexpr ps_t P = 1'000'003, c = 333'331, W = 7'777'777'777;

rtos_params high_and_low(ps_t scheduling, ps_t context_switch) {
    rtos_params p;
    p.scheduling_overhead = scheduling;
    p.context_switch = context_switch;
    p.tasks = {{"H", P, 0, 0, c, 0, execution_model::wcet, 2, {}},
               {"L", ms(20), 0, 0, W, 0, execution_model::wcet, 1, {}}};
    return p;
}

// Without overheads L gets P - c = 666 672 ps of every period. W = 11 666 * 666 672 +
// 382 225, so L is preempted 11 666 times and finishes in period 11 666 at
// 11 666 * P + c + 382 225 = 11 666 034 998 + 333 331 + 382 225 = 11 666 750 554 ps.
TEST(preemption_exactness, eleven_thousand_preemptions_without_overheads) {
    task_recorder rec;
    rtos pe("pe", high_and_low(0, 0));
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(12)));
    EXPECT_EQ(rec.times("L", k::finish), std::vector<ps_t>{11'666'750'554});
    EXPECT_EQ(rec.times("L", k::preempt).size(), 11'666u);
    EXPECT_EQ(rec.times("L", k::resume).size(), 11'666u);
    EXPECT_EQ(pe.stats().deadline_misses, 0u);
}

// With S = 1001 ps and C = 499 ps every period costs L two S and two C around H: H starts
// at kP + S + C, ends at kP + S + C + c, and L resumes at kP + 2S + 2C + c = kP + 336 331
// (period 0 included: L starts at 336 331). L gets P - 336 331 = 663 672 ps per period:
// W = 11 719 * 663 672 + 205 609, so L finishes at 11 719 * P + 336 331 + 205 609
// = 11 719 035 157 + 541 940 = 11 719 577 097 ps.
TEST(preemption_exactness, with_overheads) {
    task_recorder rec;
    rtos pe("pe", high_and_low(1001, 499));
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(12)));
    EXPECT_EQ(rec.times("L", k::start), std::vector<ps_t>{336'331});
    EXPECT_EQ(rec.times("L", k::finish), std::vector<ps_t>{11'719'577'097});
    EXPECT_EQ(rec.times("L", k::preempt).size(), 11'719u);
    const auto h_start = rec.times("H", k::start);
    ASSERT_GT(h_start.size(), 3u);
    EXPECT_EQ(h_start[3], 3 * P + 1001 + 499);
}

// The time a job held the CPU outside kernel phases, from the trace: the intervals from
// start/resume to preempt/finish, minus the kernel phases inside them.
std::map<std::pair<std::string, std::uint32_t>, ps_t> executed(const task_recorder& rec) {
    std::map<std::pair<std::string, std::uint32_t>, ps_t> out;
    std::map<std::string, ps_t> since;
    auto kernel_time = [&](ps_t a, ps_t b) {
        ps_t t = 0;
        for (const auto& p : rec.phases) t += std::max<ps_t>(0, std::min(b, p.end) - std::max(a, p.begin));
        return t;
    };
    for (const record& r : rec.events) {
        if (r.kind == k::start || r.kind == k::resume) since[r.task] = r.when;
        if (r.kind == k::preempt || r.kind == k::finish)
            out[{r.task, r.job}] += r.when - since[r.task] - kernel_time(since[r.task], r.when);
    }
    return out;
}

// Execution times drawn in [BCET, WCET], odd overheads and an ISR at irregular instants:
// every finished job executed exactly its drawn demand.
TEST(preemption_exactness, drawn_execution_times_with_isrs_and_overheads) {
    rtos_params p;
    p.scheduling_overhead = 1'234;
    p.context_switch = 567;
    p.seed = 42;
    p.tasks = {{"fast", us(700), us(13), 0, us(90), us(30), execution_model::uniform, 3, {}},
               {"mid", ms(2), us(101), 0, us(500), us(200), execution_model::uniform, 2, {}},
               {"slow", ms(5), 0, 0, ms(2), us(900), execution_model::uniform, 1, {}}};
    p.isrs = {{"isr", 3, 7'777'777, 0, {}}};
    std::vector<ps_t> irq_times;
    for (ps_t t = 3'000'001; t < ms(50); t += us(91) + (t % 7) * 13'337'001) irq_times.push_back(t);   // ~91..171 us apart

    task_recorder rec;
    rtos pe("pe", p);
    irq_source irqs("irqs", 3, irq_times);
    irqs.irq.bind(pe.irq_in);
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(50)));

    const auto got = executed(rec);
    std::size_t checked = 0, preempted = 0;
    std::map<std::string, std::pair<ps_t, ps_t>> range;   // min, max demand per task
    for (const record& r : rec.events) {
        if (r.kind != k::finish) continue;
        EXPECT_EQ(got.at({r.task, r.job}), r.execution) << r.task << " job " << r.job;
        auto& [lo, hi] = range.try_emplace(r.task, r.execution, r.execution).first->second;
        lo = std::min(lo, r.execution);
        hi = std::max(hi, r.execution);
        ++checked;
    }
    for (const record& r : rec.events) preempted += r.kind == k::preempt;
    EXPECT_GT(checked, 100u);
    EXPECT_GT(preempted, 20u);
    EXPECT_EQ(pe.stats().deadline_misses, 0u);
    // Draws stay within their bounds and do vary.
    EXPECT_GE(range["fast"].first, us(30));
    EXPECT_LE(range["fast"].second, us(90));
    EXPECT_LT(range["fast"].first, range["fast"].second);
    EXPECT_GE(range["slow"].first, us(900));
    EXPECT_LE(range["slow"].second, ms(2));
}

} // namespace
} // namespace tte::rtos::test
