// A device's pending local-time actions follow its clock: after a step they fire at the
// simulation time at which the corrected clock reaches their local time, and an action whose
// local time a step jumped over fires at once (paper §3.1.2). Driven through a minimal role
// that uses the device's sync_context as the real roles do.
#include <gtest/gtest.h>

#include <memory>

#include "ttethernet/endsystem/end_system.h"
#include "ttethernet/link/link.h"

namespace tte {
namespace {

constexpr ps_t us = ps_per_us;

// Timer 0 at local 1 ms; timer 1 at local 50 us performs the step given by the test.
struct stepping_role : sync_role {
    sync_context& ctx;
    ps_t step;
    std::vector<std::pair<std::uint32_t, ps_t>> fired;   // (timer, simulation time)
    stepping_role(sync_context& c, ps_t s) : ctx(c), step(s) {}
    void power_on() override {
        ctx.set_timer(0, 1000 * us);
        ctx.set_timer(1, 50 * us);
    }
    void on_timer(std::uint32_t id) override {
        fired.push_back({id, now_ps()});
        if (id == 1) ctx.step_clock(step, "test step");
    }
    void on_permanent(const permanent_pcf&) override {}
    sync_state state() const override { return sync_state::sync; }
    sync_role_kind kind() const override { return sync_role_kind::sm; }
    std::uint32_t local_integration_cycle() const override { return 0; }
};

ps_t g_step = 0;
stepping_role* g_role = nullptr;
std::unique_ptr<sync_role> make_stepping_role(const sync_params&, sync_context& ctx, std::uint32_t) {
    auto r = std::make_unique<stepping_role>(ctx, g_step);
    g_role = r.get();
    return r;
}

// A clock listener (as a PE on the end system's clock): what it was asked and when.
struct listener_log {
    bool follows = true;                 // what follow() answers
    std::vector<ps_t> follow_calls;      // now_ps() of each follow()
    std::vector<ps_t> rearm_calls;       // kernel time of each rearm()
    std::vector<bool> rearm_ahead;       // rearm() ran ahead of the kernel
};

std::vector<std::pair<std::uint32_t, ps_t>> run_with_step(ps_t step, std::int64_t drift_ppb = 0,
                                                          listener_log* log = nullptr) {
    g_step = step;
    static frame_pool pool;
    static end_system es("es", 0, pool, local_clock(drift_ppb), {{"none", port_params{}}}, end_system_params{});
    if (log)
        es.add_clock_listener({[log] {
                                   log->follow_calls.push_back(now_ps());
                                   return log->follows;
                               },
                               [log] {
                                   log->rearm_calls.push_back(kernel_now_ps());
                                   log->rearm_ahead.push_back(detail::network_now >= 0);
                               }});
    sync_params p;
    p.int_cycle_duration = ps_per_ms;
    es.set_sync(p, pcf_config{}, &make_stepping_role, 0);
    // The port's socket must be bound for elaboration; a dummy link end does it.
    static link_half wire("wire", link_params{});
    es.port(0).tx.bind(wire.in);
    wire.out.bind(es.port(0).rx);
    sc_core::sc_start(to_sc(5 * ps_per_ms));
    return g_role->fired;
}

TEST(clock_step, a_forward_step_brings_pending_actions_earlier) {
    const auto fired = run_with_step(+300 * us);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[0], std::make_pair(1u, 50 * us));
    // At 50 us local becomes 350 us: local 1 ms is reached 650 us later, at 700 us.
    EXPECT_EQ(fired[1], std::make_pair(0u, 700 * us));
}

TEST(clock_step, a_backward_step_delays_them) {
    const auto fired = run_with_step(-300 * us);
    ASSERT_EQ(fired.size(), 2u);
    // Local 1 ms now comes 300 us later: at 1.3 ms.
    EXPECT_EQ(fired[1], std::make_pair(0u, 1300 * us));
}

TEST(clock_step, an_action_jumped_over_fires_at_once) {
    const auto fired = run_with_step(+2000 * us);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[1], std::make_pair(0u, 50 * us));
}

TEST(clock_step, steps_and_drift_combine) {
    // +100 ppm: local 50 us is first reached at simulation 50 / 1.0001 us = 49,995,000.5 ps,
    // i.e. at 49,995,001 ps (the clock then reads 50,000,000 ps). The step makes it 350 us;
    // local 1 ms is 650 us of local time later = 650 / 1.0001 us = 649,935,006.5 ps -> the
    // first ps at or after it: 49,995,001 + 649,935,007 = 699,930,008 ps.
    const auto fired = run_with_step(+300 * us, 100'000);
    ASSERT_EQ(fired.size(), 2u);
    EXPECT_EQ(fired[0].second, 49'995'001);
    EXPECT_EQ(fired[1].second, 699'930'008);
}

// The step at 50 us is made by a calendar callback. A listener whose events stay armed
// (follow() true) is told at once and not re-armed; otherwise it is re-armed at the step's
// instant, at the kernel's time (never ahead of it).
TEST(clock_step, a_listener_that_follows_the_step_is_not_re_armed) {
    listener_log log;
    log.follows = true;
    run_with_step(+300 * us, 0, &log);
    EXPECT_EQ(log.follow_calls, (std::vector<ps_t>{50 * us}));
    EXPECT_TRUE(log.rearm_calls.empty());
}

TEST(clock_step, a_listener_that_cannot_follow_is_re_armed_at_the_kernels_time) {
    listener_log log;
    log.follows = false;
    run_with_step(+300 * us, 0, &log);
    EXPECT_EQ(log.follow_calls, (std::vector<ps_t>{50 * us}));
    EXPECT_EQ(log.rearm_calls, (std::vector<ps_t>{50 * us}));
    EXPECT_EQ(log.rearm_ahead, (std::vector<bool>{false}));
}

} // namespace
} // namespace tte
