// first_unended_reservation: the first TT reservation of a port that has not ended at a phase
// of the cluster cycle, against a linear scan, at every phase around every start and end of
// tables of 1 to 12 reservations.
#include "ttethernet/port/egress_port.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace tte {
namespace {

std::size_t by_scan(const std::vector<tt_reservation>& slots, ps_t phase) {
    std::size_t i = 0;
    while (i < slots.size() && slots[i].start + slots[i].length <= phase) ++i;
    return i;
}

TEST(reservation_search, equals_a_scan_at_every_phase) {
    std::mt19937_64 rng(11);
    for (std::size_t count = 1; count <= 12; ++count) {
        for (int layout = 0; layout < 20; ++layout) {
            // Sorted, non-overlapping, some back to back.
            std::vector<tt_reservation> slots;
            ps_t at = static_cast<ps_t>(rng() % 5);
            for (std::size_t i = 0; i < count; ++i) {
                const ps_t length = 1 + static_cast<ps_t>(rng() % 6);
                slots.push_back({at, length});
                at += length + static_cast<ps_t>(rng() % 3);   // 0: the next starts where this ends
            }
            std::vector<ps_t> phases = {0, at, at + 5};
            for (const tt_reservation& r : slots)
                for (ps_t d = -1; d <= 1; ++d) {
                    phases.push_back(r.start + d);
                    phases.push_back(r.start + r.length + d);
                }
            for (const ps_t phase : phases) {
                if (phase < 0) continue;
                ASSERT_EQ(first_unended_reservation(slots, phase), by_scan(slots, phase))
                    << count << " reservations, phase " << phase;
            }
        }
    }
}

TEST(reservation_search, finds_nothing_in_an_empty_table) {
    EXPECT_EQ(first_unended_reservation({}, 0), 0u);
    EXPECT_EQ(first_unended_reservation({}, 7), 0u);
}

} // namespace
} // namespace tte
