#include "ttethernet/link/link.h"

namespace tte {

link_half::link_half(sc_core::sc_module_name name, const link_params& p)
    : sc_core::sc_module(name), in("in"), out("out"),
      head_arrives_(this, [](void* self) { static_cast<link_half*>(self)->deliver(); }, &flight_,
                    hot_range(&flight_, &corrupt_rng_)),
      timing_(p.rate_bps),
      params_(p) {
    in.bind(static_cast<eth_receiver_if&>(*this));
    out.bind(static_cast<eth_sender_if&>(*this));
}

void link_half::b_transport(eth_transaction& txn, sc_core::sc_time& /*delay*/) { accept(txn); }

void link_half::accept(eth_transaction& txn) {
    if (txn.command == eth_command::abort) {
        // Preemption: the frame is cut; its remaining bits never reach the peer.
        for (std::size_t i = flight_.size(); i-- > 0;) {
            if (flight_[i].txn.frame.get() == txn.frame.get() && flight_[i].txn.first_bit == txn.first_bit) {
                const bool was_head = i == 0;
                flight_.erase(i);
                if (was_head) {
                    head_arrives_.cancel();
                    arm_head();
                }
                return;
            }
        }
        return;
    }
    if (down_) {
        if (observer_) observer_->on_drop(sender_, *txn.frame, drop_reason::link_down, now_ps());
        return;
    }
    const ps_t arrival = txn.first_bit + timing_.wire(txn.frame->size) + params_.propagation;
    flight_.push_back({arrival, txn});
    if (flight_.size() == 1) arm_head();
}

void link_half::arm_head() {
    if (!flight_.empty()) head_arrives_.reschedule(flight_.front().last_bit_arrival);
}

void link_half::deliver() {
    ++activations_;
    const ps_t now = now_ps();
    while (!flight_.empty() && flight_.front().last_bit_arrival <= now) {
        in_flight f = flight_.pop_front();
        if ((corrupt_every_ != 0 || corrupt_rng_) && corrupts()) {
            if (rx_observer_) {
                rx_observer_->on_corrupt(receiver_, *f.txn.frame, now - frame_wire_time(f.txn.frame->size, params_.rate_bps), now);
                rx_observer_->on_drop(receiver_, *f.txn.frame, drop_reason::bad_fcs, now);
            }
            continue;
        }
        transport(out_direct_, out, f.txn);
    }
    arm_head();
}

bool link_half::corrupts() {
    if (corrupt_rng_) return corrupt_rng_->uniform(0, 999'999) < corrupt_ppm_;
    if (++corrupt_count_ < corrupt_every_) return false;
    corrupt_count_ = 0;
    return true;
}

void link_half::set_down(bool down) {
    if (down && !down_) {
        while (!flight_.empty()) {
            in_flight f = flight_.pop_front();
            if (observer_) observer_->on_drop(sender_, *f.txn.frame, drop_reason::link_down, now_ps());
        }
        head_arrives_.cancel();
    }
    down_ = down;
}

link::link(sc_core::sc_module_name name, const link_params& p)
    : sc_core::sc_module(name), a_to_b("a_to_b", p), b_to_a("b_to_a", p) {}

} // namespace tte
