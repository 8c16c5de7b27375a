// ct_id_index: the index of a VL table's entry by CT-ID, -1 for a CT-ID the table lacks
// (below, between and above its CT-IDs), over a table sorted by CT-ID as devices keep them.
#include "ttethernet/schedule/acceptance.h"

#include <gtest/gtest.h>

namespace tte {
namespace {

struct vl_entry {
    std::uint16_t id;
    int payload;
};

TEST(ct_id_index, finds_each_entry_and_nothing_else) {
    const std::vector<vl_entry> table = {{3, 30}, {7, 70}, {8, 80}, {1000, 1}, {65535, 2}};
    const ct_id_index index(table, [](const vl_entry& e) { return e.id; });
    for (std::size_t i = 0; i < table.size(); ++i) EXPECT_EQ(index.find(table[i].id), static_cast<int>(i));
    for (std::uint16_t absent : {0, 2, 4, 6, 9, 999, 1001, 65534}) EXPECT_EQ(index.find(absent), -1) << absent;
}

// Every table size from 1 to 40 (the halving steps differ with the size), keys spaced so that
// every gap below, between and above them is probed.
TEST(ct_id_index, finds_every_entry_and_no_gap_at_every_table_size) {
    for (std::uint16_t size = 1; size <= 40; ++size) {
        std::vector<vl_entry> table;
        for (std::uint16_t i = 0; i < size; ++i) table.push_back({static_cast<std::uint16_t>(5 + 3 * i), i});
        const ct_id_index index(table, [](const vl_entry& e) { return e.id; });
        for (std::uint16_t id = 0; id <= 5 + 3 * size; ++id) {
            const int expected = id >= 5 && (id - 5) % 3 == 0 && (id - 5) / 3 < size ? (id - 5) / 3 : -1;
            ASSERT_EQ(index.find(id), expected) << "size " << size << ", CT-ID " << id;
        }
        ASSERT_EQ(index.find(65535), -1) << "size " << size;
    }
}

TEST(ct_id_index, an_empty_table_finds_nothing) {
    const ct_id_index none;
    EXPECT_EQ(none.find(0), -1);
    EXPECT_EQ(none.find(7), -1);
    const ct_id_index empty(std::vector<vl_entry>{}, [](const vl_entry& e) { return e.id; });
    EXPECT_EQ(empty.find(7), -1);
}

} // namespace
} // namespace tte
