#pragma once
// The network model's own event calendar. Every timed wake-up of the network (a link's next
// arrival, a port's wake-up, a device's next local-time action, a switch's latency pipeline)
// is an entry here, and the SystemC kernel sees one event only: the calendar's head.
//
// Why: the kernel keeps timed notifications in a heap of pointers to separately allocated
// notification objects, and triggering one touches the event and its process. With the
// thousands of links and ports of a large network pending at once, that was 40 % of a
// 128-end-system run (sc_ppq heapify, sc_notify_time_compare, sc_event::trigger) and more at
// 1024. Here the heap is one contiguous array of small keys.
//
// Order: entries due at the same instant run in the order they were (re)scheduled, a total
// order (time, then sequence number) independent of the heap's layout. An entry scheduled
// for the current instant from inside a callback runs in the same activation, after every
// entry already due — where a SystemC delta notification would run, after the current delta.
//
// Running ahead: most network work (frames on links, switch pipelines, PCF handling in
// devices without a processing element) is seen by no SystemC process. When the kernel has
// nothing else to do before instant H, the calendar serves such entries up to (not
// including) H in the same activation, with now_ps() giving each entry's instant, instead
// of returning to the kernel for every instant. It stops at the first entry marked
// `external` (its callback may touch a SystemC process: a device telling the processing
// element that follows its clock of a change) and at the limit set by run_ahead_until()
// (the end of the current sc_start; no limit set: no running ahead). Since nothing observable happens between two
// kernel activities, the order of every callback, and so every output, is the same as
// without running ahead; only the kernel's delta-cycle count drops.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "ttethernet/core/time.h"

namespace tte {

class calendar : public sc_core::sc_module {
  public:
    using callback = void (*)(void* owner);
    static constexpr std::uint32_t npos = std::numeric_limits<std::uint32_t>::max();

    // The calendar of the current simulation context, created on first use (elaboration).
    static calendar& current();

    // The calendar if one was created, else nullptr.
    static calendar* find();

    // `hot`: where the callback starts reading its owner (its per-event fields), for the
    // prefetch described at fire_head(); nullptr: none (also when it lies outside the
    // owner's first 64 KiB).
    // `hot_bytes`: how many bytes from `hot` on (the first `prefetched_lines` lines they
    // touch are prefetched).
    static constexpr std::uint32_t default_hot_bytes = 128;   // two lines
    std::uint32_t add_timer(void* owner, callback fn, const void* hot = nullptr,
                            std::uint32_t hot_bytes = default_hot_bytes);
    // `external`: the callback may touch a SystemC process, so it runs at the kernel's time.
    void set_external(std::uint32_t id, bool external) { targets_[id].external = external; }
    // Allow running ahead up to `limit` (sim time, exclusive), e.g. the end of the next
    // sc_start; -1: never run ahead.
    void run_ahead_until(ps_t limit) { ahead_limit_ = limit; }
    // Wake `id` at `at` (sim time, clamped to now) unless it is due earlier already.
    void notify_at(std::uint32_t id, ps_t at);
    // Wake `id` at `at`, replacing a pending wake-up.
    void reschedule(std::uint32_t id, ps_t at);
    void cancel(std::uint32_t id);
    bool pending(std::uint32_t id) const { return pos_[id] != npos && id != firing_; }
    // True while a callback of this calendar runs.
    bool in_callback() const { return running_; }
    ps_t due(std::uint32_t id) const { return pending(id) ? heap_[pos_[id]].at : -1; }

    // Callbacks run since the start (model events, for the cost accounting).
    std::uint64_t fired() const { return fired_; }
    // Callbacks served ahead of the kernel.
    std::uint64_t served_ahead() const { return served_ahead_; }

