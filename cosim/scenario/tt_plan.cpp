#include "cosim/scenario/tt_plan.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace tte::cosim {
namespace {

const link_config* find_link(const scenario& s, const std::string& u, const std::string& v) {
    for (const link_config& l : s.network.links)
        if ((l.a == u && l.b == v) || (l.a == v && l.b == u)) return &l;
    return nullptr;
}

// The distinct edges of a VL's routes, children in order of first appearance.
std::map<std::string, std::vector<std::string>> route_tree(const virtual_link_config& vl) {
    std::map<std::string, std::vector<std::string>> children;
    for (const auto& route : vl.routes)
        for (std::size_t i = 0; i + 1 < route.size(); ++i) {
            auto& c = children[route[i]];
            if (std::find(c.begin(), c.end(), route[i + 1]) == c.end()) c.push_back(route[i + 1]);
        }
    return children;
}

const tt_hop_override* find_override(const virtual_link_config& vl, const std::string& device) {
    const auto it = vl.schedule.find(device);
    return it == vl.schedule.end() ? nullptr : &it->second;
}

// Computes hop u->v given send(u); the window is the override or the derived one.
tt_hop_plan plan_hop(const scenario& s, const virtual_link_config& vl, const std::string& u, const std::string& v,
                     ps_t send, const link_config& link) {
    tt_hop_plan h;
    h.device = u;
    h.next = v;
    h.send = send;
    h.rate_bps = link.rate_bps;
    h.propagation = link.propagation;
    h.arrival = send + frame_wire_time(vl.size, link.rate_bps) + link.propagation;

    const device_config* sender = s.find_device(u);
    const ps_t allowance = egress_allowance(sender ? sender->policy : s.network.policy, link.rate_bps);
    h.window_start = h.arrival - s.network.precision;
    h.window_end = h.arrival + s.network.precision + allowance;
    if (const tt_hop_override* o = find_override(vl, v)) {
        if (o->window_start) h.window_start = *o->window_start;
        if (o->window_end) h.window_end = *o->window_end;
    }
    return h;
}

// When switch `v` forwards the frame that it receives in window [.., window_end].
ps_t switch_send(const virtual_link_config& vl, const device_config& v, ps_t window_end) {
    if (const tt_hop_override* o = find_override(vl, v.name); o && o->send) return *o->send;
    return window_end + v.technology_latency;
}

tt_vl_plan plan_vl(const scenario& s, const virtual_link_config& vl) {
    tt_vl_plan p;
    p.id = vl.id;
    p.period = vl.period;
    p.size = vl.size;

    const auto children = route_tree(vl);
    // A host stack on the TT path (software_latency with TT) hands the frame to the controller
    // latency(size) after the dispatch: the source's transmission is planned then.
    const device_config* src = s.find_device(vl.from);
    const ps_t host = src ? src->host_latency.delay(traffic_class::tt, vl.size) : 0;
    std::map<std::string, ps_t> send_at{{vl.from, vl.offset + host}};
    std::vector<std::string> queue{vl.from};
    std::set<std::string> expanded;
    for (std::size_t qi = 0; qi < queue.size(); ++qi) {
        const std::string u = queue[qi];
        if (!expanded.insert(u).second) continue;
        const auto c = children.find(u);
        if (c == children.end()) continue;
        for (const std::string& v : c->second) {
            const link_config* link = find_link(s, u, v);
            if (!link || link->rate_bps == 0) continue;
            const tt_hop_plan h = plan_hop(s, vl, u, v, send_at[u], *link);
            const device_config* dv = s.find_device(v);
            if (dv && dv->kind == device_kind::switch_device && !send_at.count(v))
                send_at[v] = switch_send(vl, *dv, h.window_end);
            p.hops.push_back(h);
            queue.push_back(v);
        }
    }
    return p;
}

ps_t modulo(ps_t t, ps_t m) {
    const ps_t r = t % m;
    return r < 0 ? r + m : r;
}

// One transmission on an egress port, as an arc of the cluster cycle.
struct arc {
    ps_t start;     // in [0, cluster)
    ps_t length;
    std::uint16_t vl;
};

struct port_key {
    std::string device, next;
    bool operator<(const port_key& o) const { return std::tie(device, next) < std::tie(o.device, o.next); }
};

std::uint64_t occurrences(ps_t cluster, ps_t period) {
    return period > 0 && cluster >= period ? static_cast<std::uint64_t>(cluster / period) : 1;
}

// Finds, for each pair of VLs, the earliest point where one's transmission starts inside the
// other's. Sorted by start, the arcs that begin inside arc i are the ones right after it
// (cyclically), so each scan stops at the first arc beyond i's end.
std::vector<tt_conflict> port_conflicts(std::vector<arc> arcs, ps_t cluster, const port_key& port) {
    std::sort(arcs.begin(), arcs.end(),
              [](const arc& x, const arc& y) { return std::tie(x.start, x.vl) < std::tie(y.start, y.vl); });
    std::map<std::pair<std::uint16_t, std::uint16_t>, tt_conflict> earliest;
    const std::size_t n = arcs.size();
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t step = 1; step < n; ++step) {
            const arc& a = arcs[i];
            const arc& b = arcs[(i + step) % n];
            const ps_t distance = modulo(b.start - a.start, cluster);
            if (distance >= a.length) break;
            if (a.vl == b.vl) continue;
            // Same start: report the lower id first, whichever arc the scan began from.
            const bool swap = distance == 0 && b.vl < a.vl;
            tt_conflict c{swap ? b.vl : a.vl, swap ? a.vl : b.vl, port.device, port.next, b.start};
            const std::pair<std::uint16_t, std::uint16_t> key{std::min(a.vl, b.vl), std::max(a.vl, b.vl)};
            auto it = earliest.find(key);
            if (it == earliest.end() || c.at < it->second.at) earliest[key] = c;
        }
    }
    std::vector<tt_conflict> out;
    for (auto& [key, c] : earliest) out.push_back(std::move(c));
    std::sort(out.begin(), out.end(), [](const tt_conflict& x, const tt_conflict& y) {
        return std::tie(x.at, x.vl_a, x.vl_b) < std::tie(y.at, y.vl_a, y.vl_b);
    });
    return out;
}

} // namespace

