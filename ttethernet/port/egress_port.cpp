#include "ttethernet/port/egress_port.h"

#include <algorithm>

#include "ttethernet/core/partition_point.h"
#include "ttethernet/sync/permanence.h"

namespace tte {

namespace {
// How long a frame occupies the transmitter: the frame, then the inter-frame gap.
// TTESIM_MUTANT_NO_IFG is defined only for the test-only target ttesim-mutant-no-ifg
// (tests/e2e/validate_test.cpp): a port that forgets the gap, to show that the validation
// suites catch a broken timing rule. Compile time only: a normal build has no hook.
constexpr bool mutant_no_ifg =
#ifdef TTESIM_MUTANT_NO_IFG
    true;
#else
    false;
#endif
} // namespace

const char* to_string(integration_policy p) {
    switch (p) {
    case integration_policy::timely_block: return "timely_block";
    case integration_policy::shuffling: return "shuffling";
    case integration_policy::preemption: return "preemption";
    }
    return "?";
}

egress_port::egress_port(sc_core::sc_module_name name, const port_params& p, port_id id, frame_receiver& owner,
                         const local_clock& clock, bool source_port)
    : sc_core::sc_module(name), tx("tx"), rx("rx"), source_port_(source_port), policy_(p.policy),
      blocks_for_tt_(p.policy == integration_policy::timely_block && !p.tt_slots.empty()),
      wake_(this, [](void* self) { static_cast<egress_port*>(self)->service(); }, &busy_until_,
            hot_range(&busy_until_, &transmissions_)),
      margin_(p.timely_block_margin), pcf_capacity_(p.pcf_capacity), be_capacity_(p.be_capacity), clock_(clock),
      timing_(p.rate_bps), owner_(owner), id_(id), params_(p) {
    tx.bind(static_cast<eth_sender_if&>(*this));
    rx.bind(static_cast<eth_receiver_if&>(*this));
}

ps_t egress_port::transmitter_busy(std::uint32_t frame_bytes) const {
    return mutant_no_ifg ? timing_.wire(frame_bytes) : timing_.slot(frame_bytes);
}

void egress_port::send_tt(frame_ref f) {
    if (down_) return;
    tt_q_.push_back(std::move(f));
    try_start();
}

bool egress_port::enqueue_pcf(frame_ref f) {
    if (down_) return true;   // taken and gone: the device reports nothing while it is down
    if (pcf_q_.size() >= pcf_capacity_) return false;
    pcf_q_.push_back(std::move(f));
    try_start();
    return true;
}

int egress_port::add_rc_queue(ps_t bag, std::uint8_t priority, std::uint32_t capacity) {
    rc_queue q;
    q.bag = bag;
    q.priority = priority;
    q.capacity = capacity;
    rc_.push_back(std::move(q));
    while (rc_waiting_.size() < (rc_.size() + 63) / 64) rc_waiting_.emplace_back();
    return static_cast<int>(rc_.size() - 1);
}

void egress_port::rc_push(std::size_t queue, rc_entry e, bool front) {
    rc_queue& q = rc_[queue];
    if (q.fifo.empty()) {
        rc_waiting_[queue / 64] |= std::uint64_t{1} << (queue % 64);
        ++rc_waiting_count_;
    }
    if (front) q.fifo.push_front(std::move(e));
    else q.fifo.push_back(std::move(e));
}

egress_port::rc_entry egress_port::rc_pop(std::size_t queue) {
    rc_queue& q = rc_[queue];
    auto e = q.fifo.pop_front();
    if (q.fifo.empty()) {
        rc_waiting_[queue / 64] &= ~(std::uint64_t{1} << (queue % 64));
        --rc_waiting_count_;
    }
    return e;
}

bool egress_port::enqueue_rc(int queue, frame_ref f) {
    if (down_) return true;
    rc_queue& q = rc_[static_cast<std::size_t>(queue)];
    if (q.fifo.size() >= q.capacity) return false;
    rc_push(static_cast<std::size_t>(queue), {arrivals_++, std::move(f)}, false);
    try_start();
    return true;
}

bool egress_port::enqueue_be(frame_ref f) {
    if (down_) return true;
    if (be_q_.size() >= be_capacity_) return false;
    be_q_.push_back(std::move(f));
    try_start();
    return true;
}

bool egress_port::has_pending() const {
    // One test of all four (each alone was a branch, taken or not from frame to frame).
    return (tt_q_.size() | pcf_q_.size() | be_q_.size() | rc_waiting_count_) != 0;
}

void egress_port::arm(ps_t at) { wake_.notify_at(at); }   // an earlier pending wake-up stays

void egress_port::service() {
    ++activations_;
    try_start();
}

std::size_t first_unended_reservation(const std::vector<tt_reservation>& slots, ps_t phase) {
    // The reservations do not overlap, so the ended ones are a prefix.
    return partition_point_without_branches(slots.data(), slots.size(),
                                            [phase](const tt_reservation& r) { return r.start + r.length <= phase; });
}

ps_t egress_port::free_until(ps_t now, ps_t& resume) {
    resume = never;
    if (!blocks_for_tt_) return never;
    // The first reservation that has not ended stays the same until it ends (the clock being
    // monotone): reuse it. Inside it (local time >= its start, i.e. now >= its sim start)
    // there is no room at all.
    if (next_tt_.clock_version == clock_.version() && now < next_tt_.end) {
        resume = next_tt_.end;
        return now >= next_tt_.start ? now : next_tt_.start;
    }
    const ps_t cycle = params_.cluster_cycle;
    const ps_t local = clock_.local_at(now);
    const ps_t cycle_start = local - local % cycle;
    const ps_t phase = local - cycle_start;
    const auto& slots = params_.tt_slots;
    const std::size_t next = first_unended_reservation(slots, phase);
    ps_t next_start;
    ps_t next_end;
    if (next == slots.size()) {   // all ended: the first of the next cycle
        next_start = cycle_start + cycle + slots.front().start;
        next_end = next_start + slots.front().length;
    } else {
        next_start = cycle_start + slots[next].start;
        next_end = next_start + slots[next].length;
    }
    next_tt_.clock_version = clock_.version();
    next_tt_.start = clock_.sim_at(next_start);
    next_tt_.end = clock_.sim_at(next_end);
    resume = next_tt_.end;
    if (next_start <= local) return now;   // inside a reservation: no room at all
    return next_tt_.start;
}

void egress_port::try_start() {
    const ps_t now = now_ps();
    if (now < busy_until_) {
        if (policy_ == integration_policy::preemption && !tt_q_.empty() && current_ &&
            current_from_ != source::tt && now < current_last_bit_)
            preempt(now);   // a lower-class frame on the wire
        arm(next_look());
        return;
    }
    current_.reset();
    if (!tt_q_.empty()) {
        start(tt_q_.pop_front(), source::tt, -1);
        return;
    }

    ps_t resume = never;
    const ps_t gap_end = free_until(now, resume);
    const ps_t margin = margin_;
    auto fits = [&](const frame_ref& f) {
        return gap_end == never || now + transmitter_busy(f->size) + margin <= gap_end;
    };
    ps_t wake = never;
    bool blocked = false;

    if (!pcf_q_.empty()) {
        if (fits(pcf_q_.front())) {
            start(pcf_q_.pop_front(), source::pcf, -1);
            return;
        }
        blocked = true;
    }
    // RC: the eligible queue head with the best (priority, arrival order) that fits.
    int best = -1;
    for (std::size_t w = 0; rc_waiting_count_ > 0 && w < rc_waiting_.size(); ++w) {
        for (std::uint64_t bits = rc_waiting_[w]; bits != 0; bits &= bits - 1) {
            const std::size_t i = w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits));
            const rc_queue& q = rc_[i];
            const ps_t eligible = q.last_start == -never ? -never : q.last_start + q.bag;
            if (eligible > now) {
                wake = std::min(wake, eligible);
                continue;
            }
            if (!fits(q.fifo.front().second)) {
                blocked = true;
                continue;
            }
            if (best < 0) {
                best = static_cast<int>(i);
                continue;
            }
            const rc_queue& b = rc_[static_cast<std::size_t>(best)];
            if (q.priority < b.priority || (q.priority == b.priority && q.fifo.front().first < b.fifo.front().first))
                best = static_cast<int>(i);
        }
    }
    if (best >= 0) {
        start(rc_pop(static_cast<std::size_t>(best)).second, source::rc, best);
        return;
    }
    if (!be_q_.empty()) {
        if (fits(be_q_.front())) {
            start(be_q_.pop_front(), source::be, -1);
            return;
        }
        blocked = true;
    }
    if (blocked) wake = std::min(wake, resume);
    if (wake != never) arm(wake);
}

