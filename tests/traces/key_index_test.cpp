// key_index against std::map as the oracle: every key keeps its own entry through the
// table's growth, a new key starts empty, and keys whose slots collide stay apart.
#include <gtest/gtest.h>

#include <cstdint>
#include <map>
#include <vector>

#include "traces/key_index.h"

namespace tte::traces {
namespace {

TEST(key_index, a_new_key_starts_empty_and_keeps_what_was_stored) {
    key_index<int> index;
    int a = 1, b = 2;
    EXPECT_EQ(index[7], nullptr);
    index[7] = &a;
    EXPECT_EQ(index[8], nullptr);
    index[8] = &b;
    EXPECT_EQ(index[7], &a);
    EXPECT_EQ(index[8], &b);
    EXPECT_EQ(index.size(), 2u);
}

// The reports' keys: (class << 32 | vl << 16 | device), many devices per VL and many VLs.
// 20,000 keys grow the table from 64 to 65,536 slots; at every step each earlier key still
// finds its own entry.
TEST(key_index, every_key_keeps_its_entry_through_growth) {
    key_index<std::uint64_t> index;
    std::map<std::uint64_t, std::uint64_t> oracle;   // key -> the value its entry holds
    std::vector<std::uint64_t> storage(20000);
    std::vector<std::uint64_t> keys;
    for (std::uint64_t cls = 0; cls < 4; ++cls)
        for (std::uint64_t vl = 0; vl < 50; ++vl)
            for (std::uint64_t dev = 0; dev < 100; ++dev) keys.push_back(cls << 32 | vl << 16 | (dev * 7 % 1089));
    ASSERT_EQ(keys.size(), storage.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        std::uint64_t*& slot = index[keys[i]];
        ASSERT_EQ(slot, nullptr) << "key " << keys[i] << " was never stored";
        storage[i] = i * 3 + 1;
        slot = &storage[i];
        oracle[keys[i]] = storage[i];
        if (i % 997 == 0)
            for (const auto& [k, v] : oracle) {
                std::uint64_t* p = index[k];
                ASSERT_NE(p, nullptr) << "key " << k << " lost after " << i + 1 << " keys";
                ASSERT_EQ(*p, v) << "key " << k;
            }
    }
    EXPECT_EQ(index.size(), keys.size());
    for (const auto& [k, v] : oracle) EXPECT_EQ(*index[k], v);
    EXPECT_EQ(index.size(), keys.size());   // looking up stored keys adds none
}

// Keys that share a first slot must stay apart: 24 keys whose hash (the table's Fibonacci
// hashing, top six bits for the 64 slots of a fresh table) is slot 60, so that their probe
// runs past the table's last slot and on from slot 0.
TEST(key_index, keys_sharing_a_first_slot_stay_apart_across_the_table_end) {
    std::vector<std::uint64_t> keys;
    for (std::uint64_t k = 0; keys.size() < 24; ++k)
        if (((k * 0x9e3779b97f4a7c15ull) >> 58) == 60) keys.push_back(k);
    key_index<std::uint64_t> index;
    for (const std::uint64_t k : keys) {
        ASSERT_EQ(index[k], nullptr) << "key " << k;
        index[k] = new std::uint64_t(k);
    }
    for (const std::uint64_t k : keys) {
        ASSERT_NE(index[k], nullptr) << "key " << k;
        EXPECT_EQ(*index[k], k);
        delete index[k];
    }
    EXPECT_EQ(index.size(), keys.size());
}

} // namespace
} // namespace tte::traces
