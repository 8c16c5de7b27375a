#include "ttethernet/device/tte_device.h"

#include <algorithm>

namespace tte {

tte_device::tte_device(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
                       const std::vector<port_spec>& ports, bool end_system)
    : sc_core::sc_module(name), clock_(clock), index_(index), end_system_(end_system), pool_(pool) {
    for (const port_spec& p : ports) {
        const port_id id{index_, static_cast<std::uint16_t>(ports_.size())};
        ports_.push_back(
            std::make_unique<egress_port>(("port_" + p.peer).c_str(), p.params, id, *this, clock_, end_system_));
    }
    SC_METHOD(serve_actions);
    sensitive << action_due_;
    dont_initialize();
}

void tte_device::set_observer(network_observer* o) {
    observer_ = o;
    for (auto& p : ports_) p->set_observer(o);
}

std::uint64_t tte_device::activations() const {
    std::uint64_t n = activations_;
    for (const auto& p : ports_) n += p->activations();
    return n;
}

void tte_device::at_local(ps_t local_time, action a) {
    heap_.push_back({local_time, seq_++, std::move(a)});
    std::push_heap(heap_.begin(), heap_.end(), later{});
    if (armed_local_ < 0 || local_time < armed_local_) arm_actions();
}

void tte_device::arm_actions() {
    if (heap_.empty()) {
        armed_local_ = -1;
        return;
    }
    armed_local_ = heap_.front().local;
    const ps_t at = clock_.sim_at(armed_local_);
    const ps_t now = now_ps();
    action_due_.cancel();
    action_due_.notify(to_sc(at > now ? at - now : 0));
}

void tte_device::serve_actions() {
    ++activations_;
    const ps_t local_now = clock_.local_at(now_ps());
    while (!heap_.empty() && heap_.front().local <= local_now) {
        std::pop_heap(heap_.begin(), heap_.end(), later{});
        entry e = std::move(heap_.back());
        heap_.pop_back();
        on_action(e.local, e.act);
    }
    arm_actions();
}

void tte_device::drop(std::uint16_t port, const frame& f, drop_reason why) {
    if (observer_) observer_->on_drop({index_, port}, f, why, now_ps());
}

} // namespace tte