  private:
    SC_HAS_PROCESS(calendar);
    explicit calendar(sc_core::sc_module_name name);
    // 16 bytes, so that the eight children of a node fill two cache lines. The sequence number
    // wraps; it only orders entries due at the same instant, compared modulo 2^32.
    struct key {
        ps_t at = 0;
        std::uint32_t seq = 0;
        std::uint32_t id = 0;
    };
    // 16 bytes, four per cache line: every event reads its timer's entry, and a large
    // network's thousands of them do not stay in the cache (they were 32 bytes). The
    // callback is an index into callbacks_ (a handful of distinct functions), the hot range
    // an offset into the owner.
    struct target {
        void* owner = nullptr;
        std::uint16_t fn = 0;           // callbacks_[fn]
        std::uint16_t hot_offset = 0;   // the hot range starts at owner + hot_offset
        std::uint16_t hot_bytes = 0;    // 0: none
        bool external = false;
    };
    static bool before(const key& a, const key& b) {
        return a.at != b.at ? a.at < b.at : static_cast<std::int32_t>(a.seq - b.seq) < 0;
    }
    // An 8-ary heap: a third of the depth of a binary one. A level's eight children are
    // compared as a tournament of independent pairs, so a level costs little more time than
    // a 4-ary heap's, and scale_16's 50-entry heap is two levels deep instead of three.
    static constexpr std::size_t arity = 8;
    // From this many pending entries on, fire_head() prefetches the next owner's fields
    // (about the size at which a network's state outgrows the processor's caches).
    static constexpr std::size_t prefetch_min_entries = 256;
    // Lines of the hot range prefetched (a device's range, the longest, has 7).
    static constexpr std::uintptr_t prefetched_lines = 7;
    std::size_t earliest_child(std::size_t i) const;   // npos for a leaf
    // Put key k in slot i, or further up towards the root (sift_up) or down towards the
    // leaves (sift_down), moving the entries in its way; pos_ follows every move.
    void sift_up(std::size_t i, key k);
    void sift_down(std::size_t i, key k);
    void remove_at(std::size_t i);
    void restore(std::size_t i, key k);     // k replaces entry i: sift it up or down
    void move_to(std::size_t i, ps_t at);   // a new instant (and order) for entry i
    // Arm the kernel event for the head unless a callback runs (run() arms it when done) or
    // it is armed for an earlier instant already.
    void arm() {
        if (!running_ && !heap_.empty() && heap_.front().at < armed_at_) arm_kernel();
    }
    void arm_kernel();
    void run();
    void fire_head();

    std::vector<key> heap_;
    std::vector<std::uint32_t> pos_;     // per timer: its index in heap_, or npos
    std::vector<target> targets_;        // per timer
    std::vector<callback> callbacks_;    // the distinct callbacks of all timers
    std::uint32_t seq_ = 0;
    static constexpr ps_t never = std::numeric_limits<ps_t>::max();
    ps_t armed_at_ = never;              // the kernel event's pending time
    bool running_ = false;
    std::uint32_t firing_ = npos;        // the timer whose callback runs, its entry still in the heap
    ps_t ahead_limit_ = -1;
    sc_core::sc_event wake_;
    std::uint64_t fired_ = 0;
    std::uint64_t served_ahead_ = 0;
};

// The bytes from `first` to the end of `last` (two members of one object): a timer's hot range.
// At most 1 KiB; 0 (nothing) if `last` comes before `first`, e.g. after the
// members were reordered.
template <class A, class B>
std::uint32_t hot_range(const A* first, const B* last) {
    const std::ptrdiff_t bytes = reinterpret_cast<const char*>(last + 1) - reinterpret_cast<const char*>(first);
    return bytes <= 0 ? 0u : static_cast<std::uint32_t>(bytes < 1024 ? bytes : 1024);
}

// A component's handle on one calendar entry, with sc_event-like calls.
class timer {
  public:
    // `hot` (optional): the owner's fields its callback reads first (calendar::add_timer).
    timer(void* owner, calendar::callback fn, const void* hot = nullptr,
          std::uint32_t hot_bytes = calendar::default_hot_bytes)
        : cal_(&calendar::current()), id_(cal_->add_timer(owner, fn, hot, hot_bytes)) {}
    // The callback may touch a SystemC process: never run it ahead of the kernel.
    void set_external(bool e) { cal_->set_external(id_, e); }
    timer(const timer&) = delete;
    timer& operator=(const timer&) = delete;
    // Due at `at` unless due earlier already (sc_event::notify semantics).
    void notify_at(ps_t at) { cal_->notify_at(id_, at); }
    // Due at `at`, whatever was pending.
    void reschedule(ps_t at) { cal_->reschedule(id_, at); }
    void cancel() { cal_->cancel(id_); }
    bool pending() const { return cal_->pending(id_); }
    ps_t due() const { return cal_->due(id_); }
    // True while any callback of the calendar runs (this one's or another's).
    bool in_callback() const { return cal_->in_callback(); }

  private:
    calendar* cal_;
    std::uint32_t id_;
};

} // namespace tte
