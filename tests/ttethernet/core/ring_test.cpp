// ring: FIFO order across wrap-around, growth with wrapped contents, push_front at the
// start of the storage, erase — checked against std::deque driven by the same operations;
// inline slots: where the entries live, the move to the heap and back, moves of rings.
#include "ttethernet/core/ring.h"

#include <deque>
#include <memory>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/inside.h"

namespace tte {
namespace {

template <typename Ring>
void expect_same(Ring& r, const std::deque<int>& d) {
    ASSERT_EQ(r.size(), d.size());
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(r[i], d[i]) << "element " << i;
    if (!d.empty()) {
        EXPECT_EQ(r.front(), d.front());
        EXPECT_EQ(r.back(), d.back());
    }
}

TEST(ring, fifo_order_survives_wrap_around_and_growth) {
    ring<int> r;
    std::deque<int> d;
    int next = 0;
    // Fill 6 of 8, drain 5 (head now at 5), then push 20: the contents wrap, then the
    // storage grows twice while wrapped.
    for (int i = 0; i < 6; ++i) { r.push_back(next); d.push_back(next++); }
    for (int i = 0; i < 5; ++i) { EXPECT_EQ(r.pop_front(), d.front()); d.pop_front(); }
    for (int i = 0; i < 20; ++i) { r.push_back(next); d.push_back(next++); expect_same(r, d); }
    while (!d.empty()) { EXPECT_EQ(r.pop_front(), d.front()); d.pop_front(); }
    EXPECT_TRUE(r.empty());
}

TEST(ring, push_front_at_the_first_slot_wraps_to_the_last) {
    ring<int> r;
    std::deque<int> d;
    r.push_back(1); d.push_back(1);      // head at slot 0
    r.push_front(0); d.push_front(0);    // head moves to slot 7
    r.push_front(-1); d.push_front(-1);  // and to 6
    expect_same(r, d);
    for (int i = 2; i < 12; ++i) { r.push_back(i); d.push_back(i); }   // grows while wrapped
    expect_same(r, d);
    EXPECT_EQ(r.pop_back(), 11); d.pop_back();
    expect_same(r, d);
}

TEST(ring, erase_keeps_the_order_of_the_rest) {
    ring<int> r;
    std::deque<int> d;
    for (int i = 0; i < 7; ++i) { r.push_back(i); d.push_back(i); }
    for (int i = 0; i < 4; ++i) { r.pop_front(); d.pop_front(); }
    for (int i = 7; i < 11; ++i) { r.push_back(i); d.push_back(i); }   // wrapped: slots 4..7, 0..2
    r.erase(2); d.erase(d.begin() + 2);
    expect_same(r, d);
    r.erase(0); d.erase(d.begin());
    expect_same(r, d);
    r.erase(r.size() - 1); d.pop_back();
    expect_same(r, d);
}

// A drained ring starts again at its first slot (a queue holding a frame at a time keeps
// using one cache line), whichever end emptied it; the order is unaffected.
TEST(ring, a_drained_ring_starts_again_at_its_first_slot) {
    ring<int> r;
    r.push_back(1);
    const int* first_slot = &r.front();
    r.push_back(2);
    EXPECT_EQ(r.pop_front(), 1);
    EXPECT_EQ(r.pop_front(), 2);
    r.push_back(3);
    EXPECT_EQ(&r.front(), first_slot);
    r.push_back(4);
    EXPECT_EQ(r.pop_front(), 3);
    EXPECT_EQ(r.pop_back(), 4);
    r.push_back(5);
    EXPECT_EQ(&r.front(), first_slot);
    r.push_back(6);
    EXPECT_EQ(r[1], 6);
}

using test::inside;

// The same operations as a plain ring, on every inline capacity: order across wrap-around,
// growth out of the inline slots while wrapped, push_front and erase.
template <typename Ring>
void drive_like_a_deque() {
    Ring r;
    std::deque<int> d;
    int next = 0;
    for (int round = 0; round < 3; ++round) {
        r.push_back(next); d.push_back(next++);
        r.push_front(next); d.push_front(next++);   // wraps to the last slot
        expect_same(r, d);
        for (int i = 0; i < 11; ++i) { r.push_back(next); d.push_back(next++); expect_same(r, d); }
        r.erase(3); d.erase(d.begin() + 3);
        expect_same(r, d);
        for (int i = 0; i < 9; ++i) { EXPECT_EQ(r.pop_front(), d.front()); d.pop_front(); }
        EXPECT_EQ(r.pop_back(), d.back()); d.pop_back();
        expect_same(r, d);
        while (!d.empty()) { EXPECT_EQ(r.pop_front(), d.front()); d.pop_front(); }
        EXPECT_TRUE(r.empty());
    }
}

TEST(ring, inline_slots_keep_the_fifo_order) {
    drive_like_a_deque<ring<int, 1>>();
    drive_like_a_deque<ring<int, 2>>();
    drive_like_a_deque<ring<int, 4>>();
}

// Up to Inline entries live in the ring itself; a burst moves them to the heap, the drained
// ring comes back into its own slots and keeps the heap storage for the next burst (the same
// storage: no allocation).
TEST(ring, entries_live_inside_the_ring_until_a_burst_and_again_after_it) {
    ring<int, 2> r;
    r.push_back(1);
    r.push_back(2);
    EXPECT_TRUE(inside(r, &r.front()));
    EXPECT_TRUE(inside(r, &r.back()));
    r.push_back(3);   // a third: to the heap
    EXPECT_FALSE(inside(r, &r.front()));
    const int* burst_storage = &r.front();
    EXPECT_EQ(r.pop_front(), 1);
    EXPECT_FALSE(inside(r, &r.front()));   // not drained yet: stays where it is
    EXPECT_EQ(r.pop_front(), 2);
    EXPECT_EQ(r.pop_front(), 3);
    r.push_back(4);
    EXPECT_TRUE(inside(r, &r.front()));
    r.push_back(5);
    r.push_back(6);
    EXPECT_EQ(&r.front(), burst_storage);
    EXPECT_EQ(r.pop_front(), 4);
    EXPECT_EQ(r.pop_back(), 6);
    EXPECT_EQ(r.pop_back(), 5);
    r.push_front(7);
    EXPECT_TRUE(inside(r, &r.front()));
}

// A moved ring (e.g. inside a growing vector) keeps its entries in order, inline or on the
// heap, and the source is left empty; a popped slot lets go of its entry at once.
TEST(ring, moves_keep_the_entries_and_popped_slots_let_go) {
    auto shared = std::make_shared<int>(42);
    std::vector<ring<std::shared_ptr<int>, 2>> rings(1);
    rings[0].push_back(shared);
    rings[0].push_back(std::make_shared<int>(43));
    rings.emplace_back();
    for (int i = 0; i < 5; ++i) rings[1].push_back(std::make_shared<int>(100 + i));   // on the heap
    for (int i = 0; i < 8; ++i) rings.emplace_back();   // the vector grows: every ring moves
    ASSERT_EQ(rings[0].size(), 2u);
    EXPECT_TRUE(inside(rings[0], &rings[0].front()));
    EXPECT_EQ(*rings[0][0], 42);
    EXPECT_EQ(*rings[0][1], 43);
    ASSERT_EQ(rings[1].size(), 5u);
    for (int i = 0; i < 5; ++i) EXPECT_EQ(*rings[1][static_cast<std::size_t>(i)], 100 + i);
    EXPECT_EQ(shared.use_count(), 2);   // moved, not copied
    ring<std::shared_ptr<int>, 2> moved = std::move(rings[0]);
    EXPECT_TRUE(rings[0].empty());
    EXPECT_EQ(shared.use_count(), 2);
    EXPECT_EQ(*moved.pop_front(), 42);
    EXPECT_EQ(shared.use_count(), 1);
    rings[0] = std::move(rings[1]);
    EXPECT_TRUE(rings[1].empty());
    EXPECT_EQ(*rings[0].front(), 100);
    EXPECT_EQ(rings[0].size(), 5u);
}

} // namespace
} // namespace tte