ps_t egress_allowance(egress_policy policy, std::uint64_t rate_bps) {
    switch (policy) {
    case egress_policy::timely_block: return 0;
    case egress_policy::shuffling: return frame_slot_time(max_frame_bytes, rate_bps);
    case egress_policy::preemption: return byte_time(ifg_bytes, rate_bps);
    }
    return 0;
}

std::vector<tt_vl_plan> plan_tt(const scenario& s) {
    std::vector<tt_vl_plan> plan;
    for (const virtual_link_config& vl : s.network.virtual_links)
        if (vl.cls == traffic_class::tt) plan.push_back(plan_vl(s, vl));
    return plan;
}

std::vector<tt_conflict> find_tt_conflicts(const scenario& s, const std::vector<tt_vl_plan>& plan) {
    const ps_t cluster = s.network.cluster_cycle;
    if (cluster <= 0) return {};
    std::vector<port_key> port_order;
    std::map<port_key, std::vector<arc>> ports;
    for (const tt_vl_plan& p : plan) {
        for (const tt_hop_plan& h : p.hops) {
            const port_key key{h.device, h.next};
            auto [it, inserted] = ports.try_emplace(key);
            if (inserted) port_order.push_back(key);
            const ps_t length = std::min(frame_slot_time(p.size, h.rate_bps), cluster);
            const std::uint64_t n = occurrences(cluster, p.period);
            for (std::uint64_t k = 0; k < n; ++k)
                it->second.push_back({modulo(h.send + static_cast<ps_t>(k) * p.period, cluster), length, p.id});
        }
    }
    std::vector<tt_conflict> out;
    for (const port_key& key : port_order) {
        auto found = port_conflicts(std::move(ports[key]), cluster, key);
        out.insert(out.end(), found.begin(), found.end());
    }
    return out;
}

std::uint64_t tt_transmissions_per_cluster(const scenario& s, const std::vector<tt_vl_plan>& plan) {
    constexpr std::uint64_t max = std::numeric_limits<std::uint64_t>::max();
    std::uint64_t total = 0;
    for (const tt_vl_plan& p : plan) {
        const std::uint64_t n = occurrences(s.network.cluster_cycle, p.period);
        for (std::size_t i = 0; i < p.hops.size(); ++i) total = total > max - n ? max : total + n;
    }
    return total;
}

} // namespace tte::cosim
