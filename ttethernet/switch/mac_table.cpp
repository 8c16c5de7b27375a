#include "ttethernet/switch/mac_table.h"

namespace tte {

void mac_table::learn(const mac_address& m, std::uint16_t port) {
    if (m.is_multicast()) return;
    if (2 * (entries_ + 1) > slots_.size()) {
        // Twice the slots (16 at first), every entry placed again.
        std::vector<std::uint64_t> old(slots_.empty() ? 16 : 2 * slots_.size(), empty);
        old.swap(slots_);
        shift_ = 64 - __builtin_ctzll(slots_.size());
        for (const std::uint64_t e : old)
            if (e != empty) slots_[slot_of(e & mac_bits)] = e;
    }
    const std::uint64_t key = m.to_u64();
    std::uint64_t& slot = slots_[slot_of(key)];
    if (slot == empty) ++entries_;
    slot = (std::uint64_t{port} << 48) | key;
}

} // namespace tte
