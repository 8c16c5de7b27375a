// Releases on the PE clock: an independent drifting clock shifts them in simulation time;
// a synchronised PE follows its reference through corrections.
#include <gtest/gtest.h>

#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {
namespace {

using k = task_event_kind;

rtos_params one_task(ps_t period, ps_t offset) {
    rtos_params p;
    p.tasks = {{"T", period, offset, 0, us(10), 0, execution_model::wcet, 1, {}}};
    return p;
}

// A clock 250 ppm fast reaches local time L at simulation time ceil(L / 1.00025): the k-th
// release (local 0.1 ms + k ms) comes earlier by 250 ppm of it.
TEST(pe_clock, independent_drifting_clock_moves_the_releases) {
    const local_clock fast(250'000);
    task_recorder rec;
    rtos pe("pe", one_task(ms(1), us(100)), pe_clock::independent(fast));
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(10)));
    const auto got = rec.times("T", k::release);
    ASSERT_EQ(got.size(), 10u);
    for (std::size_t i = 0; i < got.size(); ++i) {
        const ps_t local = us(100) + static_cast<ps_t>(i) * ms(1);
        EXPECT_EQ(got[i], fast.sim_at(local));
    }
    // e.g. the last: local 9.1 ms = 9 100 000 000 ps -> 9 100 000 000 / 1.00025 = 9 097 725 568.6 -> ..569
    EXPECT_EQ(got[9], 9'097'725'569);
    EXPECT_FALSE(pe.clock().is_synchronised());
}

// Steps a PE's reference clock at given instants (as the synchronisation service would).
// Each step is followed by clock_changed(), or, with `follow`, by follow_clock() as the end
// system's clock listener does, and by clock_changed() only when it answers false.
struct clock_step {
    ps_t at;
    ps_t delta;
};
class stepper : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(stepper);
    stepper(sc_core::sc_module_name n, local_clock& ref, rtos& pe, std::vector<clock_step> steps, bool follow)
        : sc_core::sc_module(n), ref_(ref), pe_(pe), steps_(std::move(steps)), follow_(follow) {
        SC_THREAD(run);
    }
    std::vector<bool> followed;   // follow_clock()'s answers

  private:
    void run() {
        for (const clock_step& s : steps_) {
            wait(to_sc(s.at - now_ps()));
            ref_.correct(now_ps(), s.delta);
            if (follow_) followed.push_back(pe_.follow_clock());
            if (!follow_ || !followed.back()) pe_.clock_changed();
        }
    }
    local_clock& ref_;
    rtos& pe_;
    std::vector<clock_step> steps_;
    bool follow_;
};

// The reference is stepped +300 us at 2.5 ms and -100 us at 4.9 ms, each time followed by
// clock_changed():
//   releases at local 0, 1, 2 ms = sim 0, 1, 2 ms; from 2.5 ms local = sim + 0.3 ms: local 3,
//   4, 5 ms at sim 2.7, 3.7, 4.7 ms; at 4.9 ms local = 5.2 ms is stepped to 5.1 ms, so from
//   then on local = sim + 0.2 ms: local 6, 7 ms at sim 5.8, 6.8 ms.
TEST(pe_clock, synchronised_pe_follows_corrections_of_its_reference) {
    local_clock reference;
    task_recorder rec;
    rtos pe("pe", one_task(ms(1), 0), pe_clock::synchronised(reference));
    stepper s("stepper", reference, pe, {{us(2500), us(300)}, {us(4900), -us(100)}}, false);
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(us(7500)));
    EXPECT_EQ(rec.times("T", k::release),
              (std::vector<ps_t>{0, ms(1), ms(2), us(2700), us(3700), us(4700), us(5800), us(6800)}));
    EXPECT_TRUE(pe.clock().is_synchronised());
    EXPECT_EQ(&pe.clock().base(), &reference);
}

// Nine corrections of +1 us (at 1..9 ms), then one of +100 us at 12 ms, each followed by
// follow_clock() (and clock_changed() when it answers false):
//   T (10 ms period, offset 0): release 0 at 0; release 1 (local 10 ms) is 10 ms ahead, so
//   it is armed clock_arm_margin (50 us) early, at 9.95 ms; the corrections move it to
//   10 ms - 9 x 1 us = 9.991 ms, never before 9.95 ms: no re-arm (follow_clock true); the
//   wake-up at 9.95 ms arms 9.991 ms exactly. Release 2 (local 20 ms) is then at 19.991 ms,
//   armed at 19.941 ms; the +100 us step moves it to 19.891 ms, before the armed instant:
//   follow_clock answers false, clock_changed re-arms, the release comes at 19.891 ms.
TEST(pe_clock, small_corrections_keep_an_early_armed_release_a_large_one_re_arms_it) {
    local_clock reference;
    task_recorder rec;
    rtos pe("pe", one_task(ms(10), 0), pe_clock::synchronised(reference));
    std::vector<clock_step> steps;
    for (int i = 1; i <= 9; ++i) steps.push_back({ms(i), us(1)});
    steps.push_back({ms(12), us(100)});
    stepper s("stepper", reference, pe, steps, true);
    pe.set_observer(&rec);
    sc_core::sc_start(to_sc(ms(25)));
    EXPECT_EQ(rec.times("T", k::release), (std::vector<ps_t>{0, us(9991), us(19891)}));
    EXPECT_EQ(s.followed, (std::vector<bool>{true, true, true, true, true, true, true, true, true, false}));
}

} // namespace
} // namespace tte::rtos::test
