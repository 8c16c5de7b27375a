#include "ttethernet/endsystem/end_system.h"

#include <algorithm>
#include <string>

#include "ttethernet/core/frame_codec.h"

namespace tte {

end_system::end_system(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
                       const std::vector<port_spec>& ports, const end_system_params& p)
    : tte_device(name, index, pool, clock, ports, /*end_system=*/true), params_(p) {
    for (const auto& vl : p.tt_send) tt_src_.push_back({vl, 0});
    for (const auto& vl : p.rc_send) rc_src_.push_back({vl, 0, port(vl.port).add_rc_queue(vl.bag, vl.priority, vl.capacity)});
    for (const auto& f : p.be_flows)
        be_src_.push_back({f, 0, random_stream(p.seed, std::string(basename()) + "/be/" + std::to_string(f.flow))});
    // The entries above are the VLs' and flows' only copy (params_ keeps the rest).
    params_.tt_send = {};
    params_.rc_send = {};
    params_.be_flows = {};
    std::vector<es_tt_receive> tt_rx = p.tt_receive;
    std::vector<es_rc_receive> rc_rx = p.rc_receive;
    std::sort(tt_rx.begin(), tt_rx.end(), [](auto& a, auto& b) { return a.id < b.id; });
    std::sort(rc_rx.begin(), rc_rx.end(), [](auto& a, auto& b) { return a.id < b.id; });
    tt_rx_ids_ = ct_id_index(tt_rx, [](const es_tt_receive& r) { return r.id; });
    rc_rx_ids_ = ct_id_index(rc_rx, [](const es_rc_receive& r) { return r.id; });
    for (const auto& r : tt_rx) tt_rx_.emplace_back(r.period, r.window_start, r.window_end);
    for (const auto& r : rc_rx) rc_rx_.emplace_back(r.min_gap);
}

bool end_system::tt_allowed(sync_state s) const {
    if (!role()) return true;
    const auto& ok = params_.tt_dispatch_states;
    return std::find(ok.begin(), ok.end(), s) != ok.end();
}

void end_system::on_powered_on() {
    const ps_t now = clock_.local_now();
    if (tt_allowed(role() ? role()->state() : sync_state::init)) plan_tt();
    for (std::uint32_t i = 0; i < rc_src_.size(); ++i) at_local(std::max(rc_src_[i].vl.start, now), rc_produce, i);
    for (std::uint32_t i = 0; i < be_src_.size(); ++i) at_local(std::max(be_src_[i].flow.start, now), be_produce, i);
}

void end_system::plan_tt() {
    ++tt_epoch_;
    const ps_t now = clock_.local_now();
    for (std::uint32_t i = 0; i < tt_src_.size(); ++i) {
        const es_tt_send& vl = tt_src_[i].vl;
        // The first t >= now with t = offset (mod period).
        ps_t phase = (now - vl.offset) % vl.period;
        if (phase < 0) phase += vl.period;
        const ps_t next = phase == 0 ? now : now - phase + vl.period;
        at_local(next, tt_dispatch, i, {}, tt_epoch_);
    }
}

void end_system::on_sync_state(sync_state from, sync_state to) {
    const bool was = tt_allowed(from), is = tt_allowed(to);
    if (is && !was) plan_tt();          // start the cyclic schedule on the new time base
    else if (!is && was) ++tt_epoch_;   // stop it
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

void end_system::fill_payload(frame& f) {
    if (!host_) return;
    // Room after the Ethernet header, the ttesim header and before the FCS (frame_codec).
    const std::size_t overhead = eth_header_bytes + ttesim_header_bytes + fcs_bytes;
    const std::size_t room = std::min<std::size_t>(f.data.size(), f.size > overhead ? f.size - overhead : 0);
    f.data_len = static_cast<std::uint8_t>(std::min(room, host_->payload_for(f.vl, f.data.data(), room)));
}

void end_system::deliver(const frame& f, ps_t last_bit) {
    if (observer_) observer_->on_deliver(index(), f, last_bit);
    if (host_) host_->delivered(f.vl, f.data.data(), f.data_len, last_bit);
}

ps_t end_system::draw_gap(std::size_t flow) {
    be_source& src = be_src_[flow];
    if (src.flow.interval_min == src.flow.interval_max) return src.flow.interval_min;
    return src.rng.uniform(src.flow.interval_min, src.flow.interval_max);
}

void end_system::hand_over(kind k, std::uint32_t index, frame_ref f, ps_t local_time) {
    const ps_t wait = params_.host_latency.delay(f->cls, f->size);
    if (wait > 0) return at_local(local_time + wait, k, index, std::move(f));
    switch (k) {
    case tt_handover: return send_tt(index, std::move(f));
    case rc_handover: return queue_rc(index, std::move(f));
    default: return queue_be(index, std::move(f));
    }
}

void end_system::send_tt(std::uint32_t index, frame_ref f) {
    const es_tt_send& vl = tt_src_[index].vl;
    // Checked when the frame reaches the controller: the state may change during the host's
    // software latency.
    if (role() && !tt_allowed(role()->state())) drop(vl.port, *f, drop_reason::not_synchronised);
    else port(vl.port).send_tt(std::move(f));
}

void end_system::queue_rc(std::uint32_t index, frame_ref f) {
    const rc_source& src = rc_src_[index];
    if (!port(src.vl.port).enqueue_rc(src.queue, f)) drop(src.vl.port, *f, drop_reason::queue_full);
}

void end_system::queue_be(std::uint32_t index, frame_ref f) {
    const es_be_flow& fl = be_src_[index].flow;
    if (!port(fl.port).enqueue_be(f)) drop(fl.port, *f, drop_reason::queue_full);
}

bool end_system::start_babble(std::uint16_t vl, ps_t interval, std::uint8_t fault) {
    babble_state b;
    bool found = false;
    for (const tt_source& t : tt_src_)
        if (t.vl.id == vl) b.cls = traffic_class::tt, b.port = t.vl.port, b.size = t.vl.size, found = true;
    for (const rc_source& r : rc_src_)
        if (r.vl.id == vl) b.cls = traffic_class::rc, b.port = r.vl.port, b.size = r.vl.size, found = true;
    if (!found || interval <= 0) return false;
    b.vl = vl;
    b.interval = interval;
    b.fault = fault;
    b.seq = babble_.seq;
    b.epoch = babble_.epoch + 1;
    babble_ = b;
    at_local(clock_.local_now(), babble_send, 0, {}, babble_.epoch);
    return true;
}

void end_system::stop_babble() { ++babble_.epoch; }

void end_system::on_action(ps_t local_time, action& a) {
    switch (a.kind) {
    case babble_send: {
        if (a.arg != babble_.epoch) break;
        frame_ref f = make_frame(babble_.cls, babble_.vl, babble_.seq++, babble_.size);
        f->fault = babble_.fault;
        port(babble_.port).send_tt(std::move(f));
        at_local(local_time + babble_.interval, babble_send, 0, {}, babble_.epoch);
        break;
    }
    case tt_dispatch: {
        if (a.arg != tt_epoch_) break;   // a plan that was stopped or replaced
        tt_source& src = tt_src_[a.index];
        const es_tt_send& vl = src.vl;
        frame_ref f = make_frame(traffic_class::tt, vl.id, src.seq++, vl.size);
        fill_payload(*f);
        hand_over(tt_handover, a.index, std::move(f), local_time);
        at_local(local_time + vl.period, tt_dispatch, a.index, {}, tt_epoch_);
        break;
    }
    case rc_produce: {
        rc_source& src = rc_src_[a.index];
        const es_rc_send& vl = src.vl;
        frame_ref f = make_frame(traffic_class::rc, vl.id, src.seq++, vl.size);
        fill_payload(*f);
        hand_over(rc_handover, a.index, std::move(f), local_time);
        at_local(local_time + vl.interval, rc_produce, a.index);
        break;
    }
    case be_produce: {
        be_source& src = be_src_[a.index];
        const es_be_flow& fl = src.flow;
        frame_ref f = make_frame(traffic_class::be, fl.flow, src.seq++, fl.size);
        f->dst = fl.dst;
        hand_over(be_handover, a.index, std::move(f), local_time);
        at_local(local_time + draw_gap(a.index), be_produce, a.index);
        break;
    }
    case tt_handover: send_tt(a.index, std::move(a.frame)); break;
    case rc_handover: queue_rc(a.index, std::move(a.frame)); break;
    case be_handover: queue_be(a.index, std::move(a.frame)); break;
    }
}

void end_system::receive(std::uint16_t port_index, frame_ref f, ps_t /*first_bit*/, ps_t last_bit) {
    if (!powered()) return drop(port_index, *f, drop_reason::device_down);
    if (take_pcf(port_index, f, last_bit)) return;
    if (f->ethertype == ethertype_pcf) return drop(port_index, *f, drop_reason::pcf_rejected);   // no role here
    if (params_.ct.is_critical(f->dst)) {
        // Local time of arrival: only TT acceptance and RC policing read it (not best effort).
        const ps_t local = clock_.local_at(last_bit);
        const std::uint16_t id = f->dst.ct_id_field();
        if (const int tt = tt_rx_ids_.find(id); tt >= 0) {
            std::int64_t period = 0;
            if (const auto why = tt_rx_[static_cast<std::size_t>(tt)].accept(local, period))
                return drop(port_index, *f, *why);
            deliver(*f, last_bit);
            return;
        }
        if (const int rc = rc_rx_ids_.find(id); rc >= 0) {
            if (!rc_rx_[static_cast<std::size_t>(rc)].accept(local)) return drop(port_index, *f, drop_reason::rc_policing);
            deliver(*f, last_bit);
            return;
        }
        return drop(port_index, *f, drop_reason::unknown_ct_id);
    }
    if (f->dst != params_.mac && f->dst != mac_address::broadcast())
        return drop(port_index, *f, drop_reason::not_addressed);
    if (observer_) observer_->on_deliver(index(), *f, last_bit);
}

} // namespace tte
