#include "ttethernet/endsystem/end_system.h"

#include <algorithm>
#include <string>

#include "ttethernet/core/frame_codec.h"
#include "ttethernet/schedule/tt_window.h"

namespace tte {

end_system::end_system(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
                       const std::vector<port_spec>& ports, const end_system_params& p)
    : tte_device(name, index, pool, clock, ports, /*end_system=*/true), params_(p) {
    tt_seq_.assign(p.tt_send.size(), 0);
    rc_seq_.assign(p.rc_send.size(), 0);
    be_seq_.assign(p.be_flows.size(), 0);
    for (const auto& f : p.be_flows)
        be_rng_.emplace_back(p.seed, std::string(basename()) + "/be/" + std::to_string(f.flow));
    for (const auto& r : p.tt_receive) tt_rx_.push_back({r});
    for (const auto& r : p.rc_receive) rc_rx_.push_back({r});
    std::sort(tt_rx_.begin(), tt_rx_.end(), [](auto& a, auto& b) { return a.cfg.id < b.cfg.id; });
    std::sort(rc_rx_.begin(), rc_rx_.end(), [](auto& a, auto& b) { return a.cfg.id < b.cfg.id; });
}

void end_system::start_of_simulation() {
    egress_port& out = port(0);
    for (const auto& rc : params_.rc_send) rc_queue_.push_back(out.add_rc_queue(rc.bag, rc.priority, rc.capacity));
    for (std::uint32_t i = 0; i < params_.tt_send.size(); ++i)
        at_local(params_.tt_send[i].offset, {tt_dispatch, i, {}, 0});
    for (std::uint32_t i = 0; i < params_.rc_send.size(); ++i)
        at_local(params_.rc_send[i].start, {rc_produce, i, {}, 0});
    for (std::uint32_t i = 0; i < params_.be_flows.size(); ++i)
        at_local(params_.be_flows[i].start, {be_produce, i, {}, 0});
}

frame_ref end_system::make_frame(traffic_class cls, std::uint16_t vl, std::uint32_t seq, std::uint32_t size) {
    frame_ref f = new_frame();
    f->src = params_.mac;
    f->cls = cls;
    f->vl = vl;
    f->seq = seq;
    f->size = static_cast<std::uint16_t>(size);
    f->created = now_ps();
    f->source_device = index();
    if (cls == traffic_class::tt || cls == traffic_class::rc) {
        f->dst = mac_address::critical(params_.ct.marker, vl);
        // An 802.3 length field: TT/RC frames do not use the PCF EtherType (as6802.md §1.2).
        f->ethertype = static_cast<std::uint16_t>(size - eth_header_bytes - fcs_bytes);
    } else {
        f->ethertype = ethertype_be_default;
    }
    return f;
}

ps_t end_system::draw_gap(std::size_t flow) {
    const es_be_flow& f = params_.be_flows[flow];
    if (f.interval_min == f.interval_max) return f.interval_min;
    return be_rng_[flow].uniform(f.interval_min, f.interval_max);
}

void end_system::on_action(ps_t local_time, action& a) {
    switch (a.kind) {
    case tt_dispatch: {
        const es_tt_send& vl = params_.tt_send[a.index];
        port(0).send_tt(make_frame(traffic_class::tt, vl.id, tt_seq_[a.index]++, vl.size));
        at_local(local_time + vl.period, {tt_dispatch, a.index, {}, 0});
        break;
    }
    case rc_produce: {
        const es_rc_send& vl = params_.rc_send[a.index];
        frame_ref f = make_frame(traffic_class::rc, vl.id, rc_seq_[a.index]++, vl.size);
        if (!port(0).enqueue_rc(rc_queue_[a.index], f)) drop(0, *f, drop_reason::queue_full);
        at_local(local_time + vl.interval, {rc_produce, a.index, {}, 0});
        break;
    }
    case be_produce: {
        const es_be_flow& fl = params_.be_flows[a.index];
        frame_ref f = make_frame(traffic_class::be, fl.flow, be_seq_[a.index]++, fl.size);
        f->dst = fl.dst;
        if (!port(0).enqueue_be(f)) drop(0, *f, drop_reason::queue_full);
        at_local(local_time + draw_gap(a.index), {be_produce, a.index, {}, 0});
        break;
    }
    }
}

void end_system::receive(std::uint16_t port_index, frame_ref f, ps_t /*first_bit*/, ps_t last_bit) {
    const ps_t local = clock_.local_at(last_bit);
    if (params_.ct.is_critical(f->dst)) {
        const std::uint16_t id = f->dst.ct_id_field();
        auto tt = std::lower_bound(tt_rx_.begin(), tt_rx_.end(), id, [](auto& s, std::uint16_t v) { return s.cfg.id < v; });
        if (tt != tt_rx_.end() && tt->cfg.id == id) {
            const auto k = tt_period_of_arrival(local, tt->cfg.period, tt->cfg.window_start, tt->cfg.window_end);
            if (!k) return drop(port_index, *f, drop_reason::tt_outside_window);
            if (*k == tt->last_period) return drop(port_index, *f, drop_reason::tt_duplicate);
            tt->last_period = *k;
            if (observer_) observer_->on_deliver(index(), *f, last_bit);
            return;
        }
        auto rc = std::lower_bound(rc_rx_.begin(), rc_rx_.end(), id, [](auto& s, std::uint16_t v) { return s.cfg.id < v; });
        if (rc != rc_rx_.end() && rc->cfg.id == id) {
            if (rc->last_accept != INT64_MIN && local - rc->last_accept < rc->cfg.min_gap)
                return drop(port_index, *f, drop_reason::rc_policing);
            rc->last_accept = local;
            if (observer_) observer_->on_deliver(index(), *f, last_bit);
            return;
        }
        return drop(port_index, *f, drop_reason::unknown_ct_id);
    }
    if (f->dst != params_.mac && f->dst != mac_address::broadcast())
        return drop(port_index, *f, drop_reason::not_addressed);
    if (observer_) observer_->on_deliver(index(), *f, last_bit);
}

} // namespace tte
