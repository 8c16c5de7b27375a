#include "cosim/elab/network_top.h"

#include <algorithm>
#include <deque>
#include <map>
#include <string>

#include "cosim/elab/sync_monitor.h"
#include "cosim/elab/sync_roles.h"
#include "cosim/scenario/tt_plan.h"
#include "ttethernet/core/random.h"
#include "ttethernet/endsystem/end_system.h"
#include "ttethernet/switch/tte_switch.h"

namespace tte::cosim {
namespace {

integration_policy to_model(egress_policy p) {
    switch (p) {
    case egress_policy::timely_block: return integration_policy::timely_block;
    case egress_policy::shuffling: return integration_policy::shuffling;
    case egress_policy::preemption: return integration_policy::preemption;
    }
    return integration_policy::timely_block;
}

// SystemC object names allow letters, digits and '_' only.
std::string module_name(const std::string& n) {
    std::string out = n;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    return out;
}

// Everything the elaboration derives per device before the modules exist.
struct device_plan {
    struct port_plan {
        std::string peer;
        int peer_index = -1;
        port_params params;
    };
    std::vector<port_plan> ports;
    end_system_params es;
    switch_params sw;
    int port_to(int peer) const {
        for (std::size_t i = 0; i < ports.size(); ++i)
            if (ports[i].peer_index == peer) return static_cast<int>(i);
        return -1;
    }
};

// Port of every switch towards every end system, over shortest paths (static forwarding).
void add_static_tables(const scenario& s, std::vector<device_plan>& plans) {
    const auto& devs = s.network.devices;
    for (std::size_t sw = 0; sw < devs.size(); ++sw) {
        if (devs[sw].kind != device_kind::switch_device || devs[sw].forwarding != be_forwarding::static_tables) continue;
        // BFS from the switch, remembering through which own port each device was reached.
        std::vector<int> via(devs.size(), -1);
        std::deque<int> todo;
        for (std::size_t p = 0; p < plans[sw].ports.size(); ++p) {
            const int n = plans[sw].ports[p].peer_index;
            if (via[static_cast<std::size_t>(n)] < 0) {
                via[static_cast<std::size_t>(n)] = static_cast<int>(p);
                todo.push_back(n);
            }
        }
        via[sw] = -2;
        while (!todo.empty()) {
            const int d = todo.front();
            todo.pop_front();
            if (devs[static_cast<std::size_t>(d)].kind != device_kind::switch_device) continue;
            for (const auto& p : plans[static_cast<std::size_t>(d)].ports) {
                if (via[static_cast<std::size_t>(p.peer_index)] != -1) continue;
                via[static_cast<std::size_t>(p.peer_index)] = via[static_cast<std::size_t>(d)];
                todo.push_back(p.peer_index);
            }
        }
        for (std::size_t d = 0; d < devs.size(); ++d)
            if (devs[d].kind == device_kind::end_system && via[d] >= 0)
                plans[sw].sw.static_table.push_back({devs[d].mac, static_cast<std::uint16_t>(via[d])});
    }
}

void plan_tt_traffic(const scenario& s, std::vector<device_plan>& plans) {
    const ps_t cycle = s.network.cluster_cycle;
    for (const tt_vl_plan& vl : plan_tt(s)) {
        const virtual_link_config* cfg = nullptr;
        for (const auto& v : s.network.virtual_links)
            if (v.id == vl.id) cfg = &v;
        const int source = s.device_index(cfg->from);
        device_plan& src = plans[static_cast<std::size_t>(source)];
        const auto first_port = static_cast<std::uint16_t>(src.port_to(s.device_index(cfg->routes.front()[1])));
        src.es.tt_send.push_back({vl.id, first_port, vl.period, cfg->offset, vl.size});
        std::map<int, sw_tt_vl> switch_vls;
        for (const tt_hop_plan& hop : vl.hops) {
            const int u = s.device_index(hop.device);
            const int v = s.device_index(hop.next);
            device_plan& pu = plans[static_cast<std::size_t>(u)];
            const int out = pu.port_to(v);
            // The egress port of u reserves this VL's slot in every period of the cluster cycle.
            port_params& pp = pu.ports[static_cast<std::size_t>(out)].params;
            for (ps_t k = 0; k * vl.period < cycle; ++k)
                pp.tt_slots.push_back({(hop.send + k * vl.period) % cycle, frame_slot_time(vl.size, hop.rate_bps)});
            if (s.network.devices[static_cast<std::size_t>(u)].kind == device_kind::switch_device)
                switch_vls[u].egress.push_back({static_cast<std::uint16_t>(out), hop.send});
            if (s.network.devices[static_cast<std::size_t>(v)].kind == device_kind::switch_device) {
                sw_tt_vl& sv = switch_vls[v];
                sv.id = vl.id;
                sv.period = vl.period;
                sv.window_start = hop.window_start;
                sv.window_end = hop.window_end;
            } else {
                plans[static_cast<std::size_t>(v)].es.tt_receive.push_back(
                    {vl.id, vl.period, hop.window_start, hop.window_end});
            }
        }
        for (auto& [sw, sv] : switch_vls) plans[static_cast<std::size_t>(sw)].sw.tt.push_back(sv);
    }
    for (auto& p : plans)
        for (auto& port : p.ports) {
            port.params.cluster_cycle = cycle;
            std::sort(port.params.tt_slots.begin(), port.params.tt_slots.end(),
                      [](const tt_reservation& a, const tt_reservation& b) { return a.start < b.start; });
        }
}

void plan_rc_traffic(const scenario& s, std::vector<device_plan>& plans) {
    for (const auto& vl : s.network.virtual_links) {
        if (vl.cls != traffic_class::rc) continue;
        const int source = s.device_index(vl.from);
        const device_config& src = s.network.devices[static_cast<std::size_t>(source)];
        device_plan& sp = plans[static_cast<std::size_t>(source)];
        const auto first_port = static_cast<std::uint16_t>(sp.port_to(s.device_index(vl.routes.front()[1])));
        sp.es.rc_send.push_back(
            {vl.id, first_port, vl.bag, vl.interval, vl.start, vl.size, vl.priority, src.rc_queue_frames});
        std::map<int, sw_rc_vl> switch_vls;
        std::vector<std::pair<int, int>> seen;   // (u, v) hops already configured (multicast)
        for (const auto& route : vl.routes) {
            for (std::size_t h = 0; h + 1 < route.size(); ++h) {
                const int u = s.device_index(route[h]);
                const int v = s.device_index(route[h + 1]);
                if (std::find(seen.begin(), seen.end(), std::make_pair(u, v)) != seen.end()) continue;
                seen.push_back({u, v});
                const device_config& du = s.network.devices[static_cast<std::size_t>(u)];
                if (du.kind == device_kind::switch_device) {
                    sw_rc_vl& sv = switch_vls[u];
                    sv.id = vl.id;
                    sv.min_gap = vl.bag - vl.jitter;
                    sv.egress_bag = vl.bag;
                    sv.priority = vl.priority;
                    sv.capacity = du.rc_queue_frames;
                    sv.egress.push_back(static_cast<std::uint16_t>(plans[static_cast<std::size_t>(u)].port_to(v)));
                }
                if (s.network.devices[static_cast<std::size_t>(v)].kind == device_kind::end_system)
                    plans[static_cast<std::size_t>(v)].es.rc_receive.push_back({vl.id, vl.bag - vl.jitter});
            }
        }
        for (auto& [sw, sv] : switch_vls) plans[static_cast<std::size_t>(sw)].sw.rc.push_back(sv);
    }
}

void plan_be_traffic(const scenario& s, std::vector<device_plan>& plans) {
    for (std::size_t i = 0; i < s.network.best_effort.size(); ++i) {
        const be_flow_config& f = s.network.best_effort[i];
        const int src = s.device_index(f.from);
        const device_config& dst = s.network.devices[static_cast<std::size_t>(s.device_index(f.to))];
        // BE has no route: it leaves on the end system's first port (channel 1).
        plans[static_cast<std::size_t>(src)].es.be_flows.push_back(
            {static_cast<std::uint16_t>(i), 0, dst.mac, f.size, f.interval.min, f.interval.max, f.start});
    }
}

// The drift of a device's oscillator in ppb: fixed (`drift:`), or drawn once from
// [-max, -min] U [min, max] ppm with the scenario seed and the device's own stream.
std::int64_t device_drift_ppb(const scenario& s, const device_config& d) {
    if (d.drift_ppm) return static_cast<std::int64_t>(std::llround(*d.drift_ppm * 1000.0));
    const clock_config& c = s.network.clock;
    if (c.max_ppm <= 0) return 0;
    random_stream rng(s.seed, "clock/" + d.name);
    const auto lo = static_cast<std::int64_t>(std::llround(c.min_ppm * 1000.0));
    const auto hi = static_cast<std::int64_t>(std::llround(c.max_ppm * 1000.0));
    const std::int64_t magnitude = rng.uniform(lo, hi);
    return (rng.next() & 1) ? magnitude : -magnitude;
}

} // namespace

network_top::network_top(sc_core::sc_module_name name, const scenario& s) : sc_core::sc_module(name) {
    const auto& devs = s.network.devices;
    std::vector<device_plan> plans(devs.size());
    const sync_config& sync = s.network.sync;
    if (sync.enabled) sync_ = derive_scenario_sync_params(s);
    for (std::size_t i = 0; i < devs.size(); ++i) {
        plans[i].es.mac = devs[i].mac;
        plans[i].es.tt_dispatch_states = sync.tt_dispatch_states;
        plans[i].es.ct = s.network.ct;
        plans[i].es.seed = s.seed;
        plans[i].es.host_latency = devs[i].host_latency;
        plans[i].sw.ct = s.network.ct;
        plans[i].sw.technology_latency = devs[i].technology_latency;
        plans[i].sw.learning = devs[i].forwarding == be_forwarding::learning;
    }
    // Ports in link order: a device's port k is its k-th link in the file.
    for (const auto& l : s.network.links) {
        const int a = s.device_index(l.a);
        const int b = s.device_index(l.b);
        for (auto [self, peer] : {std::pair{a, b}, std::pair{b, a}}) {
            const device_config& d = devs[static_cast<std::size_t>(self)];
            device_plan::port_plan pp;
            pp.peer = devs[static_cast<std::size_t>(peer)].name;
            pp.peer_index = peer;
            pp.params.rate_bps = l.rate_bps;
            pp.params.policy = to_model(d.policy);
            pp.params.timely_block_margin = d.timely_block_margin;
            pp.params.be_capacity = d.be_queue_frames;
            pp.params.link_delay = l.propagation;
            plans[static_cast<std::size_t>(self)].ports.push_back(pp);
        }
    }
    for (std::size_t i = 0; i < devs.size(); ++i)
        for (const auto& p : plans[i].ports)
            plans[i].sw.cm_peer.push_back(devs[static_cast<std::size_t>(p.peer_index)].sync == sync_role_kind::cm);
    plan_tt_traffic(s, plans);
    plan_rc_traffic(s, plans);
    plan_be_traffic(s, plans);
    add_static_tables(s, plans);

    names_.devices.resize(devs.size());
    for (std::size_t i = 0; i < devs.size(); ++i) {
        const auto idx = static_cast<std::uint16_t>(i);
        const std::string mname = module_name(devs[i].name);
        std::vector<tte_device::port_spec> ports;
        for (const auto& p : plans[i].ports) {
            ports.push_back({module_name(p.peer), p.params});
            names_.devices[i].ports.push_back({p.peer, p.params.rate_bps});
        }
        const local_clock clock(device_drift_ppb(s, devs[i]), s.network.clock.tick > 0 ? s.network.clock.tick : 1);
        if (devs[i].kind == device_kind::switch_device)
            devices_.push_back(std::make_unique<tte_switch>(mname.c_str(), idx, pool_, clock, ports, plans[i].sw));
        else
            devices_.push_back(std::make_unique<end_system>(mname.c_str(), idx, pool_, clock, ports, plans[i].es));
        tte_device& dev = *devices_.back();
        dev.set_mac(devs[i].mac);
        dev.set_power_on(devs[i].power_on);
        const clock_config& c = s.network.clock;
        if (c.walk_every > 0)
            dev.set_drift_walk({c.walk_every, static_cast<std::int64_t>(std::llround(c.walk_step_ppm * 1000.0)),
                                static_cast<std::int64_t>(std::llround(c.walk_max_ppm * 1000.0))},
                               s.seed);
        if (sync.enabled && devs[i].sync != sync_role_kind::none) {
            pcf_config pcf;
            pcf.ct = s.network.ct;
            pcf.ct_id = sync.pcf_ct_id;
            pcf.max_transmission_delay = sync_.max_transmission_delay;
            pcf.sync_domain = sync_.sync_domain;
            pcf.sync_priority = sync_.sync_priority;
            dev.set_sync(sync_, pcf, role_factory_for(devs[i].sync, sync_.mode), devs[i].sm_bit);
        }
        names_.devices[i].name = devs[i].name;
        names_.devices[i].is_switch = devs[i].kind == device_kind::switch_device;
    }
    std::vector<std::size_t> next_port(devs.size(), 0);
    for (std::size_t k = 0; k < s.network.links.size(); ++k) {
        const auto& l = s.network.links[k];
        const auto a = static_cast<std::size_t>(s.device_index(l.a));
        const auto b = static_cast<std::size_t>(s.device_index(l.b));
        links_.push_back(std::make_unique<tte::link>(("link_" + std::to_string(k)).c_str(),
                                                     link_params{l.rate_bps, l.propagation}));
        egress_port& pa = devices_[a]->port(next_port[a]++);
        egress_port& pb = devices_[b]->port(next_port[b]++);
        link_ends_.push_back({pa.id(), pb.id()});
        pa.tx.bind(links_.back()->a_to_b.in);
        links_.back()->a_to_b.out.bind(pb.rx);
        pb.tx.bind(links_.back()->b_to_a.in);
        links_.back()->b_to_a.out.bind(pa.rx);
    }

    if (s.plant.present) plant_ = std::make_unique<physical_layer>(s.plant);
    nodes_ = std::make_unique<node_set>(s, devices(), plant_.get());

    build_faults(s);
}

// Each scenario fault becomes its start (and end) step; fault n is frame.fault n + 1.
void network_top::build_faults(const scenario& s) {
    std::vector<fault_injector::step> steps;
    for (std::size_t n = 0; n < s.faults.size(); ++n) {
        const fault_config& f = s.faults[n];
        fault_spans_.push_back({f, f.describe(), -1, {}});
        fault_span& span = fault_spans_.back();
        tte_device* dev = nullptr;
        tte::link* lnk = nullptr;
        std::string target;
        if (!f.device.empty()) {
            span.device = s.device_index(f.device);
            dev = devices_[static_cast<std::size_t>(span.device)].get();
            target = f.device;
        } else {
            for (std::size_t k = 0; k < s.network.links.size(); ++k) {
                const auto& l = s.network.links[k];
                if ((l.a == f.a && l.b == f.b) || (l.a == f.b && l.b == f.a)) {
                    lnk = links_[k].get();
                    span.ends = link_ends_[k];
                }
            }
            target = f.a + "-" + f.b;
        }
        const std::string what = span.text;
        const auto add = [&](ps_t at, bool start, std::function<void()> act) {
            steps.push_back({at, std::move(act), target, what, start});
        };
        switch (f.what) {
        case fault_config::kind::fail_silent: add(f.at, true, [dev] { dev->fail_silent(); }); break;
        case fault_config::kind::restart:
            add(f.at, true, [dev] { dev->fail_silent(); });
            add(f.until, false, [dev] { dev->power_on(); });
            break;
        case fault_config::kind::link_down:
            add(f.at, true, [lnk] { lnk->set_down(true); });
            if (f.until > 0) add(f.until, false, [lnk] { lnk->set_down(false); });
            break;
        case fault_config::kind::babble: {
            auto* es = dynamic_cast<end_system*>(dev);
            const auto id = static_cast<std::uint8_t>(n + 1);
            const std::uint16_t vl = f.vl;
            const ps_t interval = f.interval;
            add(f.at, true, [es, vl, interval, id] { es->start_babble(vl, interval, id); });
            if (f.until > 0) add(f.until, false, [es] { es->stop_babble(); });
            break;
        }
        case fault_config::kind::sync_fault: {
            const bool repl = f.replace_membership;
            const std::uint32_t mem = f.membership;
            const ps_t off = f.offset;
            add(f.at, true, [dev, repl, mem, off] { dev->set_pcf_fault(true, repl, mem, off); });
            if (f.until > 0) add(f.until, false, [dev] { dev->set_pcf_fault(false, false, 0, 0); });
            break;
        }
        case fault_config::kind::drift: {
            const std::int64_t ppb = f.drift_ppb;
            add(f.at, true, [dev, ppb] { dev->set_drift_fault(ppb); });
            break;
        }
        case fault_config::kind::corrupt: {
            const std::uint32_t every = f.every, ppm = f.probability_ppm;
            random_stream* ab = nullptr;
            random_stream* ba = nullptr;
            if (every == 0) {   // seeded: one stream per direction, named after the fault
                const std::string name = "fault/" + std::to_string(n) + "/";
                fault_rngs_.push_back(std::make_unique<random_stream>(s.seed, name + f.a + "->" + f.b));
                ab = fault_rngs_.back().get();
                fault_rngs_.push_back(std::make_unique<random_stream>(s.seed, name + f.b + "->" + f.a));
                ba = fault_rngs_.back().get();
                // a_to_b runs from the link's first end as the links list writes it.
                for (const auto& l : s.network.links)
                    if (l.a == f.b && l.b == f.a) std::swap(ab, ba);
            }
            add(f.at, true, [lnk, every, ab, ba, ppm] {
                lnk->a_to_b.set_corruption(every, ab, ppm);
                lnk->b_to_a.set_corruption(every, ba, ppm);
            });
            if (f.until > 0) add(f.until, false, [lnk] {
                lnk->a_to_b.set_corruption(0);
                lnk->b_to_a.set_corruption(0);
            });
            break;
        }
        }
    }
    if (!steps.empty()) faults_ = std::make_unique<fault_injector>("faults", std::move(steps));
}

void network_top::on_fault_marker(fault_injector::marker_sink sink) {
    if (faults_) faults_->set_marker_sink(std::move(sink));
}

const char* network_top::fault_of(port_id at, const frame& f, drop_reason why, ps_t when) const {
    if (f.fault > 0 && f.fault <= fault_spans_.size()) return fault_spans_[f.fault - 1].text.c_str();
    for (const fault_span& sp : fault_spans_) {
        const fault_config& c = sp.config;
        if (when < c.at || (c.until > 0 && when > c.until)) continue;
        const bool on_link = (sp.ends.first.device == at.device && sp.ends.first.port == at.port) ||
                             (sp.ends.second.device == at.device && sp.ends.second.port == at.port);
        switch (c.what) {
        case fault_config::kind::link_down:
            if (why == drop_reason::link_down && on_link) return sp.text.c_str();
            break;
        case fault_config::kind::corrupt:
            if (why == drop_reason::bad_fcs && on_link) return sp.text.c_str();
            break;
        case fault_config::kind::fail_silent:
        case fault_config::kind::restart:
            if (why == drop_reason::device_down && sp.device == at.device) return sp.text.c_str();
            break;
        default: break;
        }
    }
    return nullptr;
}

std::vector<tte_device*> network_top::devices() const {
    std::vector<tte_device*> out;
    for (const auto& d : devices_) out.push_back(d.get());
    return out;
}

network_top::~network_top() = default;

void network_top::attach_hooks(network_observer* o, std::uint32_t hooks) {
    global_observers_.push_back({o, hooks});
    connect_observers();
}

void network_top::attach_hooks(network_observer* o, std::uint32_t hooks, std::uint16_t device) {
    device_observers_.resize(devices_.size());
    device_observers_.at(device).push_back({o, hooks});
    connect_observers();
}

// Each device reports to nothing (no observer: one pointer test per hook), to its only
// observer directly, or to a hub of the global observers and its own.
void network_top::connect_observers() {
    device_observers_.resize(devices_.size());
    hubs_.assign(devices_.size(), observer_hub{});
    std::vector<network_observer*> target(devices_.size(), nullptr);
    for (std::size_t d = 0; d < devices_.size(); ++d) {
        std::vector<attached> all = global_observers_;
        all.insert(all.end(), device_observers_[d].begin(), device_observers_[d].end());
        if (all.size() == 1) {
            target[d] = all.front().observer;
        } else if (all.size() > 1) {
            for (const attached& a : all) hubs_[d].add(a.observer, a.hooks);
            target[d] = &hubs_[d];
        }
        devices_[d]->set_observer(target[d]);
    }
    for (std::size_t k = 0; k < links_.size(); ++k) {
        links_[k]->a_to_b.set_observer(target[link_ends_[k].first.device], link_ends_[k].first);
        links_[k]->b_to_a.set_observer(target[link_ends_[k].second.device], link_ends_[k].second);
        links_[k]->a_to_b.set_receiver(target[link_ends_[k].second.device], link_ends_[k].second);
        links_[k]->b_to_a.set_receiver(target[link_ends_[k].first.device], link_ends_[k].first);
    }
}

std::uint64_t network_top::activations() const {
    std::uint64_t n = 0;
    for (const auto& d : devices_) n += d->activations();
    for (const auto& l : links_) n += l->a_to_b.activations() + l->b_to_a.activations();
    return n;
}

std::uint64_t network_top::frame_hops() const {
    std::uint64_t n = 0;
    for (const auto& d : devices_) n += d->transmissions();
    return n;
}

ps_t network_top::longest_frame_time(std::uint16_t device, std::optional<std::uint16_t> port) const {
    std::uint64_t slowest = 0;
    const auto& ports = names_.devices.at(device).ports;
    for (std::size_t p = 0; p < ports.size(); ++p)
        if ((!port || p == *port) && (slowest == 0 || ports[p].rate_bps < slowest)) slowest = ports[p].rate_bps;
    return slowest == 0 ? 0 : frame_wire_time(max_frame_bytes, slowest);
}

} // namespace tte::cosim
