#include "ttethernet/core/calendar.h"

#include <algorithm>
#include <cassert>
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
    return static_cast<std::uint32_t>(targets_.size() - 1);
}

// The heap's primitives work on raw pointers with the key to place in registers, and take it
// as an argument instead of reading it back from its slot: in the small heaps of most
// networks (5 to 50 entries) the fixed cost of each call, not the depth, was most of an
// event's calendar work (about 245 instructions per event in star.yaml with 5.5 entries).
namespace {
// The earliest of the children of node i among n entries (first = 8i + 1 < n).
template <class Key, class Before>
[[gnu::always_inline]] inline std::size_t earliest_of_children(const Key* h, std::size_t first, std::size_t n,
                                                               Before before) {
    if (first + 8 <= n) {
        // Eight children (every node but the last parent): a tournament, the winners picked
        // by index arithmetic (was a loop with a branch per child). Keys never tie (each has
        // its own sequence number), so any order of comparison finds the same child.
        const std::size_t a = first + before(h[first + 1], h[first]);
        const std::size_t b = first + 2 + before(h[first + 3], h[first + 2]);
        const std::size_t c = first + 4 + before(h[first + 5], h[first + 4]);
        const std::size_t d = first + 6 + before(h[first + 7], h[first + 6]);
        const std::size_t ab = before(h[b], h[a]) ? b : a;
        const std::size_t cd = before(h[d], h[c]) ? d : c;
        return before(h[cd], h[ab]) ? cd : ab;
    }
    std::size_t child = first;
    for (std::size_t c = first + 1; c < n; ++c)
        if (before(h[c], h[child])) child = c;
    return child;
}

// Entry k into slot i; its timer's position follows.
template <class Key>
[[gnu::always_inline]] inline void place(Key* h, std::uint32_t* pos, std::size_t i, const Key& k) {
    h[i] = k;
    pos[k.id] = static_cast<std::uint32_t>(i);
}
} // namespace

std::size_t calendar::earliest_child(std::size_t i) const {
    static_assert(arity == 8);
    const std::size_t first = arity * i + 1;
    if (first >= heap_.size()) return npos;
    return earliest_of_children(heap_.data(), first, heap_.size(), before);
}

void calendar::sift_up(std::size_t i, key k) {
    key* h = heap_.data();
    std::uint32_t* pos = pos_.data();
    while (i > 0) {
        const std::size_t parent = (i - 1) / arity;
        if (!before(k, h[parent])) break;
        place(h, pos, i, h[parent]);
        i = parent;
    }
    place(h, pos, i, k);
}

void calendar::sift_down(std::size_t i, key k) {
    key* h = heap_.data();
    std::uint32_t* pos = pos_.data();
    const std::size_t n = heap_.size();
    for (std::size_t first = arity * i + 1; first < n; first = arity * i + 1) {
        const std::size_t child = earliest_of_children(h, first, n, before);
        if (!before(h[child], k)) break;
        place(h, pos, i, h[child]);
        i = child;
    }
    place(h, pos, i, k);
}

[[gnu::always_inline]] inline void calendar::restore(std::size_t i, key k) {
    if (i > 0 && before(k, heap_[(i - 1) / arity]))
        sift_up(i, k);
    else
        sift_down(i, k);
}

[[gnu::always_inline]] inline void calendar::move_to(std::size_t i, ps_t at) {
    restore(i, key{at, seq_++, heap_[i].id});
}

void calendar::remove_at(std::size_t i) {
    pos_[heap_[i].id] = npos;
    const key last = heap_.back();
    heap_.pop_back();
    const std::size_t n = heap_.size();
    if (i == n) return;
    if (i == 0) {
        // The head (most removals): the last entry, due late, would sink to the bottom
        // comparing at every level. Move the hole down along the earliest children instead
        // (no comparison with it), then let it rise from there, usually not at all (Floyd).
        key* h = heap_.data();
        std::uint32_t* pos = pos_.data();
        std::size_t hole = 0;
        for (std::size_t first = 1; first < n; first = arity * hole + 1) {
            const std::size_t child = earliest_of_children(h, first, n, before);
            place(h, pos, hole, h[child]);
            hole = child;
        }
        sift_up(hole, last);
        return;
    }
    restore(i, last);
}

