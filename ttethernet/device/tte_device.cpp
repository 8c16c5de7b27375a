#include "ttethernet/device/tte_device.h"

#include <algorithm>
#include <cassert>

#include "ttethernet/core/frame_codec.h"
#include "ttethernet/sync/permanence.h"

namespace tte {

tte_device::tte_device(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
                       const std::vector<port_spec>& ports, bool end_system)
    : sc_core::sc_module(name), clock_(clock), index_(index), end_system_(end_system), pool_(pool),
      action_due_(this, [](void* self) { static_cast<tte_device*>(self)->serve_actions(); }, &clock_,
                  hot_range(&clock_, heap_.inline_storage() + (prefetched_entries - 1))),
      clock_news_(this, [](void* self) { static_cast<tte_device*>(self)->tell_clock_listeners(); }) {
    clock_news_.set_external(true);
    for (const port_spec& p : ports) {
        const port_id id{index_, static_cast<std::uint16_t>(ports_.size())};
        ports_.push_back(
            std::make_unique<egress_port>(("port_" + p.peer).c_str(), p.params, id, *this, clock_, end_system_));
    }
    SC_METHOD(power_on);   // a late power-on (set_power_on) at its simulation instant
    sensitive << power_event_;
    dont_initialize();
}

tte_device::~tte_device() = default;

void tte_device::set_observer(network_observer* o) {
    observer_ = o;
    for (auto& p : ports_) p->set_observer(o);
}

void tte_device::set_sync(const sync_params& p, const pcf_config& pcf, role_factory make_role, std::uint32_t sm_bit) {
    sync_ = p;
    pcf_ = pcf;
    role_ = make_role(sync_, *this, sm_bit);
    make_role_ = make_role;
    sm_bit_ = sm_bit;
}

void tte_device::set_drift_walk(const drift_walk& w, std::uint64_t seed) {
    walk_ = w;
    walk_rng_ = std::make_unique<random_stream>(seed, std::string(name()) + "/drift");
}

std::uint64_t tte_device::activations() const {
    std::uint64_t n = activations_;
    for (const auto& p : ports_) n += p->activations();
    return n;
}

std::uint64_t tte_device::transmissions() const {
    std::uint64_t n = 0;
    for (const auto& p : ports_) n += p->transmissions();
    return n;
}

// --- power and faults --------------------------------------------------------------------

void tte_device::start_of_simulation() {
    if (power_on_at_ == 0) {
        power_on();
        return;
    }
    power_event_.notify(to_sc(power_on_at_));
}

void tte_device::power_on() {
    if (powered_) return;
    powered_ = true;
    // A restart: the role of the life that ended keeps its state; the new life's role starts
    // from INIT like at the first power-on (its old timers are void with the old epoch).
    if (lived_ && make_role_) {
        role_ = make_role_(sync_, *this, sm_bit_);
        synchronised_ = is_synchronised(role_->state());
    }
    lived_ = true;
    for (auto& p : ports_) p->restart();
    if (walk_.every > 0) at_local(clock_.local_now() + walk_.every, drift_step, 0);
    on_powered_on();
    if (role_) role_->power_on();
}

void tte_device::fail_silent() {
    if (!powered_) return;
    powered_ = false;
    ++epoch_;   // every pending action belongs to the life that just ended
    for (auto& p : ports_) p->shutdown();
}

void tte_device::set_drift_fault(std::int64_t ppb) {
    walk_.every = 0;   // a pending walk step finds the walk stopped
    clock_.set_drift(now_ps(), ppb);
    arm_actions();
    clock_changed();
}

void tte_device::set_pcf_fault(bool active, bool replace_membership, std::uint32_t membership, ps_t offset) {
    pcf_fault_ = {active, replace_membership, membership, offset};
}

// --- local-time actions ------------------------------------------------------------------

// (Inline: at_local is on the path of every action.)
[[gnu::always_inline]] inline void tte_device::at_local_in_order(ps_t local_time, std::uint64_t seq, std::uint32_t kind,
                                                                 std::uint32_t index, frame_ref frame,
                                                                 std::int64_t arg) {
    // The fields are passed and stored one by one, and the heap is sifted by hand, so that
    // no struct is built on the stack and read back at once as wider words than were
    // written (the processor cannot forward such stores to the load: a stall per action).
    std::uint32_t slot;
    if (free_slot_ == no_slot) {
        slot = static_cast<std::uint32_t>(slots_.size());
        slots_.emplace_back();
    } else {
        slot = free_slot_;
        free_slot_ = slots_[slot].act.index;   // the next free one
    }
    pending& p = slots_[slot];
    p.epoch = epoch_;
    p.act.kind = kind;
    p.act.index = index;
    p.act.frame = std::move(frame);
    p.act.arg = arg;
    if (root_served_) {
        // The first action made while the root's action is served takes the root's place:
        // one sift down instead of a removal of the root now and an insertion. The heap holds
        // the same keys either way, and (local, seq) orders them totally.
        root_served_ = false;
        sink_entry(local_time, seq, slot, kind);
    } else {
        push_entry(local_time, seq, slot, kind);
    }
    if (armed_local_ < 0 || local_time < armed_local_) arm_actions();
}

void tte_device::at_local(ps_t local_time, std::uint32_t kind, std::uint32_t index, frame_ref frame, std::int64_t arg) {
    at_local_in_order(local_time, seq_++, kind, index, std::move(frame), arg);
}

// A binary min-heap on (local, seq) with std::make_heap's layout (step_clock rebuilds it so).
namespace {
// Both comparisons made and combined bitwise, without a branch: which of two children is
// earlier is random, and sink_entry adds the answer to an index.
bool before(ps_t local, std::uint64_t seq, ps_t other_local, std::uint64_t other_seq) {
    return (local < other_local) | ((local == other_local) & (seq < other_seq));
}
} // namespace

void tte_device::place_entry(std::size_t i, ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind) {
    entry& e = heap_[i];
    e.local = local;
    e.seq = seq;
    e.slot = slot;
    e.kind = kind;
}

void tte_device::push_entry(ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind) {
    std::size_t i = heap_.size();
    heap_.emplace_back();
    while (i > 0) {
        const std::size_t parent = (i - 1) / 2;
        const entry& up = heap_[parent];
        if (before(up.local, up.seq, local, seq)) break;
        heap_[i] = up;
        i = parent;
    }
    place_entry(i, local, seq, slot, kind);
}

void tte_device::sink_entry(ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind) {
    // From the root down along the earlier children.
    const std::size_t n = heap_.size();
    std::size_t i = 0;
    for (std::size_t child = 1; child < n; child = 2 * i + 1) {
        // The earlier of the two children by index arithmetic: which one it is is random,
        // and a branch on it was mispredicted about every other level.
        if (child + 1 < n)
            child += before(heap_[child + 1].local, heap_[child + 1].seq, heap_[child].local, heap_[child].seq);
        const entry& c = heap_[child];
        if (before(local, seq, c.local, c.seq)) break;
        heap_[i] = c;
        i = child;
    }
    place_entry(i, local, seq, slot, kind);
}

void tte_device::settle_root() {
    if (!root_served_) return;
    root_served_ = false;
    // No action took the served root's place: the last entry does.
    const entry last = heap_[heap_.size() - 1];
    heap_.pop_back();
    if (!heap_.empty()) sink_entry(last.local, last.seq, last.slot, last.kind);
}

void tte_device::arm_actions() {
    settle_root();
    if (heap_.empty()) {
        armed_local_ = -1;
        return;
    }
    armed_local_ = heap_.front().local;
    armed_sim_ = clock_.sim_at(armed_local_);
    armed_version_ = clock_.version();
    action_due_.reschedule(armed_sim_);   // clamped to now when passed
}

void tte_device::serve_actions() {
    ++activations_;
    // The local time now, converted again only when an action has changed the clock. Served
    // at the instant arm_actions() computed for the head (the first at which the local time
    // reaches it) with the clock unchanged since, the local time is the head's or less than
    // the clock's reach_slack() past it: entries up to the head's time are due without a
    // conversion, entries beyond it plus the slack are not, and only one in between needs
    // the exact local time.
    const ps_t now = now_ps();
    std::uint64_t clock_version = clock_.version();
    bool exact = now != armed_sim_ || clock_version != armed_version_;
    ps_t local_now = exact ? clock_.local_at(now) : armed_local_;
    const ps_t slack = clock_.reach_slack();
    while (!heap_.empty()) {
        if (clock_.version() != clock_version) {
            clock_version = clock_.version();
            local_now = clock_.local_at(now);
            exact = true;
        }
        const ps_t local = heap_.front().local;
        if (local > local_now) {
            if (exact || local > local_now + slack) break;
            local_now = clock_.local_at(now);
            exact = true;
            if (local > local_now) break;
        }
        // The root's entry stays while its action runs (root_served_): most actions make
        // the next one of their kind, which then takes its place (at_local_in_order).
        const std::uint32_t slot = heap_.front().slot;
        root_served_ = true;
        // Moved out before it runs: the action may schedule others, which reuse slots.
        pending p = std::move(slots_[slot]);
        slots_[slot].act.index = free_slot_;
        free_slot_ = slot;
        if (p.epoch == epoch_ && powered_) {
            if (p.act.kind >= first_base_kind) on_base_action(local, p.act);
            else on_action(local, p.act);
        }
        settle_root();
    }
    arm_actions();
}

void tte_device::on_base_action(ps_t local_time, action& a) {
    switch (a.kind) {
    case sync_timer:
        if (role_ && static_cast<std::uint32_t>(a.arg) == generation(a.index)) role_->on_timer(a.index);
        break;
    case pcf_permanent:
        if (role_) role_->on_permanent({a.frame->pcf, local_time, static_cast<std::uint16_t>(a.index)});
        break;
    case pcf_shifted:
        // A late or early IN of a faulty SM; void once the fault is over (the role sends on time again).
        if (pcf_fault_.active) send_pcf(a.frame->pcf);
        break;
    case drift_step: {
        if (walk_.every == 0) break;   // stopped by a drift fault
        const std::int64_t step = walk_rng_->uniform(-walk_.step_ppb, walk_.step_ppb);
        const std::int64_t drift = std::clamp(clock_.drift_ppb() + step, -walk_.max_ppb, walk_.max_ppb);
        clock_.set_drift(now_ps(), drift);
        at_local(local_time + walk_.every, drift_step, 0);
        arm_actions();   // the rate changed: the head's simulation time moved
        clock_changed();
        break;
    }
    default: break;
    }
}

void tte_device::drop(std::uint16_t port, const frame& f, drop_reason why) {
    if (observer_) observer_->on_drop({index_, port}, f, why, now_ps());
}

// --- PCFs ----------------------------------------------------------------------------------

bool tte_device::take_pcf(std::uint16_t port, frame_ref& f, ps_t last_bit) {
    if (f->ethertype != ethertype_pcf || !role_) return false;
    const ps_t tc = tc_ps_from_units(f->pcf.transparent_clock);
    if (f->pcf.sync_domain != pcf_.sync_domain || f->pcf.sync_priority != pcf_.sync_priority ||
        tc > pcf_.max_transmission_delay) {
        drop(port, *f, drop_reason::pcf_rejected);
        return true;
    }
    const ps_t pit = permanence_pit(clock_.local_at(last_bit), tc, pcf_.max_transmission_delay);
    at_local(pit, pcf_permanent, port, std::move(f));
    return true;
}

void tte_device::relay_pcf(std::uint16_t in_port, const frame& f, ps_t last_bit, const std::vector<bool>& cm_peer) {
    const bool from_cm = in_port < cm_peer.size() && cm_peer[in_port];
    for (std::uint16_t p = 0; p < ports_.size(); ++p) {
        if (p == in_port) continue;
        if (from_cm && p < cm_peer.size() && cm_peer[p]) continue;
        frame_ref copy = new_frame();
        copy->assign_fields(f);
        copy->residence_start = clock_.local_at(last_bit);
        if (!ports_[p]->enqueue_pcf(copy)) drop(p, *copy, drop_reason::queue_full);
    }
}

// --- sync_context --------------------------------------------------------------------------

void tte_device::set_timer(std::uint32_t id, ps_t at) {
    // 32 bits: an action void by 2^32 re-arms of its timer would have to stay pending that long.
    const std::uint32_t gen = ++generation(id);
    at_local(at, sync_timer, id, {}, static_cast<std::int64_t>(gen));
}

void tte_device::set_ranked_timer(std::uint32_t id, ps_t at, std::uint32_t rank) {
    // Ordinary actions take sequence numbers from timer_ranks on: a rank comes before all of them.
    assert(rank < timer_ranks);
    const std::uint32_t gen = ++generation(id);
    at_local_in_order(at, rank, sync_timer, id, {}, static_cast<std::int64_t>(gen));
}

void tte_device::cancel_timer(std::uint32_t id) { ++generation(id); }

void tte_device::dispatch_pcf(const pcf_fields& given) {
    if (!pcf_fault_.active) return send_pcf(given);
    pcf_fields fields = given;
    if (pcf_fault_.replace_membership) fields.membership_new = pcf_fault_.membership;
    if (pcf_fault_.offset == 0 || fields.type != static_cast<std::uint8_t>(pcf_type::integration)) return send_pcf(fields);
    ps_t shift = pcf_fault_.offset;
    if (shift < 0) {
        // Early: this round's IN is withheld; the next round's goes out |offset| before its time.
        shift += sync_.int_cycle_duration;
        const std::uint32_t cycles = std::max<std::uint32_t>(sync_.max_integration_cycles, 1);
        fields.integration_cycle = (fields.integration_cycle + 1) % cycles;
    }
    frame_ref holder = new_frame();
    holder->pcf = fields;
    at_local(clock_.local_now() + shift, pcf_shifted, 0, std::move(holder));
}

void tte_device::send_pcf(const pcf_fields& fields) {
    const ps_t local = clock_.local_now();
    for (std::uint16_t p = 0; p < ports_.size(); ++p) {
        frame_ref f = new_frame();
        f->dst = mac_address::critical(pcf_.ct.marker, pcf_.ct_id);
        f->src = mac_;
        f->ethertype = ethertype_pcf;
        f->size = min_frame_bytes;
        f->cls = traffic_class::pcf;
        f->vl = pcf_.ct_id;
        f->pcf = fields;
        f->pcf.transparent_clock = 0;
        f->created = now_ps();
        f->source_device = index_;
        f->residence_start = local;
        if (!ports_[p]->enqueue_pcf(f)) drop(p, *f, drop_reason::queue_full);
    }
}

void tte_device::step_clock(ps_t delta, const char* why) {
    clock_.correct(now_ps(), delta);
    // Permanence is a real-time delay after reception (as6802.md §3.3): PCFs waiting to
    // become permanent keep their instant, so their local pits move with the step. (Role
    // timers stay at their local times: they are positions in the integration cycle.)
    settle_root();   // (an action stepping the clock: the heap without the served entry)
    bool moved = false;
    for (entry& e : heap_)
        if (e.kind == pcf_permanent) {   // (the heap's own copy: the slots stay out of the cache)
            e.local += delta;
            moved = true;
        }
    if (moved)   // std::make_heap builds a max-heap: the latest entry is its greatest
        std::make_heap(heap_.begin(), heap_.end(),
                       [](const entry& a, const entry& b) { return before(b.local, b.seq, a.local, a.seq); });
    if (observer_) observer_->on_clock_step(index_, delta, why, now_ps());
    arm_actions();
    clock_changed();
}

void tte_device::clock_changed() {
    if (clock_listeners_.empty()) return;
    // Not in a calendar callback (a fault injected by a SystemC process): re-arm now.
    if (!clock_news_.in_callback()) return tell_clock_listeners();
    // Inside a calendar callback (perhaps ahead of the kernel): listeners whose events stay
    // armed need nothing more; otherwise announce the change at this instant through the
    // external entry.
    bool followed = true;
    for (const clock_listener& l : clock_listeners_) followed = l.follow() && followed;
    if (!followed) clock_news_.notify_at(now_ps());
}

void tte_device::tell_clock_listeners() {
    // A listener re-arms SystemC events relative to the kernel's time: never ahead of it.
    assert(detail::network_now < 0);
    for (const clock_listener& l : clock_listeners_) l.rearm();
}

void tte_device::state_changed(sync_state from, sync_state to, const char* reason) {
    synchronised_ = is_synchronised(to);
    if (observer_) observer_->on_sync_state(index_, from, to, reason, now_ps());
    on_sync_state(from, to);
}

} // namespace tte
