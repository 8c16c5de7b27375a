#pragma once
// A switch's MAC table (learned or static): MAC -> port.
//
// Open addressing with linear probing, at most half full, one 8-byte slot per entry with the
// port above the 48-bit MAC. A best-effort frame's look-up reads one cache line, where a
// binary search over a sorted table read one per step (the core switch of a 1024-end-system
// network holds 1024 entries, and large networks miss the cache at each step).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "ttethernet/core/mac.h"

namespace tte {

class mac_table {
  public:
    // The port of `m`, or -1 when it was never learned.
    int find(const mac_address& m) const {
        if (entries_ == 0) return -1;
        const std::uint64_t slot = slots_[slot_of(m.to_u64())];
        return slot == empty ? -1 : static_cast<int>(slot >> 48);
    }
    // `m` is behind `port` from now on. Multicast MACs are never learned.
    void learn(const mac_address& m, std::uint16_t port);
    std::size_t size() const { return entries_; }

  private:
    static constexpr std::uint64_t mac_bits = (std::uint64_t{1} << 48) - 1;
    // The broadcast MAC with port 0xffff: never an entry (a multicast MAC is never learned).
    static constexpr std::uint64_t empty = ~std::uint64_t{0};
    // Where `key` is, or the empty slot it would take.
    std::size_t slot_of(std::uint64_t key) const {
        const std::size_t mask = slots_.size() - 1;
        // Fibonacci hashing: the top bits of the product pick the slot.
        std::size_t i = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
        while (slots_[i] != empty && (slots_[i] & mac_bits) != key) i = (i + 1) & mask;
        return i;
    }
    std::vector<std::uint64_t> slots_;   // a power of two of them, or none
    std::size_t entries_ = 0;
    int shift_ = 64;                     // 64 - log2(slots)
};

} // namespace tte
