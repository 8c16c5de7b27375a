#pragma once
// Two fake contexts driven alike (the same role with two ways of arming its timers, say) kept
// the same records: every state change (time, new state, reason), clock step (time, delta)
// and dispatched PCF (time, type, membership, integration cycle).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

#include "tests/ttethernet/sync/fake_context.h"

namespace tte::test {

inline void expect_same_history(const fake_context& a, const fake_context& b, const std::string& where) {
    ASSERT_EQ(a.states.size(), b.states.size()) << where << "\n" << a.state_log();
    for (std::size_t i = 0; i < a.states.size(); ++i) {
        EXPECT_EQ(a.states[i].real, b.states[i].real) << where << ", change " << i;
        EXPECT_EQ(a.states[i].to, b.states[i].to) << where << ", change " << i;
        EXPECT_EQ(a.states[i].reason, b.states[i].reason) << where << ", change " << i;
    }
    ASSERT_EQ(a.steps.size(), b.steps.size()) << where;
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        EXPECT_EQ(a.steps[i].real, b.steps[i].real) << where << ", step " << i;
        EXPECT_EQ(a.steps[i].delta, b.steps[i].delta) << where << ", step " << i;
    }
    ASSERT_EQ(a.sent.size(), b.sent.size()) << where;
    for (std::size_t i = 0; i < a.sent.size(); ++i) {
        EXPECT_EQ(a.sent[i].real, b.sent[i].real) << where << ", PCF " << i;
        EXPECT_EQ(a.sent[i].fields.type, b.sent[i].fields.type) << where << ", PCF " << i;
        EXPECT_EQ(a.sent[i].fields.membership_new, b.sent[i].fields.membership_new) << where << ", PCF " << i;
        EXPECT_EQ(a.sent[i].fields.integration_cycle, b.sent[i].fields.integration_cycle) << where << ", PCF " << i;
    }
}

// What the runs of such a comparison covered: restarts, clock steps back, and the timer
// events the lazy arming saved against arming every cycle.
struct arming_tally {
    std::uint64_t restarts = 0, steps_back = 0, saved = 0;
    void add(const fake_context& lazy, const fake_context& every, std::uint64_t lazy_restarts) {
        restarts += lazy_restarts;
        for (const auto& step : lazy.steps) steps_back += step.delta < 0;
        saved += every.timers_fired - lazy.timers_fired;
    }
    void print(const char* what) const {
        std::printf("%s: %llu timer events fewer, %llu restarts, %llu steps back\n", what,
                    static_cast<unsigned long long>(saved), static_cast<unsigned long long>(restarts),
                    static_cast<unsigned long long>(steps_back));
    }
};

} // namespace tte::test
