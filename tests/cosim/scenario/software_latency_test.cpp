// The end system's `software_latency` key: the typed profile, the formula, every kind of bad
// value reported with line, column and key path, and the TT plan moving the source's
// transmission by the latency when TT is among the classes.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "cosim/scenario/loader.h"
#include "cosim/scenario/tt_plan.h"

namespace tte::cosim {
namespace {

constexpr ps_t us = ps_per_us;
constexpr ps_t ns = ps_per_ns;

std::string all_errors(const load_result& r) {
    std::string out;
    for (const diagnostic& d : r.errors) out += d.to_string() + "\n";
    return out;
}

// A two-end-system network; `es` is the sender's device map (without braces).
std::string scenario_with(const std::string& es) {
    return "name: t\nduration: 10 ms\nnetwork:\n  devices:\n"
           "    - { name: a, kind: end_system, " + es + " }\n"
           "    - { name: sw, kind: switch }\n"
           "    - { name: b, kind: end_system }\n"
           "  links:\n    - { ends: [a, sw], length: 10 m }\n    - { ends: [sw, b], length: 10 m }\n"
           "  virtual_links:\n"
           "    - { id: 10, class: TT, from: a, to: b, size: 124 B, period: 1 ms, offset: 100 us }\n";
}

load_result load(const std::string& yaml) { return load_scenario_text(yaml, "t.yaml"); }

bool has(const load_result& r, const std::string& text) {
    return std::any_of(r.errors.begin(), r.errors.end(),
                       [&](const diagnostic& d) { return d.to_string().find(text) != std::string::npos; });
}

TEST(SoftwareLatency, FormulaBasePerByteAndSteps) {
    software_latency p;
    EXPECT_FALSE(p.configured());
    EXPECT_EQ(p.delay(traffic_class::be, 1518), 0);
    p.base = 40 * us;
    p.per_byte = 2 * ns;
    p.steps = {{123, 90 * us}, {1000, 5 * us}};
    // 64 B: 40 + 0.128; 123 B: no step yet (strictly above); 124 B: + 90; 1001 B: + 5 more.
    EXPECT_EQ(p.for_size(64), 40 * us + 128 * ns);
    EXPECT_EQ(p.for_size(123), 40 * us + 246 * ns);
    EXPECT_EQ(p.for_size(124), 130 * us + 248 * ns);
    EXPECT_EQ(p.for_size(1000), 130 * us + 2000 * ns);
    EXPECT_EQ(p.for_size(1001), 135 * us + 2002 * ns);
    // Default classes: RC and BE, not TT (a controller sends TT from its schedule), never PCF.
    EXPECT_EQ(p.delay(traffic_class::tt, 124), 0);
    EXPECT_EQ(p.delay(traffic_class::rc, 124), p.for_size(124));
    EXPECT_EQ(p.delay(traffic_class::be, 124), p.for_size(124));
    EXPECT_EQ(p.delay(traffic_class::pcf, 124), 0);
}

TEST(SoftwareLatency, LoadsTheProfile) {
    const auto r = load(scenario_with(
        "software_latency: { base: 40 us, per_byte: 80 ns, steps: [ { above: 123 B, add: 90 us } ], classes: [TT, BE] }"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const software_latency& p = r.value->find_device("a")->host_latency;
    EXPECT_EQ(p.base, 40 * us);
    EXPECT_EQ(p.per_byte, 80 * ns);
    ASSERT_EQ(p.steps.size(), 1u);
    EXPECT_EQ(p.steps[0].above, 123u);
    EXPECT_EQ(p.steps[0].add, 90 * us);
    EXPECT_TRUE(p.applies(traffic_class::tt));
    EXPECT_FALSE(p.applies(traffic_class::rc));
    EXPECT_TRUE(p.applies(traffic_class::be));
    EXPECT_FALSE(r.value->find_device("b")->host_latency.configured());
}

TEST(SoftwareLatency, DefaultClassesAreRcAndBe) {
    const auto r = load(scenario_with("software_latency: { base: 10 us }"));
    ASSERT_TRUE(r.ok()) << all_errors(r);
    const software_latency& p = r.value->find_device("a")->host_latency;
    EXPECT_EQ(p.base, 10 * us);
    EXPECT_FALSE(p.applies(traffic_class::tt));
    EXPECT_TRUE(p.applies(traffic_class::rc));
    EXPECT_TRUE(p.applies(traffic_class::be));
}

TEST(SoftwareLatency, EveryBadValueIsReportedWithItsPosition) {
    // Line 5 is the sender's device map; the columns are found by text search.
    const std::string es =
        "software_latency: { base: 40, per_byte: -1 ns, stepz: [], steps: [ { above: 200 B, add: 1 us }, "
        "{ above: 100 B, add: 1 us }, { above: 1518 B, add: 1 us }, { add: 1 us }, { above: 130 B, add: fast } ], "
        "classes: [TT, PCF, TT] }";
    const std::string y = scenario_with(es);
    const auto r = load(y);
    ASSERT_FALSE(r.ok());
    std::istringstream in(y);
    std::string line;
    for (int i = 0; i < 5; ++i) std::getline(in, line);
    auto at = [&](const std::string& needle) {
        return "t.yaml:5:" + std::to_string(line.find(needle) + 1) + ": ";
    };
    const std::string sl = "network.devices[0].software_latency";
    EXPECT_TRUE(has(r, at("40,") + sl + ".base: ")) << all_errors(r);                      // missing unit
    EXPECT_TRUE(has(r, at("-1 ns") + sl + ".per_byte: ")) << all_errors(r);                // negative
    EXPECT_TRUE(has(r, at("stepz") + sl + ".stepz: ")) << all_errors(r);                   // unknown key
    EXPECT_TRUE(has(r, at("100 B") + sl + ".steps[1].above: steps must be in increasing")) << all_errors(r);
    EXPECT_TRUE(has(r, at("1518 B") + sl + ".steps[2].above: a step above 1518 B never applies")) << all_errors(r);
    EXPECT_TRUE(has(r, sl + ".steps[3].above: missing required key")) << all_errors(r);
    EXPECT_TRUE(has(r, at("fast") + sl + ".steps[4].add: ")) << all_errors(r);
    EXPECT_TRUE(has(r, at("PCF") + sl + ".classes[1]: unknown traffic class 'PCF'")) << all_errors(r);
    EXPECT_TRUE(has(r, sl + ".classes[2]: traffic class 'TT' listed twice")) << all_errors(r);
}

TEST(SoftwareLatency, OnASwitchIsAnError) {
    const auto r = load("name: t\nduration: 10 ms\nnetwork:\n  devices:\n"
                        "    - { name: a, kind: end_system }\n"
                        "    - { name: sw, kind: switch, software_latency: { base: 1 us } }\n"
                        "  links:\n    - { ends: [a, sw], length: 10 m }\n");
    ASSERT_FALSE(r.ok());
    EXPECT_TRUE(has(r, "t.yaml:6:33: network.devices[1].software_latency: 'software_latency' applies to end systems only"))
        << all_errors(r);
}

TEST(SoftwareLatency, TtPlanSendsAfterTheHostLatencyOnlyWhenTtIsListed) {
    // 124 B: 40 us + 90 us. Arrival at sw = send + (124 + 8) B x 80 ns + 50 ns.
    for (bool tt : {true, false}) {
        const std::string classes = tt ? "[TT, RC, BE]" : "[RC, BE]";
        const auto r = load(scenario_with("software_latency: { base: 40 us, steps: [ { above: 123 B, add: 90 us } ], "
                                          "classes: " + classes + " }"));
        ASSERT_TRUE(r.ok()) << all_errors(r);
        const auto plan = plan_tt(*r.value);
        ASSERT_EQ(plan.size(), 1u);
        ASSERT_EQ(plan[0].hops.size(), 2u);
        const ps_t send = 100 * us + (tt ? 130 * us : 0);
        EXPECT_EQ(plan[0].hops[0].send, send) << classes;
        EXPECT_EQ(plan[0].hops[0].arrival, send + 132 * 80 * ns + 50 * ns) << classes;
    }
}

} // namespace
} // namespace tte::cosim
