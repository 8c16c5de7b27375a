#pragma once
// The network model's own event calendar. Every timed wake-up of the network (a link's next
// arrival, a port's wake-up, a device's next local-time action, a switch's latency pipeline)
// is an entry here, and the SystemC kernel sees one event only: the calendar's head.
//
// Why: the kernel keeps timed notifications in a heap of pointers to separately allocated
// notification objects, and triggering one touches the event and its process. With the
// thousands of links and ports of a large network pending at once, that was 40 % of a
// 128-end-system run (sc_ppq heapify, sc_notify_time_compare, sc_event::trigger) and more at
// 1024. Here the entries are small keys in a few flat arrays (see the notes on layout below).
//
// Order: entries due at the same instant run in the order they were (re)scheduled, a total
// order (time, then sequence number) independent of where the entries are kept. An entry scheduled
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
    bool pending(std::uint32_t id) const { return pos_[id] != npos; }
    // True while a callback of this calendar runs.
    bool in_callback() const { return running_; }
    ps_t due(std::uint32_t id) const { return pending(id) ? nodes_[id].at : -1; }

    // Where the pending entries are (for the tests: see the private part's notes on layout).
    struct occupancy {
        std::size_t near = 0, wheel = 0, far = 0;
        bool no_wheel = false;        // every entry in one unsorted array (few pending)
        unsigned bucket_shift = 0;    // buckets of 2^bucket_shift ps
    };
    occupancy where() const { return {few_.size() + near_.size() - near_head_, wheel_count_, far_.size(), no_wheel_, shift_}; }

    // Callbacks run since the start (model events, for the cost accounting).
    std::uint64_t fired() const { return fired_; }
    // Callbacks served ahead of the kernel.
    std::uint64_t served_ahead() const { return served_ahead_; }

  private:
    SC_HAS_PROCESS(calendar);
    explicit calendar(sc_core::sc_module_name name);
    // 16 bytes, four to a cache line. The sequence number wraps; it only orders entries due at
    // the same instant, compared modulo 2^32.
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
    // Where the pending entries are: three places, by instant.
    //  - the current bucket (near_): every entry due before near_end_, sorted, fired from the
    //    front; a handful of entries, so an entry that joins it is placed by a short search
    //    from the end.
    //  - the wheel: wheel_buckets buckets of 2^shift_ ps, covering [near_end_, horizon()).
    //    An entry joins its bucket's list at the head, at no search; when the bucket's turn
    //    comes, the list is sorted into near_ (turned round first: in scheduling order, the
    //    many entries that share an instant are in order already).
    //  - the far heap (far_): entries due at or after horizon(), moved into the wheel as the
    //    horizon passes them.
    // Which entry runs next is always the earliest key (time, then scheduling order), never
    // a matter of the layout. adapt_width() reconsiders the layout now and then: buckets about
    // as wide as the mean time between two events, or, with few entries pending (a small
    // network: star.yaml has five or six), no wheel at all: every entry in few_, unsorted,
    // the earliest found by a scan when it leaves (an insertion is an append; a sorted array's
    // search for the place mispredicted its exit at most insertions).
    // Why not one heap of all entries (as before): most entries are due late (a link's next
    // arrival, a port's next wake-up, a device's next send) and sank through every level of
    // it, and the head's removal went down every level again: at 128 end systems about 400
    // instructions per event, a third of the run.
    static constexpr std::uint32_t wheel_buckets = 16384;
    static constexpr std::uint32_t wheel_mask = wheel_buckets - 1;
    // pos_ of an entry: near_tag, wheel_tag, far_tag | its index in the far heap, or npos.
    static constexpr std::uint32_t near_tag = 0x80000001u;
    static constexpr std::uint32_t wheel_tag = 0x80000000u;
    static constexpr std::uint32_t far_tag = 0x40000000u;
    // Per timer: its due instant and order while pending, and the next entry of its bucket.
    struct node {
        ps_t at = 0;
        std::uint32_t seq = 0;
        std::uint32_t next = npos;
    };
    // The far heap: 4-ary, with pos_ following every move.
    static constexpr std::size_t arity = 4;
    // From this many pending entries on, fire_head() prefetches the next owner's fields
    // (about the size at which a network's state outgrows the processor's caches).
    static constexpr std::size_t prefetch_min_entries = 256;
    // Lines of the hot range prefetched (a device's range, the longest, has 7).
    static constexpr std::uintptr_t prefetched_lines = 7;
    // The layout is reconsidered after the first first_adapt events, then every adapt_every.
    static constexpr std::uint64_t first_adapt = 1024;
    static constexpr std::uint64_t adapt_every = 65536;
    // Below this many pending entries there is no wheel (see adapt_width()).
    static constexpr std::size_t few_entries = 8;
    void far_sift_up(std::size_t i, key k);
    void far_sift_down(std::size_t i, key k);
    void far_remove_at(std::size_t i);
    ps_t horizon() const {
        return bucket_start_ + (static_cast<ps_t>(wheel_buckets) << shift_);
    }
    void insert(key k);                     // into near_, the wheel or the far heap
    void near_insert(key k);
    static void insert_sorted(key* h, std::size_t first, std::size_t i, key k);
    void link(key k);                       // into its wheel bucket
    void remove(std::uint32_t id);          // a pending entry, wherever it is
    void start_bucket_at(ps_t at);          // the bucket holding `at` becomes the current one
    void pull_far();                        // far entries the horizon has passed: into the wheel
    // Make near_ hold the calendar's head; false: nothing is pending.
    bool settle() { return no_wheel_ ? !few_.empty() : near_head_ < near_.size() || refill(); }
    bool refill();
    void adapt_width(ps_t now);
    void rebuild(bool no_wheel, unsigned shift);
    std::size_t pending_count() const { return few_.size() + near_.size() - near_head_ + wheel_count_ + far_.size(); }
    const key& head() const { return no_wheel_ ? few_[earliest_] : near_[near_head_]; }
    void take_few(std::size_t i);           // entry i out of few_, the earliest found again
    // Arm the kernel event for the head unless a callback runs (run() arms it when done) or
    // it is armed for an earlier instant already.
    void arm() {
        if (!running_ && settle() && head().at < armed_at_) arm_kernel();
    }
    void arm_kernel();
    void run();
    void fire_head();

    std::vector<key> near_;              // the current bucket, sorted; fired up to near_head_
    std::size_t near_head_ = 0;
    std::vector<key> few_;               // without a wheel: every entry, unsorted
    std::size_t earliest_ = 0;           // the earliest of few_
    std::vector<key> far_;               // the far heap
    std::vector<std::uint32_t> pos_;     // per timer: where its entry is (see near_tag), or npos
    std::vector<node> nodes_;            // per timer
    std::vector<std::uint32_t> heads_ = std::vector<std::uint32_t>(wheel_buckets, npos);   // per bucket
    std::uint64_t occupied_[wheel_buckets / 64] = {};   // a bit per non-empty bucket
    std::size_t wheel_count_ = 0;
    static constexpr unsigned first_shift = 20;   // about 1 us, until the first adapt_width()
    unsigned shift_ = first_shift;       // bucket width 2^shift_ ps
    bool no_wheel_ = false;              // every entry in few_ (then near_, wheel and far heap are empty)
    std::uint64_t adapt_at_ = first_adapt;   // fired_ at the next adapt_width()
    std::uint64_t adapted_fired_ = 0;
    std::uint32_t bucket_ = 0;           // the current bucket
    ps_t bucket_start_ = 0;              // its first instant
    ps_t near_end_ = ps_t{1} << first_shift;   // and the first after it
    ps_t adapted_at_ = 0;                // the instant of the last adapt_width()
    std::vector<key> spill_;             // rebuild()'s scratch
    std::vector<target> targets_;        // per timer
    std::vector<callback> callbacks_;    // the distinct callbacks of all timers
    std::uint32_t seq_ = 0;
    static constexpr ps_t never = std::numeric_limits<ps_t>::max();
    ps_t armed_at_ = never;              // the kernel event's pending time
    bool running_ = false;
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
