// The test double itself: timers in local time, clock steps, injections, recording.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "fake_context.h"

namespace tte::test {
namespace {

// A role that logs what it is given and lets the test script reactions.
class probe_role final : public sync_role {
  public:
    explicit probe_role(fake_context& ctx) : ctx_(ctx) {}
    std::vector<std::string> log;
    std::function<void(std::uint32_t)> on_timer_hook;

    void power_on() override {}
    void on_permanent(const permanent_pcf& p) override {
        log.push_back("pcf " + std::to_string(p.fields.membership_new) + " @" + std::to_string(p.permanence_pit));
    }
    void on_timer(std::uint32_t id) override {
        log.push_back("timer " + std::to_string(id) + " @" + std::to_string(ctx_.local_now()));
        if (on_timer_hook) on_timer_hook(id);
    }
    sync_state state() const override { return sync_state::init; }
    sync_role_kind kind() const override { return sync_role_kind::none; }
    std::uint32_t local_integration_cycle() const override { return 0; }

  private:
    fake_context& ctx_;
};

TEST(fake_context, fires_timers_and_injections_in_time_order) {
    fake_context ctx(1000);   // local = real + 1000
    probe_role r(ctx);
    ctx.attach(r);
    ctx.set_timer(3, 1500);                                               // real 500
    ctx.inject_at_real(200, make_pcf(pcf_type::integration, 0, 1));       // local 1200
    ctx.inject_at_local(1500, make_pcf(pcf_type::integration, 0, 2));     // same instant as timer 3, later
    ctx.run_until_real(400);
    EXPECT_EQ(r.log, (std::vector<std::string>{"pcf 1 @1200"}));
    EXPECT_EQ(ctx.real_now(), 400);
    ctx.run_for(100);
    EXPECT_EQ(r.log, (std::vector<std::string>{"pcf 1 @1200", "timer 3 @1500", "pcf 2 @1500"}));
    EXPECT_FALSE(ctx.timer_pending(3));
}

TEST(fake_context, clock_steps_move_local_events_but_not_real_ones) {
    fake_context ctx;
    probe_role r(ctx);
    ctx.attach(r);
    ctx.set_timer(0, 100);
    ctx.set_timer(1, 300);
    ctx.set_timer(2, 150);
    ctx.inject_at_real(250, make_pcf(pcf_type::integration, 0, 4));
    r.on_timer_hook = [&](std::uint32_t id) {
        if (id == 0) ctx.step_clock(-100, "back");
        if (id == 2) ctx.step_clock(+200, "forward");
    };
    ctx.run_until_real(1000);
    // Real 100: timer 0, local 100 -> 0; timer 2 (local 150) is now at real 250, timer 1
    // (local 300) at real 400. Real 250: timer 2 (scheduled before the injection at the
    // same real time) steps local 150 -> 350, so timer 1 has passed and fires at once -
    // before the injection, which was scheduled after it.
    ASSERT_EQ(ctx.steps.size(), 2u);
    EXPECT_EQ(ctx.steps[0].real, 100);
    EXPECT_EQ(ctx.steps[0].local_before, 100);
    EXPECT_EQ(ctx.steps[0].delta, -100);
    EXPECT_EQ(ctx.steps[1].real, 250);
    EXPECT_EQ(ctx.steps[1].why, "forward");
    EXPECT_EQ(r.log, (std::vector<std::string>{"timer 0 @100", "timer 2 @150", "timer 1 @350", "pcf 4 @350"}));
    EXPECT_EQ(ctx.local_now(), 1100);
}

TEST(fake_context, run_until_local_follows_the_stepped_clock) {
    fake_context ctx;
    probe_role r(ctx);
    ctx.attach(r);
    ctx.set_timer(0, 50);
    r.on_timer_hook = [&](std::uint32_t) { ctx.step_clock(-40, "back"); };
    ctx.run_until_local(100);   // local 50 -> 10 at real 50; local 100 at real 140
    EXPECT_EQ(ctx.local_now(), 100);
    EXPECT_EQ(ctx.real_now(), 140);
}

TEST(fake_context, records_dispatches_with_tc_zero_and_state_changes) {
    fake_context ctx(7);
    pcf_fields f = make_pcf(pcf_type::coldstart, 3, 0x10);
    f.transparent_clock = 12345;
    std::vector<ps_t> seen;
    ctx.on_dispatch = [&](const fake_context::dispatched& d) { seen.push_back(d.local); };
    ctx.dispatch_pcf(f);
    ctx.state_changed(sync_state::integrate, sync_state::unsync, "listen timeout");
    ASSERT_EQ(ctx.sent.size(), 1u);
    EXPECT_EQ(ctx.sent[0].fields.transparent_clock, 0u);
    EXPECT_EQ(ctx.sent[0].local, 7);
    EXPECT_EQ(seen, (std::vector<ps_t>{7}));
    EXPECT_EQ(ctx.sent_of(pcf_type::coldstart).size(), 1u);
    EXPECT_TRUE(ctx.sent_of(pcf_type::integration).empty());
    ASSERT_NE(ctx.first_change_to(sync_state::unsync), nullptr);
    EXPECT_EQ(ctx.first_change_to(sync_state::unsync)->reason, "listen timeout");
    EXPECT_EQ(ctx.state_log(), "0 ps: INTEGRATE -> UNSYNC (listen timeout)\n");
}

} // namespace
} // namespace tte::test
