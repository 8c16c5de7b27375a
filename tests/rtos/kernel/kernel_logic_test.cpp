// Kernel-free parts of the RTOS: schedule table, policies, rate-monotonic assignment,
// parameter checks, execution-time draws, shared memory, deferred outputs, loopback slots.
#include <gtest/gtest.h>

#include "rtos/kernel/edf_policy.h"
#include "rtos/kernel/execution_time.h"
#include "rtos/kernel/fixed_priority_policy.h"
#include "rtos/kernel/loopback_message_port.h"
#include "rtos/kernel/output_buffer.h"
#include "rtos/kernel/rate_monotonic.h"
#include "rtos/kernel/rtos_params.h"
#include "rtos/kernel/shared_memory.h"
#include "rtos/kernel/tt_activator.h"

namespace tte::rtos {
namespace {

struct released {
    std::uint16_t task;
    ps_t at;
    std::uint64_t missed;
    bool operator==(const released& o) const { return task == o.task && at == o.at && missed == o.missed; }
};
std::ostream& operator<<(std::ostream& os, const released& r) {
    return os << "{" << r.task << " @" << r.at << " missed " << r.missed << "}";
}

std::vector<released> run_until(tt_activator& a, ps_t until) {
    std::vector<released> out;
    while (a.next_release() <= until)
        a.release_due(a.next_release(), [&](std::uint16_t t, ps_t at, std::uint64_t m) { out.push_back({t, at, m}); });
    return out;
}

TEST(tt_activator, releases_in_time_then_table_order) {
    tt_activator a({{0, 10, 3}, {1, 4, 0}});
    a.start(0);
    EXPECT_EQ(a.next_release(), 0);
    const std::vector<released> expected = {{1, 0, 0}, {0, 3, 0}, {1, 4, 0}, {1, 8, 0}, {0, 13, 0},
                                            {1, 12, 0}, {1, 16, 0}, {1, 20, 0}};
    // 12 and 13: task 1 at 12 comes before task 0 at 13 (time order).
    std::vector<released> got = run_until(a, 20);
    std::vector<released> sorted = expected;
    std::swap(sorted[4], sorted[5]);
    EXPECT_EQ(got, sorted);
}

TEST(tt_activator, same_instant_releases_follow_the_table) {
    tt_activator a({{2, 5, 0}, {0, 5, 0}, {1, 10, 0}});
    a.start(0);
    EXPECT_EQ(run_until(a, 0), (std::vector<released>{{2, 0, 0}, {0, 0, 0}, {1, 0, 0}}));
}

TEST(tt_activator, starts_at_the_first_release_at_or_after_the_start) {
    tt_activator a({{0, 10, 3}});
    a.start(13);
    EXPECT_EQ(a.next_release(), 13);
    a.start(14);
    EXPECT_EQ(a.next_release(), 23);
}

// A forward step of the clock over several releases: released once, at the latest instant.
TEST(tt_activator, forward_jump_releases_once_and_counts_the_rest) {
    tt_activator a({{0, 10, 0}});
    a.start(0);
    std::vector<released> got;
    a.release_due(35, [&](std::uint16_t t, ps_t at, std::uint64_t m) { got.push_back({t, at, m}); });
    EXPECT_EQ(got, (std::vector<released>{{0, 30, 3}}));
    EXPECT_EQ(a.next_release(), 40);
}

TEST(policies, fixed_priority_and_edf_order) {
    const job_view urgent{0, 5, 100, 900, 1000}, relaxed{1, 1, 0, 500, 1000};
    fixed_priority_policy fp;
    edf_policy edf;
    EXPECT_TRUE(fp.before(urgent, relaxed));
    EXPECT_FALSE(fp.before(relaxed, urgent));
    EXPECT_TRUE(edf.before(relaxed, urgent));
    EXPECT_FALSE(edf.before(urgent, relaxed));
    EXPECT_FALSE(fp.before(urgent, urgent));   // strict
    EXPECT_FALSE(edf.before(urgent, urgent));
}

TEST(rate_monotonic, shorter_period_higher_priority_ties_by_deadline_then_order) {
    std::vector<task_params> t(5);
    t[0].period = 20;
    t[1].period = 10;
    t[2].period = 10;
    t[2].deadline = 5;
    t[3].period = 5;
    t[4].period = 10;
    assign_rate_monotonic(t);
    EXPECT_EQ(t[3].priority, 5);   // 5
    EXPECT_EQ(t[2].priority, 4);   // 10, deadline 5
    EXPECT_EQ(t[1].priority, 3);   // 10, listed before t[4]
    EXPECT_EQ(t[4].priority, 2);
    EXPECT_EQ(t[0].priority, 1);   // 20
}

TEST(rtos_params, validation_reports_every_problem) {
    rtos_params p;
    p.tasks.resize(3);
    p.tasks[0] = {"a", 10, 0, 0, 5, 0, execution_model::wcet, 0, {}};
    p.tasks[1] = {"a", 0, -1, 0, 0, 0, execution_model::uniform, 0, {}};
    p.tasks[2] = {"c", 10, 0, 20, 5, 6, execution_model::uniform, 0, {}};
    p.isrs = {{"i", 1, 5, 0, {}}, {"j", 1, 0, 0, {}}};
    const auto errors = validate(p);
    const std::vector<std::string> expected = {
        "tasks[1] (a): duplicate name",
        "tasks[1] (a): period must be > 0",
        "tasks[1] (a): offset must be >= 0",
        "tasks[1] (a): wcet must be > 0",
        "tasks[1] (a): bcet must be in (0, wcet]",
        "tasks[2] (c): deadline must not exceed the period",
        "tasks[2] (c): bcet must be in (0, wcet]",
        "isrs[1] (j): wcet must be > 0",
        "isrs[1] (j): IRQ line 1 has two ISRs",
    };
    EXPECT_EQ(errors, expected);
    p.tasks.resize(1);
    p.isrs.resize(1);
    EXPECT_TRUE(validate(p).empty());
    EXPECT_DOUBLE_EQ(utilisation(p), 0.5);
}

TEST(execution_time, wcet_model_and_deterministic_draws) {
    execution_time fixed(execution_model::wcet, 10, 100, 1, "pe/t");
    EXPECT_EQ(fixed.draw(), 100);
    execution_time a(execution_model::uniform, 10, 100, 7, "pe/t"), b(execution_model::uniform, 10, 100, 7, "pe/t");
    execution_time other(execution_model::uniform, 10, 100, 7, "pe/u");
    bool all_same = true, differs = false;
    ps_t first = -1;
    for (int i = 0; i < 1000; ++i) {
        const ps_t x = a.draw();
        EXPECT_EQ(x, b.draw());
        EXPECT_GE(x, 10);
        EXPECT_LE(x, 100);
        if (first < 0) first = x;
        all_same &= x == first;
        differs |= x != other.draw();
    }
    EXPECT_FALSE(all_same);
    EXPECT_TRUE(differs);
}

TEST(shared_memory, declare_find_set) {
    shared_memory m;
    const var_id gap = m.declare("gap", 5.0);
    EXPECT_EQ(m.declare("gap"), gap);
    EXPECT_EQ(m.get(gap), 5.0);
    EXPECT_EQ(m.written_at(gap), -1);
    m.set(gap, 7.5, 1234);
    EXPECT_EQ(m.get(gap), 7.5);
    EXPECT_EQ(m.written_at(gap), 1234);
    EXPECT_EQ(m.writes(gap), 1u);
    EXPECT_EQ(m.find("gap"), gap);
    EXPECT_FALSE(m.find("v"));
    EXPECT_EQ(m.name(gap), "gap");
}

TEST(output_buffer, keeps_issue_order_and_bytes) {
    output_buffer o;
    const std::uint8_t msg[3] = {1, 2, 3};
    const double v = 2.5;
    o.variable(4, 1.5);
    o.message(0x100, msg, 3);
    o.device(0x2000, &v, sizeof v);
    ASSERT_EQ(o.items().size(), 3u);
    EXPECT_EQ(o.items()[0].what, output_buffer::kind::variable);
    EXPECT_EQ(o.items()[0].value, 1.5);
    EXPECT_EQ(o.items()[1].key, 0x100u);
    EXPECT_EQ(std::vector<std::uint8_t>(o.bytes(o.items()[1]), o.bytes(o.items()[1]) + 3),
              (std::vector<std::uint8_t>{1, 2, 3}));
    double back = 0;
    std::memcpy(&back, o.bytes(o.items()[2]), sizeof back);
    EXPECT_EQ(back, 2.5);
    o.clear();
    EXPECT_TRUE(o.empty());
}

// TT slots every 1000 ps at offset 300, latency 20: sends at 100 and 200 share slot 300
// (the later value wins), readable at 320; a send at 300 still makes slot 300; at 301 the
// next slot, 1300.
TEST(loopback_message_port, tt_slots_keep_the_latest_value) {
    loopback_message_port net;
    net.configure(7, {20, 1000, 300, nullptr});
    const std::uint8_t a = 1, b = 2, c = 3, d = 4;
    net.send_at(7, &a, 1, 100);
    net.send_at(7, &b, 1, 200);
    EXPECT_EQ(net.overwritten(7), 1u);
    EXPECT_FALSE(net.latest_at(7, 319).valid());
    message_view m = net.latest_at(7, 320);
    ASSERT_TRUE(m.valid());
    EXPECT_EQ(m.data[0], 2);
    EXPECT_EQ(m.received, 320);
    net.send_at(7, &c, 1, 1300);
    net.send_at(7, &d, 1, 1301);
    m = net.latest_at(7, 1320);
    EXPECT_EQ(m.data[0], 3);
    m = net.latest_at(7, 2319);
    EXPECT_EQ(m.data[0], 3);   // kept
    m = net.latest_at(7, 2320);
    EXPECT_EQ(m.data[0], 4);
    EXPECT_EQ(m.count, 3u);
    EXPECT_EQ(net.sent(7), 4u);
    // An unconfigured message: readable at once.
    net.send_at(9, &a, 1, 50);
    EXPECT_EQ(net.latest_at(9, 50).received, 50);
}

} // namespace
} // namespace tte::rtos
