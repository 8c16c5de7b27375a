#include "ttethernet/core/calendar.h"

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

std::uint32_t calendar::add_timer(void* owner, callback fn, const void* hot) {
    targets_.push_back({fn, owner, hot});
    pos_.push_back(npos);
    return static_cast<std::uint32_t>(targets_.size() - 1);
}

void calendar::sift_up(std::size_t i) {
    const key k = heap_[i];
    while (i > 0) {
        const std::size_t parent = (i - 1) / arity;
        if (!before(k, heap_[parent])) break;
        place(i, heap_[parent]);
        i = parent;
    }
    place(i, k);
}

std::size_t calendar::earliest_child(std::size_t i) const {
    const std::size_t n = heap_.size();
    const std::size_t first = arity * i + 1;
    if (first >= n) return npos;
    const key* h = heap_.data();
    if (first + arity <= n) {
        // Four children (every node but the last parent): a tournament, the winners picked
        // by index arithmetic (was a loop with a branch per child). Keys never tie (each has
        // its own sequence number), so any order of comparison finds the same child.
        static_assert(arity == 4);
        const std::size_t a = first + before(h[first + 1], h[first]);
        const std::size_t b = first + 2 + before(h[first + 3], h[first + 2]);
        return before(h[b], h[a]) ? b : a;
    }
    std::size_t child = first;
    for (std::size_t c = first + 1; c < n; ++c)
        if (before(h[c], h[child])) child = c;
    return child;
}

void calendar::sift_down(std::size_t i) {
    const key k = heap_[i];
    for (;;) {
        const std::size_t child = earliest_child(i);
        if (child == npos || !before(heap_[child], k)) break;
        place(i, heap_[child]);
        i = child;
    }
    place(i, k);
}

void calendar::remove_at(std::size_t i) {
    pos_[heap_[i].id] = npos;
    const key last = heap_.back();
    heap_.pop_back();
    if (i == heap_.size()) return;
    if (i == 0) {
        // The head (most removals): the last entry, due late, would sink to the bottom
        // comparing at every level. Move the hole down along the earliest children instead
        // (no comparison with it), then let it rise from there, usually not at all (Floyd).
        std::size_t hole = 0;
        for (std::size_t child = earliest_child(hole); child != npos; child = earliest_child(hole)) {
            place(hole, heap_[child]);
            hole = child;
        }
        place(hole, last);
        sift_up(hole);
        return;
    }
    place(i, last);
    restore(i);
}

void calendar::restore(std::size_t i) {
    if (i > 0 && before(heap_[i], heap_[(i - 1) / arity]))
        sift_up(i);
    else
        sift_down(i);
}

void calendar::move_to(std::size_t i, ps_t at) {
    heap_[i].at = at;
    heap_[i].seq = seq_++;
    restore(i);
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
    } else {
        heap_.push_back({at, seq_++, id});
        pos_[id] = static_cast<std::uint32_t>(heap_.size() - 1);
        sift_up(heap_.size() - 1);
    }
    arm();
}

void calendar::reschedule(std::uint32_t id, ps_t at) {
    if (id != firing_ && pos_[id] != npos) {
        move_to(pos_[id], at < now_ps() ? now_ps() : at);
        arm();
        return;
    }
    notify_at(id, at);
}

void calendar::cancel(std::uint32_t id) {
    if (id == firing_) firing_ = npos;
    if (pos_[id] != npos) remove_at(pos_[id]);
    // The kernel event may stay armed for the cancelled instant: run() then finds nothing
    // due and arms the next one.
}

void calendar::arm() {
    if (running_ || heap_.empty()) return;
    const ps_t head = heap_.front().at;
    if (head >= armed_at_) return;
    armed_at_ = head;
    wake_.notify(to_sc(head - kernel_now_ps()));
}

void calendar::fire_head() {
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
        if (const auto* hot = static_cast<const char*>(targets_[heap_[next].id].hot)) {
            __builtin_prefetch(hot);
            __builtin_prefetch(hot + 64);
        }
    }
    t.fn(t.owner);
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
