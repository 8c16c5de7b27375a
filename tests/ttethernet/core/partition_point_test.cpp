// partition_point_without_branches: the length of the prefix a predicate holds for, at every
// range length from 0 to 40 and every prefix length, on a range of values and of structs.
#include "ttethernet/core/partition_point.h"

#include <gtest/gtest.h>

#include <vector>

namespace tte {
namespace {

TEST(partition_point, finds_every_prefix_length_at_every_range_length) {
    for (std::size_t n = 0; n <= 40; ++n) {
        std::vector<int> values(n);
        for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<int>(10 * i);
        for (std::size_t prefix = 0; prefix <= n; ++prefix) {
            const int bound = static_cast<int>(10 * prefix) - 5;   // values below it: the prefix
            EXPECT_EQ(partition_point_without_branches(values.data(), n, [bound](int v) { return v < bound; }),
                      prefix)
                << n << " values, prefix " << prefix;
        }
    }
}

TEST(partition_point, reads_structs_through_the_predicate) {
    struct span {
        long start, length;
    };
    const std::vector<span> spans = {{0, 2}, {2, 3}, {9, 1}, {12, 4}};
    auto ended_by = [&](long t) {
        return partition_point_without_branches(spans.data(), spans.size(),
                                                [t](const span& s) { return s.start + s.length <= t; });
    };
    EXPECT_EQ(ended_by(0), 0u);
    EXPECT_EQ(ended_by(2), 1u);
    EXPECT_EQ(ended_by(5), 2u);
    EXPECT_EQ(ended_by(9), 2u);
    EXPECT_EQ(ended_by(10), 3u);
    EXPECT_EQ(ended_by(16), 4u);
}

} // namespace
} // namespace tte
