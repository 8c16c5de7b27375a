// inline_vector: the first N elements live inside the object; past N the elements move to
// heap storage in order; pop_back, front and iteration see the same elements as a
// std::vector driven by the same operations.
#include "ttethernet/core/inline_vector.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/inside.h"

namespace tte {
namespace {

struct item {
    std::int64_t a = 0;
    std::uint32_t b = 0;
};

using test::inside;

template <typename V>
void expect_same(const V& v, const std::vector<item>& ref) {
    ASSERT_EQ(v.size(), ref.size());
    std::size_t i = 0;
    for (const item& x : v) {
        EXPECT_EQ(x.a, ref[i].a) << "element " << i;
        EXPECT_EQ(x.b, ref[i].b) << "element " << i;
        ++i;
    }
}

TEST(inline_vector, the_first_elements_live_inside_it) {
    inline_vector<item, 4> v;
    EXPECT_TRUE(v.empty());
    for (int i = 0; i < 4; ++i) v.emplace_back() = {i, static_cast<std::uint32_t>(10 * i)};
    EXPECT_TRUE(v.is_inline());
    EXPECT_EQ(v.data(), v.inline_storage());
    EXPECT_TRUE(inside(v, &v[3]));
    EXPECT_EQ(v.capacity(), 4u);
}

TEST(inline_vector, past_its_inline_elements_it_grows_on_the_heap_in_order) {
    inline_vector<item, 4> v;
    std::vector<item> ref;
    for (int i = 0; i < 37; ++i) {
        const item x{i * 3 - 50, static_cast<std::uint32_t>(i)};
        v.emplace_back() = x;
        ref.push_back(x);
        expect_same(v, ref);
    }
    EXPECT_FALSE(v.is_inline());
    EXPECT_FALSE(inside(v, &v.front()));
    EXPECT_EQ(v.capacity(), 64u);   // 4, doubled four times
    for (int i = 0; i < 30; ++i) {
        v.pop_back();
        ref.pop_back();
    }
    expect_same(v, ref);
    EXPECT_EQ(v.front().a, -50);
    v.emplace_back() = {7, 7};   // a new element starts zeroed, then takes the value
    ref.push_back({7, 7});
    expect_same(v, ref);
    EXPECT_EQ(v.capacity(), 64u);   // it stays where it grew
}

TEST(inline_vector, a_new_element_is_value_initialised) {
    inline_vector<item, 2> v;
    v.emplace_back() = {5, 5};
    v.pop_back();
    const item& fresh = v.emplace_back();
    EXPECT_EQ(fresh.a, 0);
    EXPECT_EQ(fresh.b, 0u);
}

} // namespace
} // namespace tte
