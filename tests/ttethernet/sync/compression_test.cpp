// The fault-tolerant compression function (as6802.md §3.4, §8 "Compression").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "ttethernet/sync/compression.h"

namespace tte {
namespace {

constexpr ps_t t = 80 * ps_per_ns;   // one tick
constexpr auto c4 = five_input_rule::midpoint_p2_p4;
constexpr auto sal = five_input_rule::median_p3;

// ---- fault_tolerant_value: the table of §3.4, by hand ----

TEST(fault_tolerant_value, one_to_five_inputs_as_in_the_table) {
    // Inputs deliberately unsorted; sorted they are p1 <= p2 <= ...
    EXPECT_EQ(fault_tolerant_value({700}, c4), 700);                       // p1
    EXPECT_EQ(fault_tolerant_value({710, 700}, c4), 705);                  // (700+710)/2
    EXPECT_EQ(fault_tolerant_value({730, 700, 710}, c4), 710);             // p2
    EXPECT_EQ(fault_tolerant_value({740, 700, 730, 710}, c4), 720);        // (710+730)/2
    EXPECT_EQ(fault_tolerant_value({790, 700, 740, 710, 730}, c4), 725);   // (710+740)/2
    EXPECT_EQ(fault_tolerant_value({790, 700, 740, 710, 730}, sal), 730);  // p3
}

TEST(fault_tolerant_value, only_five_inputs_depend_on_the_rule) {
    for (std::vector<ps_t> in : {std::vector<ps_t>{1}, {1, 9}, {1, 5, 9}, {1, 4, 6, 9}})
        EXPECT_EQ(fault_tolerant_value(in, c4), fault_tolerant_value(in, sal));
}

TEST(fault_tolerant_value, averages_round_to_the_earlier_picosecond) {
    EXPECT_EQ(fault_tolerant_value({0, 3}, c4), 1);       // 1.5 -> 1
    EXPECT_EQ(fault_tolerant_value({-3, 0}, c4), -2);     // -1.5 -> -2 (earlier)
    EXPECT_EQ(fault_tolerant_value({0, 1, 2, 5}, c4), 1); // (1+2)/2 = 1.5 -> 1
}

TEST(fault_tolerant_value, six_or_more_drop_max_f_1_at_each_end) {
    const std::vector<ps_t> six = {10, 20, 30, 40, 50, 60};
    EXPECT_EQ(fault_tolerant_value(six, c4, 0), 35);   // f = 0 still drops one: (20+50)/2
    EXPECT_EQ(fault_tolerant_value(six, c4, 1), 35);   // (20+50)/2
    EXPECT_EQ(fault_tolerant_value(six, c4, 2), 35);   // (30+40)/2
    const std::vector<ps_t> seven = {10, 20, 30, 40, 50, 60, 1000};
    EXPECT_EQ(fault_tolerant_value(seven, c4, 1), 40);   // (20+60)/2
    EXPECT_EQ(fault_tolerant_value(seven, c4, 2), 40);   // (30+50)/2
    const std::vector<ps_t> eight = {0, 1, 2, 3, 4, 5, 6, 100};
    EXPECT_EQ(fault_tolerant_value(eight, sal, 2), 3);   // (2+5)/2 = 3.5 -> 3
}

TEST(fault_tolerant_value, no_input_is_an_error) {
    EXPECT_THROW(fault_tolerant_value({}, c4), std::invalid_argument);
}

// ---- fault tolerance: f extreme inputs cannot pull FT outside the correct range ----

// A small deterministic generator (no rand()).
std::uint64_t lcg(std::uint64_t& s) { return s = s * 6364136223846793005ULL + 1442695040888963407ULL; }

// For n inputs of which `faulty` are arbitrary: every split of the faulty ones into
// "very early" and "very late", many random correct sets within one precision.
void expect_tolerates(std::size_t n, std::uint32_t faulty, five_input_rule rule) {
    std::uint64_t seed = 12345 + n * 31 + faulty;
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<ps_t> correct;
        for (std::size_t i = 0; i < n - faulty; ++i) correct.push_back(static_cast<ps_t>(lcg(seed) % (80 * t)));
        const auto [lo, hi] = std::minmax_element(correct.begin(), correct.end());
        for (std::uint32_t early = 0; early <= faulty; ++early) {
            std::vector<ps_t> all = correct;
            for (std::uint32_t k = 0; k < faulty; ++k) all.push_back(k < early ? -1'000'000 * t : 1'000'000 * t);
            const ps_t ft = fault_tolerant_value(all, rule, faulty);
            EXPECT_GE(ft, *lo) << "n=" << n << " f=" << faulty << " early=" << early;
            EXPECT_LE(ft, *hi) << "n=" << n << " f=" << faulty << " early=" << early;
        }
    }
}

TEST(fault_tolerant_value, one_faulty_input_stays_within_the_correct_ones) {
    for (std::size_t n = 3; n <= 12; ++n) {
        expect_tolerates(n, 1, c4);
        expect_tolerates(n, 1, sal);
    }
}

TEST(fault_tolerant_value, two_faulty_inputs_need_the_median_rule_at_five) {
    expect_tolerates(5, 2, sal);
    for (std::size_t n = 6; n <= 12; ++n) expect_tolerates(n, 2, c4);
    // (p2+p4)/2 with two early faults among five: p2 is a faulty value.
    // Correct 0, 10, 20 ticks; faulty -1000, -1000: (-1000 + 10)/2 = -495 ticks.
    EXPECT_EQ(fault_tolerant_value({0, 10 * t, 20 * t, -1000 * t, -1000 * t}, c4, 2), -495 * t);
    EXPECT_EQ(fault_tolerant_value({0, 10 * t, 20 * t, -1000 * t, -1000 * t}, sal, 2), 0);
}

// ---- membership ----

TEST(membership_or, ors_the_inputs) {
    EXPECT_EQ(membership_or({}), 0u);
    EXPECT_EQ(membership_or({0x1, 0x4, 0x20}), 0x25u);
    EXPECT_EQ(membership_or({0x3, 0x6}), 0x7u);                  // overlapping bits count once
    EXPECT_EQ(membership_or({0x80000000u, 0x1}), 0x80000001u);  // bit 31 (32nd SM)
}

// ---- compression_instance: collection with observation windows ----

compression_config config(std::uint32_t f, five_input_rule rule = c4) {
    compression_config c;
    c.observation_window = 80 * t;   // OW = P
    c.max_observation_windows = f + 1;
    c.calculation_overhead = 5 * t;
    c.rule5 = rule;
    c.faulty_sms = f;
    return c;
}

// Drive an instance as the CM does: add PCFs in time order, closing windows at their ends.
compression_result run(const compression_config& cfg, std::vector<std::pair<ps_t, std::uint32_t>> pcfs) {
    compression_instance inst(cfg, 7, pcfs.front().first, pcfs.front().second);
    for (std::size_t i = 1; i < pcfs.size(); ++i) {
        while (inst.collecting() && inst.deadline() < pcfs[i].first) inst.close_window();
        if (!inst.add(pcfs[i].first, pcfs[i].second)) ADD_FAILURE() << "rejected PCF at " << pcfs[i].first;
    }
    while (inst.collecting()) inst.close_window();
    return inst.result();
}

TEST(compression_instance, single_pcf_uses_one_window) {
    // C4 medium, f = 0: IN permanent at 609 -> CP = 609 + 1*80 + 5 = 694 (= cm_scheduled_pit).
    compression_instance inst(config(0), 3, 609 * t, 0x1);
    EXPECT_TRUE(inst.collecting());
    EXPECT_EQ(inst.deadline(), 689 * t);   // end of the first window: 609 + 80
    inst.close_window();
    EXPECT_FALSE(inst.collecting());
    const compression_result r = inst.result();
    EXPECT_EQ(r.integration_cycle, 3u);
    EXPECT_EQ(r.fault_tolerant_pit, 609 * t);
    EXPECT_EQ(r.compressed_pit, 694 * t);
    EXPECT_EQ(inst.deadline(), 694 * t);   // after collection: the compressed pit
    EXPECT_EQ(r.windows_used, 1u);
    EXPECT_EQ(r.membership, 0x1u);
}

TEST(compression_instance, five_sms_in_one_window) {
    // Permanent at 609, 611, 613, 616, 620 (f = 0, one window to 689).
    // FT = (p2+p4)/2 = (611+616)/2 = 613.5 ticks; CP = FT + 85.
    const compression_result r =
        run(config(0), {{609 * t, 0x1}, {611 * t, 0x2}, {613 * t, 0x4}, {616 * t, 0x8}, {620 * t, 0x10}});
    EXPECT_EQ(r.inputs, 5u);
    EXPECT_EQ(r.fault_tolerant_pit, 613 * t + t / 2);
    EXPECT_EQ(r.compressed_pit, 698 * t + t / 2);
    EXPECT_EQ(r.membership, 0x1Fu);
    EXPECT_EQ(r.windows_used, 1u);
}

TEST(compression_instance, result_is_independent_of_the_windows_used) {
    const compression_config cfg = config(2);   // up to 3 windows of 80 ticks
    // (a) all five within 10 ticks: window 1 has further PCFs, so window 2 opens and stays
    //     empty: 2 windows. FT = (p2+p4)/2 = (2+6)/2 = 4.
    const compression_result a = run(cfg, {{0, 1}, {2 * t, 2}, {4 * t, 4}, {6 * t, 8}, {10 * t, 16}});
    // (b) spread over three windows ([0,80], [80,160], [160,240]): 0, 50 | 100, 150 | 200.
    //     FT = (50+150)/2 = 100.
    const compression_result b = run(cfg, {{0, 1}, {50 * t, 2}, {100 * t, 4}, {150 * t, 8}, {200 * t, 16}});
    // (c) alone: 1 window, FT = p1 = 0.
    const compression_result c = run(cfg, {{0, 1}});
    EXPECT_EQ(a.windows_used, 2u);
    EXPECT_EQ(b.windows_used, 3u);
    EXPECT_EQ(c.windows_used, 1u);
    EXPECT_EQ(a.fault_tolerant_pit, 4 * t);
    EXPECT_EQ(b.fault_tolerant_pit, 100 * t);
    EXPECT_EQ(c.fault_tolerant_pit, 0);
    // CP - FT = max_OW*OW + calc = 3*80 + 5 = 245 ticks, whatever the collection took.
    for (const compression_result& r : {a, b, c}) EXPECT_EQ(r.compressed_pit - r.fault_tolerant_pit, 245 * t);
    // And C4's formula p1 + max_OW*OW + calc + (FT - p1) (p1 = 0 here):
    EXPECT_EQ(b.compressed_pit, 0 + 3 * 80 * t + 5 * t + (100 * t - 0));
}

TEST(compression_instance, collection_stops_after_max_windows_or_an_empty_window) {
    // f = 1 (up to two windows).
    compression_instance inst(config(1), 0, 0, 1);
    inst.close_window();                       // window 1 [0, 80] had no further PCF ...
    EXPECT_FALSE(inst.collecting());           // ... so collection stops at once
    EXPECT_FALSE(inst.add(90 * t, 2));         // later PCFs start a new instance

    compression_instance two(config(1), 0, 0, 1);
    EXPECT_TRUE(two.add(30 * t, 2));
    two.close_window();                        // further PCF in window 1: open window 2
    EXPECT_TRUE(two.collecting());
    EXPECT_EQ(two.deadline(), 160 * t);
    EXPECT_TRUE(two.add(150 * t, 4));
    two.close_window();                        // max_OW = 2 reached
    EXPECT_FALSE(two.collecting());
    EXPECT_FALSE(two.add(161 * t, 8));
    EXPECT_EQ(two.result().membership, 0x7u);
    EXPECT_EQ(two.result().fault_tolerant_pit, 30 * t);   // p2 of 0, 30, 150
}

TEST(compression_instance, pcf_at_the_window_end_belongs_to_the_window) {
    compression_instance inst(config(0), 0, 0, 1);
    inst.close_window();                       // handled first ...
    EXPECT_TRUE(inst.add(80 * t, 2));          // ... the PCF permanent at the same instant still counts
    EXPECT_FALSE(inst.add(80 * t + 1, 4));
    EXPECT_EQ(inst.result().fault_tolerant_pit, 40 * t);
}

TEST(compression_instance, faulty_inputs_keep_the_compressed_pit_in_the_correct_range) {
    // f = 1, five inputs; SM 4 is faulty and very early (-70 ticks, still collected because
    // it opens the collection). Correct SMs at 0, 3, 5, 9: FT = (p2+p4)/2 = (0+5)/2 = 2.5.
    const compression_result r =
        run(config(1), {{-70 * t, 16}, {0, 1}, {3 * t, 2}, {5 * t, 4}, {9 * t, 8}});
    EXPECT_GE(r.fault_tolerant_pit, 0);
    EXPECT_LE(r.fault_tolerant_pit, 9 * t);
    EXPECT_EQ(r.fault_tolerant_pit, 2 * t + t / 2);
    EXPECT_EQ(r.membership, 0x1Fu);            // the faulty SM's bit is in the OR all the same
}

TEST(compression_instance, shift_keeps_relative_timing) {
    compression_instance inst(config(1), 0, 100 * t, 1);
    inst.add(110 * t, 2);
    inst.shift(-50 * t);
    EXPECT_EQ(inst.deadline(), 130 * t);       // window end 180 -> 130
    inst.close_window();
    inst.close_window();
    EXPECT_EQ(inst.result().fault_tolerant_pit, 55 * t);           // (50+60)/2
    EXPECT_EQ(inst.result().compressed_pit, (55 + 165) * t);
}

} // namespace
} // namespace tte