void calendar::notify_at(std::uint32_t id, ps_t at) {
    const ps_t now = now_ps();
    if (at < now) at = now;
    const std::uint32_t p = pos_[id];
    if (id == firing_) {
        // Re-armed by its own callback: its fired entry, still in the heap, takes the new
        // instant (one sift instead of a removal and an insertion).
        firing_ = npos;
        move_to(p, at);
    } else if (p != npos) {
        if (heap_[p].at <= at) return;   // due earlier already
        move_to(p, at);
    } else if (firing_ != npos) {
        // A callback that schedules another timer instead of its own: the new entry takes the
        // place of the fired one, still at the root and due to go when the callback returns
        // (one sift down instead of an insertion now and a removal then). Which entry is
        // earliest never depends on the heap's shape, so the order of callbacks is the same.
        assert(pos_[firing_] == 0);
        pos_[firing_] = npos;
        firing_ = npos;
        sift_down(0, key{at, seq_++, id});
    } else {
        heap_.emplace_back();
        sift_up(heap_.size() - 1, key{at, seq_++, id});
    }
    arm();
}

void calendar::reschedule(std::uint32_t id, ps_t at) {
    const std::uint32_t p = pos_[id];
    if (p == npos) return notify_at(id, at);
    const ps_t now = now_ps();
    if (firing_ == id) firing_ = npos;   // re-armed by its own callback (notify_at says why)
    move_to(p, at < now ? now : at);
    arm();
}

void calendar::cancel(std::uint32_t id) {
    if (id == firing_) firing_ = npos;
    if (pos_[id] != npos) remove_at(pos_[id]);
    // The kernel event may stay armed for the cancelled instant: run() then finds nothing
    // due and arms the next one.
}

void calendar::arm_kernel() {
    const ps_t head = heap_.front().at;
    armed_at_ = head;
    wake_.notify(to_sc(head - kernel_now_ps()));
}

[[gnu::always_inline]] inline void calendar::fire_head() {
    // The entry stays in the heap while its callback runs (it cannot move: every entry made
    // meanwhile is due later); most callbacks re-arm their own timer, which then reuses it.
    const std::uint32_t id = heap_.front().id;
    firing_ = id;
    ++fired_;
    const target t = targets_[id];   // a copy: the callback may add timers
    // The entry due next is most likely the earliest child of this one (unless the callback
    // schedules an earlier one): start loading its owner's fields now, so that in a large
    // network their cache misses overlap this callback's work instead of following it. A
    // small network stays in the cache: there it would cost instructions only.
    if (heap_.size() >= prefetch_min_entries) {
        const std::size_t next = earliest_child(0);
        const target& n = targets_[heap_[next].id];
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
    if (firing_ == id) {   // not re-armed or cancelled
        firing_ = npos;
        remove_at(pos_[id]);
    }
}

void calendar::run() {
    armed_at_ = never;
    running_ = true;
    const ps_t now = kernel_now_ps();
    while (!heap_.empty() && heap_.front().at <= now) fire_head();
    // Ahead: only while no other process is runnable now (it could touch the network at
    // this instant), and only before the kernel's next activity and the end of the run.
    if (ahead_limit_ > now && !heap_.empty() && !targets_[heap_.front().id].external) {
        // Zero when some process is runnable or notified at this instant (then the horizon
        // is now and nothing runs ahead); the kernel answers its maximum time when nothing
        // is pending at all: compare unsigned.
        const std::uint64_t to_next = sc_core::sc_time_to_pending_activity().value();
        const auto room = static_cast<std::uint64_t>(ahead_limit_ - now);
        const ps_t horizon = to_next < room ? now + static_cast<ps_t>(to_next) : ahead_limit_;
        while (!heap_.empty() && heap_.front().at < horizon && !targets_[heap_.front().id].external) {
            detail::network_now = heap_.front().at;
            ++served_ahead_;
            fire_head();
        }
        detail::network_now = -1;
    }
    running_ = false;
    arm();
}

} // namespace tte
