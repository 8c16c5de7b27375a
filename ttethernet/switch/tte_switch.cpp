#include "ttethernet/switch/tte_switch.h"

#include <algorithm>

#include "ttethernet/core/frame_codec.h"

namespace tte {

tte_switch::tte_switch(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
                       const std::vector<port_spec>& ports, const switch_params& p)
    : tte_device(name, index, pool, clock, ports, /*end_system=*/false), params_(p),
      pipeline_head_(this, [](void* self) { static_cast<tte_switch*>(self)->release_delayed(); }, &pipeline_) {
    std::sort(params_.tt.begin(), params_.tt.end(), [](auto& a, auto& b) { return a.id < b.id; });
    std::sort(params_.rc.begin(), params_.rc.end(), [](auto& a, auto& b) { return a.id < b.id; });
    tt_ids_ = ct_id_index(params_.tt, [](const sw_tt_vl& vl) { return vl.id; });
    rc_ids_ = ct_id_index(params_.rc, [](const sw_rc_vl& vl) { return vl.id; });
    for (const auto& vl : params_.tt) {
        tt_state_.push_back({tt_acceptance(vl.period, vl.window_start, vl.window_end),
                             static_cast<std::uint32_t>(tt_outs_.size()), static_cast<std::uint32_t>(vl.egress.size())});
        for (const auto& [out, send] : vl.egress) tt_outs_.push_back({out, send});
    }
    for (const auto& vl : params_.rc) {
        rc_state_.push_back({rc_policer(vl.min_gap), static_cast<std::uint32_t>(rc_outs_.size()),
                             static_cast<std::uint32_t>(vl.egress.size())});
        for (std::uint16_t p : vl.egress)
            rc_outs_.push_back({p, port(p).add_rc_queue(vl.egress_bag, vl.priority, vl.capacity)});
    }
    for (const auto& [mac, port] : params_.static_table) macs_.learn(mac, port);
    // Construction input only: the ids, the per-VL entries, the egress arrays and the MAC
    // table above hold what frames need (a large switch's VL list with its vectors of egress
    // ports would stay in memory unread).
    params_.tt = {};
    params_.rc = {};
    params_.static_table = {};
}

void tte_switch::receive(std::uint16_t in_port, frame_ref f, ps_t /*first_bit*/, ps_t last_bit) {
    if (!powered()) return drop(in_port, *f, drop_reason::device_down);
    if (take_pcf(in_port, f, last_bit)) return;   // for this switch's CM role
    if (f->ethertype == ethertype_pcf) return relay_pcf(in_port, *f, last_bit, params_.cm_peer);   // no role: pass it on
    if (!params_.ct.is_critical(f->dst)) {
        if (params_.learning) macs_.learn(f->src, in_port);
        const ps_t ready = last_bit + params_.technology_latency;
        pipeline_.push_back({ready, std::move(f), -1, in_port});
        if (pipeline_.size() == 1) pipeline_head_.notify_at(ready);
        return;
    }
    // Local time of arrival: only TT acceptance and RC policing read it (not best effort).
    const ps_t local = clock_.local_at(last_bit);
    const std::uint16_t id = f->dst.ct_id_field();
    if (const int tt = tt_ids_.find(id); tt >= 0)
        return receive_tt(static_cast<std::size_t>(tt), in_port, std::move(f), local);
    if (const int rc = rc_ids_.find(id); rc >= 0)
        return receive_rc(static_cast<std::size_t>(rc), in_port, std::move(f), local);
    drop(in_port, *f, drop_reason::unknown_ct_id);
}

void tte_switch::receive_tt(std::size_t i, std::uint16_t in_port, frame_ref f, ps_t local) {
    vl_state<tt_acceptance>& vl = tt_state_[i];
    std::int64_t k = 0;
    if (const auto why = vl.rule.accept(local, k)) return drop(in_port, *f, *why);
    const ps_t period_start = k * vl.rule.period();
    for (std::uint32_t e = vl.first_out; e < vl.first_out + vl.outs; ++e)
        at_local(period_start + tt_outs_[e].send, tt_send, tt_outs_[e].port, f);
}

void tte_switch::receive_rc(std::size_t i, std::uint16_t in_port, frame_ref f, ps_t local) {
    if (!rc_state_[i].rule.accept(local)) return drop(in_port, *f, drop_reason::rc_policing);
    const ps_t ready = now_ps() + params_.technology_latency;
    pipeline_.push_back({ready, std::move(f), static_cast<std::int32_t>(i), in_port});
    if (pipeline_.size() == 1) pipeline_head_.notify_at(ready);
}

void tte_switch::on_action(ps_t /*local_time*/, action& a) {
    if (a.kind == tt_send) port(a.index).send_tt(std::move(a.frame));
}

void tte_switch::release_delayed() {
    const ps_t now = now_ps();
    while (!pipeline_.empty() && pipeline_.front().ready <= now) {
        delayed d = pipeline_.pop_front();
        if (d.rc_vl < 0) {
            forward_be(d.in_port, std::move(d.frame));
            continue;
        }
        const vl_state<rc_policer>& st = rc_state_[static_cast<std::size_t>(d.rc_vl)];
        for (std::uint32_t e = st.first_out; e < st.first_out + st.outs; ++e) {
            const rc_out& o = rc_outs_[e];
            if (!port(o.port).enqueue_rc(o.queue, d.frame)) drop(o.port, *d.frame, drop_reason::queue_full);
        }
    }
    if (!pipeline_.empty()) pipeline_head_.notify_at(pipeline_.front().ready);
}

void tte_switch::forward_be(std::uint16_t in_port, frame_ref f) {
    const int out = f->dst == mac_address::broadcast() ? -1 : macs_.find(f->dst);
    if (out >= 0) {
        // A destination behind the ingress port: the frame does not leave again (IEEE 802.1D filtering).
        if (out == in_port) return drop(in_port, *f, drop_reason::no_route);
        if (!port(static_cast<std::size_t>(out)).enqueue_be(f)) drop(static_cast<std::uint16_t>(out), *f, drop_reason::queue_full);
        return;
    }
    bool sent = false;
    for (std::uint16_t p = 0; p < port_count(); ++p) {
        if (p == in_port) continue;
        sent = true;
        if (!port(p).enqueue_be(f)) drop(p, *f, drop_reason::queue_full);
    }
    if (!sent) drop(in_port, *f, drop_reason::no_route);
}

} // namespace tte
