#include "ttethernet/core/calendar.h"

#include <algorithm>
#include <stdexcept>

namespace tte {

namespace {
// One per simulation context. Never deleted: the kernel may still refer to its process
// until the context itself goes away at exit.
calendar* instance = nullptr;
sc_core::sc_simcontext* instance_context = nullptr;
} // namespace

calendar& calendar::current() {
    if (!instance || instance_context != sc_core::sc_get_curr_simcontext()) {
        instance_context = sc_core::sc_get_curr_simcontext();
        instance = new calendar("tte_calendar");
    }
    return *instance;
}

calendar* calendar::find() {
    return instance && instance_context == sc_core::sc_get_curr_simcontext() ? instance : nullptr;
}

calendar::calendar(sc_core::sc_module_name name) : sc_core::sc_module(name) {
    SC_METHOD(run);
    sensitive << wake_;
    dont_initialize();
}

std::uint32_t calendar::add_timer(void* owner, callback fn, const void* hot, std::uint32_t hot_bytes) {
    target t;
    t.owner = owner;
    auto known = std::find(callbacks_.begin(), callbacks_.end(), fn);
    if (known == callbacks_.end()) {
        if (callbacks_.size() > std::numeric_limits<std::uint16_t>::max())
            throw std::length_error("calendar: more than 65536 distinct timer callbacks");
        callbacks_.push_back(fn);
        known = callbacks_.end() - 1;
    }
    t.fn = static_cast<std::uint16_t>(known - callbacks_.begin());
    const std::ptrdiff_t offset = static_cast<const char*>(hot) - static_cast<const char*>(owner);
    if (hot != nullptr && offset >= 0 && offset <= std::numeric_limits<std::uint16_t>::max()) {
        t.hot_offset = static_cast<std::uint16_t>(offset);
        t.hot_bytes = static_cast<std::uint16_t>(std::min<std::uint32_t>(hot_bytes, 1024));
    }
    targets_.push_back(t);
    pos_.push_back(npos);
    nodes_.emplace_back();
    return static_cast<std::uint32_t>(targets_.size() - 1);
}

// --- the far heap ---------------------------------------------------------------------

void calendar::far_sift_up(std::size_t i, key k) {
    key* h = far_.data();
    while (i > 0) {
        const std::size_t parent = (i - 1) / arity;
        if (!before(k, h[parent])) break;
        h[i] = h[parent];
        pos_[h[i].id] = far_tag | static_cast<std::uint32_t>(i);
        i = parent;
    }
    h[i] = k;
    pos_[k.id] = far_tag | static_cast<std::uint32_t>(i);
}

void calendar::far_sift_down(std::size_t i, key k) {
    key* h = far_.data();
    const std::size_t n = far_.size();
    for (std::size_t first = arity * i + 1; first < n; first = arity * i + 1) {
        std::size_t child = first;
        for (std::size_t c = first + 1; c < std::min(first + arity, n); ++c)
            if (before(h[c], h[child])) child = c;
        if (!before(h[child], k)) break;
        h[i] = h[child];
        pos_[h[i].id] = far_tag | static_cast<std::uint32_t>(i);
        i = child;
    }
    h[i] = k;
    pos_[k.id] = far_tag | static_cast<std::uint32_t>(i);
}

// Removes far entry i; the caller has marked its timer (not pending, or placed elsewhere).
void calendar::far_remove_at(std::size_t i) {
    const key last = far_.back();
    far_.pop_back();
    if (i == far_.size()) return;
    if (i > 0 && before(last, far_[(i - 1) / arity]))
        far_sift_up(i, last);
    else
        far_sift_down(i, last);
}

// --- placement ----------------------------------------------------------------------------

void calendar::insert(key k) {
    nodes_[k.id].at = k.at;
    nodes_[k.id].seq = k.seq;
    if (no_wheel_) {
        // Unsorted: the earliest is tracked as entries come and found again when it goes.
        few_.push_back(k);
        if (few_.size() == 1 || before(k, few_[earliest_])) earliest_ = few_.size() - 1;
        pos_[k.id] = near_tag;
    } else if (k.at < near_end_) {
        near_insert(k);
    } else if (k.at < horizon()) {
        link(k);
    } else {
        far_.emplace_back();
        far_sift_up(far_.size() - 1, k);
    }
}

// k into the sorted keys h[first, i) (slot i free): the later ones move up a slot, from the end.
[[gnu::always_inline]] inline void calendar::insert_sorted(key* h, std::size_t first, std::size_t i, key k) {
    for (; i > first && before(k, h[i - 1]); --i) h[i] = h[i - 1];
    h[i] = k;
}

void calendar::near_insert(key k) {
    // Usually due after most of the bucket (a new entry has the latest scheduling order, and
    // an entry due at this instant goes after those already due): searched from the end.
    near_.emplace_back();
    insert_sorted(near_.data(), near_head_, near_.size() - 1, k);
    pos_[k.id] = near_tag;
}

void calendar::link(key k) {
    // Due in [near_end_, horizon()): a bucket other than the current one. Joined at the head
    // (its list is in reverse scheduling order; refill() turns it round).
    const auto b = static_cast<std::uint32_t>(k.at >> shift_) & wheel_mask;
    nodes_[k.id].next = heads_[b];
    heads_[b] = k.id;
    occupied_[b / 64] |= std::uint64_t{1} << (b % 64);
    pos_[k.id] = wheel_tag;
    ++wheel_count_;
}

void calendar::remove(std::uint32_t id) {
    const std::uint32_t p = pos_[id];
    pos_[id] = npos;
    if (p == near_tag && no_wheel_) {
        std::size_t i = 0;
        while (few_[i].id != id) ++i;
        take_few(i);
    } else if (p == near_tag) {
        std::size_t i = near_head_;
        while (near_[i].id != id) ++i;
        near_.erase(near_.begin() + static_cast<std::ptrdiff_t>(i));
    } else if (p == wheel_tag) {
        // Buckets hold a few entries: a walk from the head finds the one before it.
        const auto b = static_cast<std::uint32_t>(nodes_[id].at >> shift_) & wheel_mask;
        std::uint32_t before_it = npos;
        for (std::uint32_t e = heads_[b]; e != id; e = nodes_[e].next) before_it = e;
        const std::uint32_t after = nodes_[id].next;
        if (before_it == npos)
            heads_[b] = after;
        else
            nodes_[before_it].next = after;
        if (heads_[b] == npos) occupied_[b / 64] &= ~(std::uint64_t{1} << (b % 64));
        --wheel_count_;
    } else {
        far_remove_at(p & ~far_tag);
    }
}

void calendar::take_few(std::size_t i) {
    few_[i] = few_.back();
    few_.pop_back();
    std::size_t e = 0;
    for (std::size_t j = 1; j < few_.size(); ++j) e = before(few_[j], few_[e]) ? j : e;
    earliest_ = e;
}

void calendar::start_bucket_at(ps_t at) {
    const ps_t width = ps_t{1} << shift_;
    bucket_start_ = at & ~(width - 1);
    near_end_ = bucket_start_ + width;
    bucket_ = static_cast<std::uint32_t>(at >> shift_) & wheel_mask;
}

void calendar::pull_far() {
    const ps_t end = horizon();
    while (!far_.empty() && far_.front().at < end) {
        const key k = far_.front();
        far_remove_at(0);
        insert(k);   // the same key: its place in the order does not change
    }
}

bool calendar::refill() {
    near_.clear();
    near_head_ = 0;
    if (wheel_count_ == 0 && far_.empty()) return false;
    if (wheel_count_ == 0) {
        // Nothing within the wheel's span: it starts again at the earliest far entry.
        start_bucket_at(far_.front().at);
        pull_far();
        return true;   // that entry is in near_ now
    }
    // The next non-empty bucket after the current one (the current one is empty: its entries
    // are in near_), by the occupancy bits, wrapping around the wheel.
    const std::uint32_t from = (bucket_ + 1) & wheel_mask;
    std::uint32_t word = from / 64;
    std::uint64_t bits = occupied_[word] & (~std::uint64_t{0} << (from % 64));
    while (bits == 0) {
        word = (word + 1) % (wheel_buckets / 64);
        bits = occupied_[word];
    }
    const std::uint32_t b = word * 64 + static_cast<std::uint32_t>(__builtin_ctzll(bits));
    bucket_start_ += static_cast<ps_t>((b - bucket_) & wheel_mask) << shift_;
    near_end_ = bucket_start_ + (ps_t{1} << shift_);
    bucket_ = b;
    occupied_[word] &= ~(std::uint64_t{1} << (b % 64));
    // The bucket's entries, sorted. Turned round they are in scheduling order, so those that
    // share an instant are in order already; a large bucket (the synchronisation frames of a
    // whole network, due within a few nanoseconds) is sorted the general way.
    for (std::uint32_t id = heads_[b]; id != npos; id = nodes_[id].next) {
        const node& n = nodes_[id];
        near_.push_back(key{n.at, n.seq, id});
        pos_[id] = near_tag;
    }
    wheel_count_ -= near_.size();
    std::reverse(near_.begin(), near_.end());   // scheduling order
    if (near_.size() > 16) {
        std::sort(near_.begin(), near_.end(), before);
    } else {
        for (std::size_t i = 1; i < near_.size(); ++i) insert_sorted(near_.data(), 0, i, near_[i]);
    }
    heads_[b] = npos;
    pull_far();
    return true;
}

void calendar::adapt_width(ps_t now) {
    // Few entries (a small network): no wheel, all in few_, whose scan for the earliest is
    // then cheaper than a bucket's handling. Else buckets about as wide as the mean time between two
    // events since the last look (so that most hold one or two), the width changed only when
    // off by more than a factor of two. Hysteresis both ways: a layout change re-places every
    // entry.
    const ps_t gap = (now - adapted_at_) / static_cast<ps_t>(fired_ - adapted_fired_);
    adapted_at_ = now;
    adapted_fired_ = fired_;
    const std::size_t pending = pending_count();
    if (no_wheel_ ? pending <= few_entries * 2 : pending < few_entries) {
        if (!no_wheel_) rebuild(true, shift_);
        return;
    }
    unsigned want = 0;
    for (ps_t w = gap; w > 1; w >>= 1) ++want;
    want = std::clamp(want, 8u, 40u);
    if (no_wheel_ || want + 1 < shift_ || want > shift_ + 1) rebuild(false, want);
}

void calendar::rebuild(bool no_wheel, unsigned shift) {
    // Every pending entry goes back in under the new layout, its key unchanged (between two
    // callbacks: from fire_head(), before the callback of the entry it took).
    spill_.assign(near_.begin() + static_cast<std::ptrdiff_t>(near_head_), near_.end());
    spill_.insert(spill_.end(), few_.begin(), few_.end());
    near_.clear();
    near_head_ = 0;
    few_.clear();
    for (std::uint32_t b = 0; b < wheel_buckets; ++b) {
        for (std::uint32_t id = heads_[b]; id != npos; id = nodes_[id].next)
            spill_.push_back(key{nodes_[id].at, nodes_[id].seq, id});
        heads_[b] = npos;
    }
    std::fill(std::begin(occupied_), std::end(occupied_), 0);
    wheel_count_ = 0;
    spill_.insert(spill_.end(), far_.begin(), far_.end());
    far_.clear();
    // In key order: near_ takes each at its end, each wheel bucket in order.
    std::sort(spill_.begin(), spill_.end(), before);
    no_wheel_ = no_wheel;
    shift_ = shift;
    // Without a wheel the buckets' bounds are not read; with one, they start at the earliest.
    if (!no_wheel) start_bucket_at(spill_.empty() ? now_ps() : spill_.front().at);
    for (const key& k : spill_) insert(k);
}

// --- the interface ------------------------------------------------------------------------

void calendar::notify_at(std::uint32_t id, ps_t at) {
    const ps_t now = now_ps();
    if (at < now) at = now;
    if (pos_[id] != npos) {
        if (nodes_[id].at <= at) return;   // due earlier already
        remove(id);
    }
    insert(key{at, seq_++, id});
    arm();
}

void calendar::reschedule(std::uint32_t id, ps_t at) {
    if (pos_[id] != npos) remove(id);
    notify_at(id, at);
}

void calendar::cancel(std::uint32_t id) {
    if (pos_[id] != npos) remove(id);
    // The kernel event may stay armed for the cancelled instant: run() then finds nothing
    // due and arms the next one.
}

void calendar::arm_kernel() {
    const ps_t at = head().at;
    armed_at_ = at;
    wake_.notify(to_sc(at - kernel_now_ps()));
}

[[gnu::always_inline]] inline void calendar::fire_head() {
    // The head leaves before its callback runs (which may schedule it again).
    std::uint32_t id;
    if (no_wheel_) {
        id = few_[earliest_].id;
        take_few(earliest_);
    } else {
        id = near_[near_head_++].id;
    }
    pos_[id] = npos;
    if (++fired_ == adapt_at_) {
        adapt_width(nodes_[id].at);
        adapt_at_ = fired_ + adapt_every;
    }
    const target t = targets_[id];   // a copy: the callback may add timers
    // The entry due next is the next one of the bucket (unless the callback schedules an
    // earlier one): start loading its owner's fields now, so that in a large network their
    // cache misses overlap this callback's work instead of following it. A small network
    // stays in the cache: there it would cost instructions only.
    if (!no_wheel_ && near_head_ < near_.size() && pending_count() >= prefetch_min_entries) {
        const target& n = targets_[near_[near_head_].id];
        // Every line the range touches (the range need not start a line), as a fixed number
        // of prefetches, the last line repeated for a shorter range (a prefetch of a line
        // already on its way costs an issue slot): the ranges of a network's timers differ
        // (a link's 3 lines, a port's 5, a device's 7), and a loop over the lines ended with
        // a mispredicted branch whenever the next timer was of another kind than the last.
        const auto hot = reinterpret_cast<std::uintptr_t>(n.owner) + n.hot_offset;
        const auto first = hot & ~std::uintptr_t{63};
        const std::uintptr_t span = n.hot_bytes == 0 ? 0 : ((hot + n.hot_bytes - 1) & ~std::uintptr_t{63}) - first;
        for (std::uintptr_t k = 0; k < prefetched_lines; ++k)
            __builtin_prefetch(reinterpret_cast<const void*>(first + std::min<std::uintptr_t>(64 * k, span)));
    }
    callbacks_[t.fn](t.owner);
}

void calendar::run() {
    armed_at_ = never;
    running_ = true;
    const ps_t now = kernel_now_ps();
    while (settle() && head().at <= now) fire_head();
    // Ahead: only while no other process is runnable now (it could touch the network at
    // this instant), and only before the kernel's next activity and the end of the run.
    if (ahead_limit_ > now && settle() && !targets_[head().id].external) {
        // Zero when some process is runnable or notified at this instant (then the limit
        // is now and nothing runs ahead); the kernel answers its maximum time when nothing
        // is pending at all: compare unsigned.
        const std::uint64_t to_next = sc_core::sc_time_to_pending_activity().value();
        const auto room = static_cast<std::uint64_t>(ahead_limit_ - now);
        const ps_t until = to_next < room ? now + static_cast<ps_t>(to_next) : ahead_limit_;
        while (settle() && head().at < until && !targets_[head().id].external) {
            detail::network_now = head().at;
            ++served_ahead_;
            fire_head();
        }
        detail::network_now = -1;
    }
    running_ = false;
    arm();
}

} // namespace tte
