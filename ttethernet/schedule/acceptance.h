#pragma once
// The per-VL acceptance rules that switches and end systems apply alike (as6802.md §6.2,
// §6.3), and the CT-ID lookup they both need. Pure logic on local times.
#include <climits>
#include <cstdint>
#include <optional>
#include <vector>

#include "ttethernet/core/observer.h"
#include "ttethernet/core/partition_point.h"
#include "ttethernet/schedule/tt_window.h"

namespace tte {

// TT: a frame is accepted if its last bit falls inside the VL's receive window of some
// period, and only the first one of each period.
class tt_acceptance {
  public:
    tt_acceptance(ps_t period, ps_t window_start, ps_t window_end)
        : period_(period), start_(window_start), end_(window_end) {}
    ps_t period() const { return period_; }
    // The period index of an accepted frame, or the reason it is dropped.
    std::optional<drop_reason> accept(ps_t local_arrival, std::int64_t& period_index) {
        const auto k = tt_period_of_arrival(local_arrival, period_, start_, end_);
        if (!k) return drop_reason::tt_outside_window;
        if (*k == last_period_) return drop_reason::tt_duplicate;
        last_period_ = period_index = *k;
        return std::nullopt;
    }

  private:
    ps_t period_, start_, end_;
    std::int64_t last_period_ = INT64_MIN;
};

// RC policing: drop a frame whose gap to the last accepted frame is below BAG - jitter.
class rc_policer {
  public:
    explicit rc_policer(ps_t min_gap) : min_gap_(min_gap) {}
    bool accept(ps_t local_arrival) {
        if (last_accept_ != INT64_MIN && local_arrival - last_accept_ < min_gap_) return false;
        last_accept_ = local_arrival;
        return true;
    }

  private:
    ps_t min_gap_;
    ps_t last_accept_ = INT64_MIN;
};

// The CT-IDs of a VL table sorted by CT-ID, kept apart from the table: find(id) is the index
// of the entry with that CT-ID, or -1. Every critical frame a device receives is looked up;
// a binary search over 2-byte keys stays within a few cache lines, where one over the
// table's entries (each with its egress list) reads a line per probe — a dozen cold lines
// per frame in the core switch of a large network.
class ct_id_index {
  public:
    ct_id_index() = default;
    template <typename T, typename IdOf>
    ct_id_index(const std::vector<T>& sorted, IdOf id_of) {
        ids_.reserve(sorted.size());
        for (const T& e : sorted) ids_.push_back(id_of(e));
    }
    int find(std::uint16_t id) const {
        const std::size_t below_or_at =
            partition_point_without_branches(ids_.data(), ids_.size(), [id](std::uint16_t key) { return key <= id; });
        return below_or_at > 0 && ids_[below_or_at - 1] == id ? static_cast<int>(below_or_at - 1) : -1;
    }

  private:
    std::vector<std::uint16_t> ids_;
};

} // namespace tte
