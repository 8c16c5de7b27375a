// A device's local-time actions run in the order of their local times, and actions due at
// the same local time in the order they were scheduled (paper §3.1.2: clock events; the
// order makes every run reproducible). Driven through a role's timers (sync_context).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <numeric>

#include "ttethernet/core/random.h"
#include "ttethernet/endsystem/end_system.h"
#include "ttethernet/link/link.h"

namespace tte {
namespace {

constexpr ps_t us = ps_per_us;
constexpr std::uint32_t timers = 24;

// Timer i at local 100 us + ((7 i) mod 5) * 10 us: five instants, each shared by four or
// five timers, scheduled in the order 0, 1, ..., 23 (so neither in time order nor grouped).
ps_t due(std::uint32_t i) { return 100 * us + static_cast<ps_t>((7 * i) % 5) * 10 * us; }

struct ordering_role : sync_role {
    sync_context& ctx;
    std::vector<std::pair<std::uint32_t, ps_t>> fired;   // (timer, simulation time)
    explicit ordering_role(sync_context& c) : ctx(c) {}
    void power_on() override {
        for (std::uint32_t i = 0; i < timers; ++i) ctx.set_timer(i, due(i));
    }
    void on_timer(std::uint32_t id) override { fired.push_back({id, now_ps()}); }
    void on_permanent(const permanent_pcf&) override {}
    sync_state state() const override { return sync_state::sync; }
    sync_role_kind kind() const override { return sync_role_kind::sm; }
    std::uint32_t local_integration_cycle() const override { return 0; }
};

ordering_role* g_role = nullptr;
// The role factory of a bench: builds a Role and remembers it in g_role.
template <class Role>
std::unique_ptr<sync_role> make_role(const sync_params&, sync_context& ctx, std::uint32_t) {
    auto r = std::make_unique<Role>(ctx);
    g_role = r.get();
    return r;
}

// An end system hosting the role `make` builds (its port looped back), run for `duration`.
struct role_bench {
    frame_pool pool;
    end_system es{"es", 0, pool, local_clock(0), {{"none", port_params{}}}, end_system_params{}};
    link_half wire{"wire", link_params{}};
    role_bench(tte_device::role_factory make, ps_t duration) {
        sync_params p;
        p.int_cycle_duration = ps_per_ms;
        es.set_sync(p, pcf_config{}, make, 0);
        es.port(0).tx.bind(wire.in);
        wire.out.bind(es.port(0).rx);
        sc_core::sc_start(to_sc(duration));
    }
};

TEST(action_order, by_local_time_then_by_scheduling_order) {
    role_bench b(&make_role<ordering_role>, ps_per_ms);

    std::vector<std::uint32_t> order(timers);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [](std::uint32_t a, std::uint32_t b) { return due(a) < due(b); });
    // By hand: (7 i) mod 5 = 0 for i = 0, 5, 10, 15, 20; 1 for 3, 8, 13, 18, 23; 2 for 1, 6,
    // 11, 16, 21; 3 for 4, 9, 14, 19; 4 for 2, 7, 12, 17, 22.
    ASSERT_EQ(order, (std::vector<std::uint32_t>{0, 5, 10, 15, 20, 3, 8, 13, 18, 23, 1, 6, 11, 16, 21, 4, 9, 14, 19, 2,
                                                 7, 12, 17, 22}));
    ASSERT_EQ(g_role->fired.size(), timers);
    for (std::uint32_t k = 0; k < timers; ++k) {
        EXPECT_EQ(g_role->fired[k].first, order[k]) << k;
        EXPECT_EQ(g_role->fired[k].second, due(order[k])) << k;   // a perfect clock: local = simulation time
    }
}

// Ranked timers (set_ranked_timer) run before every other action due at the same local
// time, by rank, however late they were armed: timers 0..19 as above, then 20..23 ranked
// 3, 2, 1, 0 at the first two instants (100 us: 20, 21; 110 us: 22, 23).
struct ranked_role : ordering_role {
    using ordering_role::ordering_role;
    void power_on() override {
        for (std::uint32_t i = 0; i < 20; ++i) ctx.set_timer(i, due(i));
        for (std::uint32_t i = 20; i < timers; ++i) ctx.set_ranked_timer(i, 100 * us + (i - 20) / 2 * 10 * us, 23 - i);
    }
};

TEST(action_order, ranked_timers_come_first_at_their_instant_by_rank) {
    role_bench b(&make_role<ranked_role>, ps_per_ms);
    // By hand: 100 us: ranked 21 (rank 2), 20 (rank 3), then 0, 5, 10, 15 in scheduling
    // order; 110 us: 23 (rank 0), 22 (rank 1), then 3, 8, 13, 18; 120 us: 1, 6, 11, 16;
    // 130 us: 4, 9, 14, 19; 140 us: 2, 7, 12, 17.
    const std::vector<std::uint32_t> expected{21, 20, 0, 5, 10, 15, 23, 22, 3, 8, 13, 18,
                                              1,  6,  11, 16, 4, 9, 14, 19, 2, 7, 12, 17};
    ASSERT_EQ(g_role->fired.size(), expected.size());
    for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(g_role->fired[k].first, expected[k]) << k;
}

// A role whose 24 timers re-arm themselves 1 ms later each time they fire.
struct periodic_role : ordering_role {
    using ordering_role::ordering_role;
    void on_timer(std::uint32_t id) override {
        ordering_role::on_timer(id);
        ctx.set_timer(id, ctx.local_now() + ps_per_ms);
    }
};

// A served action's slot is taken again by the next one: 24 timers firing 100 times each
// use 24 slots (one per pending action), not 2,400.
TEST(action_order, served_actions_give_their_slots_to_the_next_ones) {
    role_bench b(&make_role<periodic_role>, 100 * ps_per_ms);
    ASSERT_EQ(g_role->fired.size(), 100u * timers);   // at 100 us .. 140 us + k ms, k = 0 .. 99
    EXPECT_EQ(b.es.action_slots(), timers);
}

// Actions made while another is served (none, one or several, due at once or later, some
// replacing a pending timer, some after a step of the clock) keep the order of local time,
// then of scheduling: checked at every firing against a model of the pending timers. (The
// first action made while one is served takes the served entry's place in the heap.)
struct random_role : ordering_role {
    static constexpr std::uint32_t ids = 16, firings = 3000;
    random_stream rng{7, "action_order"};
    std::map<std::uint32_t, std::pair<ps_t, std::uint64_t>> model;   // id -> (local due, scheduling order)
    std::uint64_t order = 0;
    std::uint32_t out_of_order = 0, none_made = 0, several_made = 0, at_once = 0, replaced = 0, steps = 0;
    using ordering_role::ordering_role;
    void arm(std::uint32_t id, ps_t at) {
        if (model.count(id)) ++replaced;
        model[id] = {at, order++};
        ctx.set_timer(id, at);
    }
    void power_on() override {
        for (std::uint32_t i = 0; i < ids; ++i) arm(i, 100 * us + rng.uniform(0, 100) * us);
    }
    void on_timer(std::uint32_t id) override {
        ordering_role::on_timer(id);
        auto first = std::min_element(model.begin(), model.end(),
                                      [](const auto& a, const auto& b) { return a.second < b.second; });
        if (first == model.end() || first->first != id || ctx.local_now() < first->second.first) ++out_of_order;
        model.erase(id);
        if (fired.size() >= firings) return;
        if (rng.uniform(0, 7) == 0) {
            ctx.step_clock(rng.uniform(-20, 20) * us, "test");
            ++steps;
        }
        // None, one or several; at least one while few are pending, so that the run goes on.
        const auto made = std::max<std::int64_t>(rng.uniform(0, 3), model.size() < 4 ? 1 : 0);
        if (made == 0) ++none_made;
        if (made > 1) ++several_made;
        for (std::int64_t k = 0; k < made; ++k) {
            const auto next = static_cast<std::uint32_t>(rng.uniform(0, ids - 1));
            const auto how = rng.uniform(0, 2);
            if (how == 0) ++at_once;
            const ps_t delay = how == 0 ? 0 : how == 1 ? rng.uniform(0, 3) * 10 * us : rng.uniform(1, 300'000) * ps_per_ns;
            arm(next, ctx.local_now() + delay);
        }
    }
};

TEST(action_order, actions_made_while_one_is_served_keep_the_order) {
    role_bench b(&make_role<random_role>, 100 * ps_per_ms);
    const auto& r = static_cast<const random_role&>(*g_role);
    EXPECT_GE(r.fired.size(), random_role::firings);
    EXPECT_TRUE(r.model.empty());   // every timer it armed fired
    EXPECT_EQ(r.out_of_order, 0u);
    // What the run covered.
    EXPECT_GT(r.none_made, 300u);
    EXPECT_GT(r.several_made, 300u);
    EXPECT_GT(r.at_once, 300u);
    EXPECT_GT(r.replaced, 100u);
    EXPECT_GT(r.steps, 100u);
}

} // namespace
} // namespace tte
