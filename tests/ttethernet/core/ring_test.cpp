// ring: FIFO order across wrap-around, growth with wrapped contents, push_front at the
// start of the storage, erase — checked against std::deque driven by the same operations.
#include "ttethernet/core/ring.h"

#include <deque>

#include <gtest/gtest.h>

namespace tte {
namespace {

void expect_same(ring<int>& r, const std::deque<int>& d) {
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

} // namespace
} // namespace tte