template <typename Q>
void egress_port::drop_all(Q& q) {
    while (!q.empty()) {
        frame_ref f = q.pop_front();
        if (observer_) observer_->on_drop(id_, *f, drop_reason::device_down, now_ps());
    }
}

void egress_port::shutdown() {
    down_ = true;
    drop_all(tt_q_);
    drop_all(pcf_q_);
    drop_all(be_q_);
    for (std::size_t i = 0; i < rc_.size(); ++i)
        while (!rc_[i].fifo.empty()) {
            auto e = rc_pop(i);
            if (observer_) observer_->on_drop(id_, *e.second, drop_reason::device_down, now_ps());
        }
}

void egress_port::stamp_transparent_clock(frame& f, ps_t now) const {
    const ps_t residence = clock_.local_at(now) - f.residence_start;
    const ps_t link = timing_.wire(f.size) + params_.link_delay;
    f.pcf.transparent_clock = tc_add_ps(f.pcf.transparent_clock, residence + link);
}

void egress_port::start(frame_ref f, source from, int rc_index) {
    const ps_t now = now_ps();
    ++transmissions_;
    if (source_port_) f->source_tx = now;
    if (f->cls == traffic_class::pcf) {
        current_tc_before_ = f->pcf.transparent_clock;
        stamp_transparent_clock(*f, now);
    }
    const ps_t wire = timing_.wire(f->size);
    current_from_ = from;
    current_rc_ = rc_index;
    current_first_ = now;
    current_last_bit_ = now + wire;
    busy_until_ = now + transmitter_busy(f->size);
    if (from == source::rc) {
        rc_queue& q = rc_[static_cast<std::size_t>(rc_index)];
        q.last_start_before = q.last_start;
        q.last_start = now;
    }
    eth_transaction txn{eth_command::start, f, now};
    transport(tx_direct_, tx, txn);
    if (observer_) observer_->on_transmit(id_, *f, now, now + wire);
    // Only a port that may preempt needs the frame on the wire again (to abort and queue it).
    // Elsewhere the link's reference keeps it while it travels, and this one is dropped now,
    // while the frame's line is in the cache: dropped at the next start, the decrement
    // found the line cold and its outcome (the last reference or not) was mispredicted.
    if (policy_ == integration_policy::preemption) current_ = std::move(f);
    if (has_pending()) {
        // At the end of the transmission an earlier wake-up stays (arm): replacing it would
        // give this port's wake-up a new place among those due at the same instant (two
        // ports of star.yaml's switch1 then swapped two captured starts at one instant).
        const ps_t look = next_look();
        if (look == busy_until_) arm(look);
        else wake_.reschedule(look);
    }
}

