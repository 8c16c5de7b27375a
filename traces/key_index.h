#pragma once
// A report's index from a packed 64-bit key to its entry (an object that lives elsewhere and
// never moves, e.g. a std::map node), for the look-up that every delivered or dropped frame
// makes.
//
// Open addressing with linear probing, at most half full, one 16-byte slot per key. Why not
// std::unordered_map: its look-up divides by a prime and then follows a bucket to a node of
// its own, two dependent reads before the entry's; in a large network (1024 end systems, a
// few thousand flows) each of them missed the cache at every delivery. Here the slot is the
// only read before the entry.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tte::traces {

template <class T>
class key_index {
  public:
    // Never a key: the reports' packed keys leave the top byte clear.
    static constexpr std::uint64_t no_key = ~std::uint64_t{0};

    // The entry of `key`, a null pointer the first time `key` is asked for (the caller then
    // stores its entry there). Valid until the next call.
    T*& operator[](std::uint64_t key) {
        if (2 * (used_ + 1) > slots_.size()) grow();
        slot& s = slots_[find(key)];
        if (s.key != key) {
            s.key = key;
            s.value = nullptr;
            ++used_;
        }
        return s.value;
    }
    std::size_t size() const { return used_; }

  private:
    struct slot {
        std::uint64_t key = no_key;
        T* value = nullptr;
    };
    // Where `key` is, or the free slot it would take.
    std::size_t find(std::uint64_t key) const {
        const std::size_t mask = slots_.size() - 1;
        // Fibonacci hashing: the top bits of the product pick the slot (packed keys differ
        // in their low bits, the device, most of all).
        std::size_t i = static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> shift_);
        while (slots_[i].key != no_key && slots_[i].key != key) i = (i + 1) & mask;
        return i;
    }
    // Twice the slots (64 at first), every key placed again.
    void grow() {
        std::vector<slot> old(slots_.empty() ? 64 : 2 * slots_.size());
        old.swap(slots_);
        shift_ = 64 - __builtin_ctzll(slots_.size());
        for (const slot& s : old)
            if (s.key != no_key) slots_[find(s.key)] = s;
    }
    std::vector<slot> slots_;   // a power of two of them, or none
    std::size_t used_ = 0;
    int shift_ = 64;
};

} // namespace tte::traces
