#pragma once
// How many of the first n elements of a partitioned range satisfy `pred` (std::partition_point
// as an index), by halving steps that depend on n only: each step moves a pointer by a
// conditional move. A frame's CT-ID look-up and a port's search for its next TT reservation
// ask it at every frame, and where the answer falls is random from one frame to the next:
// std::lower_bound's and std::upper_bound's branch per step was mispredicted about every
// other step.
#include <cstddef>

namespace tte {

// `pred` holds for a prefix of [first, first + n) and for nothing after it.
template <class T, class Pred>
std::size_t partition_point_without_branches(const T* first, std::size_t n, Pred pred) {
    if (n == 0) return 0;
    const T* last_in = first;   // the last element found in the prefix (first while none is)
    while (n > 1) {
        const std::size_t half = n / 2;
        const T* const probe = last_in + half;
        last_in = pred(*probe) ? probe : last_in;
        n -= half;
    }
    return static_cast<std::size_t>(last_in - first) + static_cast<std::size_t>(pred(*last_in));
}

} // namespace tte