ps_t egress_port::next_look() const {
    // (Nothing queued at all, e.g. after a shutdown: the end, as before this rule.)
    if (rc_waiting_count_ == 0 || !tt_q_.empty() || !pcf_q_.empty() || !be_q_.empty()) return busy_until_;
    ps_t first = never;
    for (std::size_t w = 0; w < rc_waiting_.size(); ++w) {
        for (std::uint64_t bits = rc_waiting_[w]; bits != 0; bits &= bits - 1) {
            const rc_queue& q = rc_[w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))];
            if (q.last_start == -never) return busy_until_;
            const ps_t eligible = q.last_start + q.bag;
            if (eligible <= busy_until_) return busy_until_;
            first = std::min(first, eligible);
        }
    }
    return first;
}

void egress_port::preempt(ps_t now) {
    eth_transaction txn{eth_command::abort, current_, current_first_};
    transport(tx_direct_, tx, txn);
    if (observer_) observer_->on_abort(id_, *current_, current_first_, now);
    // The aborted frame goes back to the head of its queue and is sent again whole.
    switch (current_from_) {
    case source::pcf:
        current_->pcf.transparent_clock = current_tc_before_;   // stamped again when resent
        pcf_q_.push_front(current_);
        break;
    case source::be: be_q_.push_front(current_); break;
    case source::rc: {
        rc_queue& q = rc_[static_cast<std::size_t>(current_rc_)];
        q.last_start = q.last_start_before;
        rc_push(static_cast<std::size_t>(current_rc_), {0, current_}, true);
        break;
    }
    case source::tt:
    case source::none: break;
    }
    current_.reset();
    current_from_ = source::none;
    // The cut frame is followed by an inter-frame gap before the TT frame may start.
    busy_until_ = now + timing_.bytes(ifg_bytes);
}

void egress_port::b_transport(eth_transaction& txn, sc_core::sc_time& /*delay*/) { accept(txn); }

void egress_port::accept(eth_transaction& txn) {
    const ps_t now = now_ps();
    const ps_t first_bit = now - timing_.wire(txn.frame->size);
    if (observer_) observer_->on_receive(id_, *txn.frame, first_bit, now);
    owner_.receive(id_.port, std::move(txn.frame), first_bit, now);
}

} // namespace tte
