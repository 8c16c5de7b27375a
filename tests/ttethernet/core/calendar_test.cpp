// The network calendar: entries fire at their instants, in (time, scheduling order), with
// sc_event-like notify/reschedule/cancel, and interleave correctly with SystemC processes.
#include "ttethernet/core/calendar.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace tte {
namespace {

struct fired {
    int id;
    ps_t at;
    bool operator==(const fired& o) const { return id == o.id && at == o.at; }
};

// A set of timers that log when they fire; `on_fire` may act on the calendar.
struct probes {
    struct probe {
        probes* owner;
        int id;
        std::unique_ptr<timer> t;
    };
    std::vector<fired> log;
    std::vector<std::unique_ptr<probe>> all;
    std::function<void(int)> on_fire;
    explicit probes(int n) {
        for (int i = 0; i < n; ++i) {
            auto p = std::make_unique<probe>();
            p->owner = this;
            p->id = i;
            p->t = std::make_unique<timer>(p.get(), [](void* self) {
                auto* pr = static_cast<probe*>(self);
                pr->owner->log.push_back({pr->id, now_ps()});
                if (pr->owner->on_fire) pr->owner->on_fire(pr->id);
            });
            all.push_back(std::move(p));
        }
    }
    timer& operator[](int i) { return *all[static_cast<std::size_t>(i)]->t; }
};

// A SystemC thread that acts on the calendar at given instants.
struct script : sc_core::sc_module {
    SC_HAS_PROCESS(script);
    std::vector<std::pair<ps_t, std::function<void()>>> steps;
    explicit script(sc_core::sc_module_name n) : sc_core::sc_module(n) { SC_THREAD(go); }
    void go() {
        for (auto& [at, f] : steps) {
            if (at > now_ps()) wait(to_sc(at - now_ps()));
            f();
        }
    }
};

TEST(Calendar, FiresAtTheInstantsInTimeThenSchedulingOrder) {
    probes p(5);
    script s("s");
    s.steps.push_back({0, [&] {
                           p[0].notify_at(300);
                           p[1].notify_at(100);
                           p[2].notify_at(300);   // same instant as 0, scheduled after it
                           p[3].notify_at(200);
                           p[4].notify_at(300);
                       }});
    sc_core::sc_start(to_sc(1000));
    const std::vector<fired> want = {{1, 100}, {3, 200}, {0, 300}, {2, 300}, {4, 300}};
    EXPECT_EQ(p.log, want);
}

TEST(Calendar, NotifyKeepsTheEarlierRescheduleReplacesCancelRemoves) {
    probes p(4);
    script s("s");
    s.steps.push_back({10, [&] {
                           p[0].notify_at(500);
                           p[0].notify_at(700);   // later: ignored
                           p[1].notify_at(500);
                           p[1].notify_at(200);   // earlier: wins
                           p[2].notify_at(200);
                           p[2].reschedule(800);  // replaced, even though later
                           p[3].notify_at(300);
                           p[3].cancel();
                           EXPECT_TRUE(p[0].pending());
                           EXPECT_EQ(p[0].due(), 500);
                           EXPECT_FALSE(p[3].pending());
                       }});
    sc_core::sc_start(to_sc(1000));
    const std::vector<fired> want = {{1, 200}, {0, 500}, {2, 800}};
    EXPECT_EQ(p.log, want);
}

TEST(Calendar, AnEntryForTheCurrentInstantRunsAfterThoseAlreadyDue) {
    probes p(4);
    script s("s");
    s.steps.push_back({0, [&] {
                           p[0].notify_at(100);
                           p[1].notify_at(100);
                       }});
    p.on_fire = [&](int id) {
        if (id == 0) p[2].notify_at(now_ps());        // now: after 1, same instant
        if (id == 2) p[3].notify_at(now_ps() - 50);   // the past is clamped to now
    };
    sc_core::sc_start(to_sc(1000));
    const std::vector<fired> want = {{0, 100}, {1, 100}, {2, 100}, {3, 100}};
    EXPECT_EQ(p.log, want);
}

TEST(Calendar, AProcessSchedulingForNowGetsItInTheSameInstant) {
    probes p(2);
    script s("s");
    s.steps.push_back({250, [&] { p[0].notify_at(250); }});
    s.steps.push_back({400, [&] {
                           p[1].notify_at(900);
                           p[1].notify_at(400);   // an earlier head re-arms the kernel event
                       }});
    sc_core::sc_start(to_sc(1000));
    const std::vector<fired> want = {{0, 250}, {1, 400}};
    EXPECT_EQ(p.log, want);
}

// Running ahead: entries before the kernel's next activity are served in the same kernel
// activation (now_ps() is each entry's instant); an external entry, the next activity of a
// SystemC process and the run-ahead limit each stop it.
TEST(Calendar, RunsAheadOnlyUpToTheKernelsNextActivityAndNeverThroughExternalEntries) {
    probes p(6);
    std::vector<ps_t> kernel_time;   // the kernel's time at each firing
    p.on_fire = [&](int) { kernel_time.push_back(kernel_now_ps()); };
    p[3].set_external(true);
    script s("s");
    s.steps.push_back({0, [&] {
                           p[0].notify_at(100);
                           p[1].notify_at(200);
                           p[2].notify_at(300);   // after the script's activity at 250
                           p[3].notify_at(400);   // external
                           p[4].notify_at(500);
                           p[5].notify_at(1200);  // beyond the limit
                       }});
    s.steps.push_back({250, [] {}});
    calendar::current().run_ahead_until(1000);
    sc_core::sc_start(to_sc(2000));
    const std::vector<fired> want = {{0, 100}, {1, 200}, {2, 300}, {3, 400}, {4, 500}, {5, 1200}};
    EXPECT_EQ(p.log, want);
    // At 100: 0, then 1 ahead (the script's 250 is the next activity, so 2 waits). At 300:
    // 2; 3 is external, so it waits for the kernel at 400, where 4 follows ahead; 5 lies
    // beyond the limit and waits for the kernel at 1200.
    const std::vector<ps_t> want_kernel = {100, 100, 300, 400, 400, 1200};
    EXPECT_EQ(kernel_time, want_kernel);
}

// The naive model of the calendar: each pending timer's (due, scheduling order), and the
// operations applied to it and to the probes alike.
struct naive_model {
    std::map<int, std::pair<ps_t, std::uint64_t>> due;
    std::uint64_t order = 0;
    // On timer `id`, due `at`: notify (keeps the earlier; half the time), reschedule, or
    // cancel (unless `may_cancel` is false), as the next random number says.
    void random_operation(probes& p, std::mt19937_64& rng, int id, ps_t at, bool may_cancel = true) {
        switch (rng() % 4) {
        case 0:
        case 1: notify(p, id, at); break;
        case 2:
            due[id] = {at, order++};
            p[id].reschedule(at);
            break;
        default:
            if (!may_cancel) break;
            due.erase(id);
            p[id].cancel();
        }
    }
    void notify(probes& p, int id, ps_t at) {
        auto it = due.find(id);
        if (it == due.end() || at < it->second.first) due[id] = {at, order++};
        p[id].notify_at(at);
    }
    // Timer `id` fires now: true if it is the pending entry with the smallest (due, order),
    // due now. It leaves the model.
    bool fires(int id) {
        auto best = due.begin();
        for (auto it = due.begin(); it != due.end(); ++it)
            if (it->second < best->second) best = it;
        const bool right = best != due.end() && best->first == id && best->second.first == now_ps();
        due.erase(id);
        return right;
    }
};

// Random operations against a naive model: every firing must be the pending entry with the
// smallest (time, scheduling order), at its time; nothing may fire twice or be lost.
// `n` timers under random notify/reschedule/cancel from inside callbacks; returns the most
// entries that were pending at once.
std::size_t check_random_operations_against_a_naive_model(int n) {
    probes p(n);
    std::size_t most_pending = 0;
    naive_model model;
    std::mt19937_64 rng(7);
    int fired_count = 0, mismatches = 0;
    auto act = [&] {
        for (int k = 0; k < 3; ++k) {
            const int id = static_cast<int>(rng() % n);
            const ps_t at = now_ps() + static_cast<ps_t>(rng() % 50);   // many ties
            model.random_operation(p, rng, id, at);
        }
    };
    p.on_fire = [&](int id) {
        ++fired_count;
        most_pending = std::max(most_pending, model.due.size());
        if (!model.fires(id)) ++mismatches;
        if (fired_count < 20000) act();
    };
    script s("s");
    s.steps.push_back({0, [&] {
                           for (int i = 0; i < std::max(10, n / 4); ++i) act();
                       }});
    sc_core::sc_start(to_sc(10 * ps_per_ms));
    EXPECT_GE(fired_count, 20000);
    EXPECT_EQ(mismatches, 0);
    EXPECT_TRUE(model.due.empty());   // what the model still holds never fired
    return most_pending;
}

TEST(Calendar, RandomOperationsMatchANaiveModel) { check_random_operations_against_a_naive_model(64); }

// From 256 pending entries on, each firing also prefetches the next entry's owner, and the
// entries are kept in the wheel's buckets: the order must stay the same.
TEST(Calendar, RandomOperationsOnALargeHeapMatchANaiveModel) {
    EXPECT_GE(check_random_operations_against_a_naive_model(800), 256u);   // calendar.h: prefetch_min_entries
}

// Entries due far apart, at changing rates, with few and with many pending: the wheel's
// buckets, the far heap beyond the wheel's span, the changes of bucket width, and the layout
// without a wheel for few entries, all against the naive model. Four phases of `per_phase`
// firings each: few timers due within a microsecond (no wheel), then all timers with
// delays from picoseconds to two seconds (wheel and far heap), then dense short delays (the
// buckets narrow), then sparse long ones (they widen).
struct spread_run {
    int mismatches = 0, fired = 0;
    std::size_t most_wheel = 0, most_far = 0;
    bool saw_no_wheel = false, saw_wheel = false;
    std::vector<unsigned> shifts;   // bucket widths seen, in order of appearance
    bool model_empty = false;
};

spread_run run_spread_operations(int n, int per_phase) {
    probes p(n);
    spread_run r;
    naive_model model;
    std::mt19937_64 rng(11);
    auto delay = [&](int phase) -> ps_t {
        switch (phase) {
        case 0: return static_cast<ps_t>(rng() % ps_per_us);
        case 1:
            switch (rng() % 4) {
            case 0: return static_cast<ps_t>(rng() % 50);   // ties
            case 1: return static_cast<ps_t>(rng() % (100 * ps_per_us));
            case 2: return static_cast<ps_t>(rng() % (5 * ps_per_ms));
            default: return static_cast<ps_t>(rng() % (2 * ps_per_s));
            }
        case 2: return static_cast<ps_t>(rng() % (2 * ps_per_us));
        default: return static_cast<ps_t>(rng() % (20 * ps_per_ms));
        }
    };
    auto act = [&](int self) {
        const int phase = r.fired / per_phase;
        const int ids = phase == 0 ? 4 : n;
        // The fired timer again (so that the population never dies out), then random ones.
        if (self >= 0) model.notify(p, self, now_ps() + delay(phase));   // not pending: the new instant
        for (int k = 0; k < 3; ++k) {
            const int id = static_cast<int>(rng() % static_cast<std::uint64_t>(ids));
            const ps_t at = now_ps() + delay(phase);
            model.random_operation(p, rng, id, at, model.due.size() > 2);   // a few stay pending
        }
    };
    p.on_fire = [&](int id) {
        ++r.fired;
        if (!model.fires(id)) ++r.mismatches;
        const calendar::occupancy o = calendar::current().where();
        r.most_wheel = std::max(r.most_wheel, o.wheel);
        r.most_far = std::max(r.most_far, o.far);
        (o.no_wheel ? r.saw_no_wheel : r.saw_wheel) = true;
        if (!o.no_wheel && (r.shifts.empty() || r.shifts.back() != o.bucket_shift)) r.shifts.push_back(o.bucket_shift);
        if (r.fired < 4 * per_phase) act(id);
    };
    script s("s");
    s.steps.push_back({0, [&] {
                           for (int i = 0; i < 4; ++i) act(-1);
                       }});
    sc_core::sc_start(to_sc(100 * ps_per_s));
    r.model_empty = model.due.empty();
    return r;
}

TEST(Calendar, EntriesSpreadOverSecondsAtChangingRatesMatchANaiveModel) {
    const spread_run r = run_spread_operations(800, 70000);
    EXPECT_GE(r.fired, 4 * 70000);
    EXPECT_EQ(r.mismatches, 0);
    EXPECT_TRUE(r.model_empty);   // what the model still holds never fired
    // The run went through every layout (else it would prove nothing about them).
    EXPECT_TRUE(r.saw_no_wheel);
    EXPECT_TRUE(r.saw_wheel);
    EXPECT_GT(r.most_wheel, 100u);
    EXPECT_GT(r.most_far, 10u);
    EXPECT_GE(r.shifts.size(), 3u);
}

// A timer's hot range: from the first member to the end of the last, nothing when they are
// the wrong way round, and never more than 1 KiB of prefetches.
TEST(Calendar, HotRangeSpansTheNamedMembersAndIsBounded) {
    struct layout {
        std::uint64_t a;
        std::uint32_t b[5];
        std::uint64_t c;
        char big[4096];
    } s{};
    EXPECT_EQ(hot_range(&s.a, &s.c), 8u + 20u + 4u + 8u);   // 4 bytes of padding before c
    EXPECT_EQ(hot_range(&s.a, &s.a), 8u);
    EXPECT_EQ(hot_range(&s.c, &s.a), 0u);
    EXPECT_EQ(hot_range(&s.a, &s.big), 1024u);
}

} // namespace
} // namespace tte
