// Scenario loader: YAML -> typed `scenario`, reporting every problem (loader.h).
//
// The file is read section by section into the typed structs; each reader reports what is
// wrong and carries on, so one run lists every problem. Checks that need several sections
// (routes over links, the TT schedule over routes) run afterwards on what was read
// successfully, so one bad key does not cause a cascade of follow-on errors.
#include "cosim/scenario/loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "cosim/components/component.h"
#include "cosim/scenario/input_check.h"
#include "cosim/scenario/physical_units.h"
#include "cosim/scenario/plant_reader.h"
#include "cosim/scenario/tt_plan.h"
#include "cosim/scenario/units.h"
#include "cosim/scenario/yaml_reader.h"

namespace tte::cosim {

std::string diagnostic::to_string() const {
    std::string out = file;
    if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
    out += ": ";
    // Problems of the document itself (syntax, a key that is not a name) have no key path.
    out += (path.empty() ? std::string("<document>") : path) + ": ";
    return out + message;
}

namespace {

using detail::diagnostics;
using detail::located;
using detail::map_view;

// Above this many TT transmissions per cluster cycle (summed over the hops) the overlap check
// would be too slow — it sorts them, ~0.3 s at the limit; such a schedule is almost certainly a
// mistake (e.g. a 1 us period in a 100 s cycle, or two periods with a huge common multiple).
constexpr std::uint64_t max_tt_transmissions = 1'000'000;
constexpr ps_t default_cluster_cycle = 10 * ps_per_ms;
// Ports of an end system: one, or several for dual/multi-channel SMs (one per CM).
constexpr std::size_t max_end_system_links = 4;
// The PCF membership vector has one bit per SM (as6802.md §3.8).
constexpr std::uint32_t max_sync_masters = 32;
// Completions of the messages for values below scenario_limits' rate bounds.
constexpr const char* frame_rate_limit = "one 64 B frame slot at 1 Gbit/s: no link carries frames that often";
constexpr const char* period_limit = "the shortest period of a scenario (a million activations per simulated second)";

std::string line_of(const located& at) { return "line " + std::to_string(at.key_pos.line); }

bool valid_device_name(const std::string& n) {
    return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    });
}

std::uint64_t lcm_or_zero(std::uint64_t a, std::uint64_t b) {
    const std::uint64_t g = std::gcd(a, b);
    const std::uint64_t k = a / g;
    if (b != 0 && k > static_cast<std::uint64_t>(std::numeric_limits<ps_t>::max()) / b) return 0;   // overflow
    return k * b;
}

// What the loader remembers about a virtual link besides its typed config: where its keys
// are, for messages from checks that run after the whole file is read.
struct vl_source {
    located self;
    std::optional<located> period, route;
    std::vector<located> to_items;                  // aligned with config.to
    std::map<std::string, located> schedule_entry;  // device -> its schedule map
    std::map<std::string, located> schedule_window, schedule_send;
    // Every field, route and schedule entry valid: only such VLs go into the TT plan, so the
    // schedule checks see sound input and add no follow-on errors.
    bool complete = false;
};

struct link_source {
    located self, ends;
};

class scenario_reader {
  public:
    scenario_reader(diagnostics& d, const std::string& file) : d_(d) { s_.file = file; }

    void read(const YAML::Node& root);
    scenario take() { return std::move(s_); }

  private:
    void read_network(const located& at);
    void read_network_settings(const map_view& m);
    void read_devices(const located& at);
    void read_device(const located& at, std::size_t index);
    void read_software_latency(const located& at, software_latency& out);
    void read_links(const located& at);
    void read_link(const located& at);
    void read_link_ends(const located& at, link_config& l);
    void check_end_system_ports();
    void read_virtual_links(const located& at);
    void read_virtual_link(const located& at);
    bool read_vl_id(const map_view& m, virtual_link_config& vl);
    bool read_vl_endpoints(const map_view& m, virtual_link_config& vl, vl_source& src);
    void read_tt_fields(const map_view& m, virtual_link_config& vl, vl_source& src, bool& ok);
    void read_rc_fields(const map_view& m, virtual_link_config& vl, bool& ok);
    void read_schedule(const located& at, virtual_link_config& vl, vl_source& src, bool& ok);
    void read_best_effort(const located& at);
    void read_be_flow(const located& at, const std::set<std::string>& explicit_names, std::set<std::string>& used);
    std::optional<interval_spec> read_interval(const located& at);
    void read_traces(const located& at);
    void read_clock(const located& at);
    void read_clock_walk(const located& at);
    void read_sync(const located& at);
    void read_sync_thresholds(const located& at, sync_thresholds& t, std::uint32_t sms);
    void read_tt_dispatch(const located& at, sync_config& c);
    void check_sync_roles();
    void read_faults(const located& at);
    void read_fault(const located& at);
    void read_nodes(const located& at);
    void read_node(const located& at, node_config& n);
    void read_node_rtos(const located& at, node_config& n);
    void read_node_task(const located& at, const node_config& n, node_task_config& t, bool& ok);
    void read_task_component(const map_view& m, node_task_config& t);
    void read_node_sensors(const located& at, node_config& n);
    void read_node_actuators(const located& at, node_config& n);
    // `name`, `variable` (a plant output a sensor reads, or an input an actuator writes) and
    // `signal` (default: the name) of a sensor or actuator entry.
    void read_io_binding(const map_view& m, bool is_sensor, std::string& name, std::string& variable,
                         std::string& signal);
    // Reports a sensor or actuator name already used on node n; true if it was.
    bool io_name_taken(const located& item, const node_config& n, const std::string& name);
    void read_node_isrs(const located& at, node_config& n);
    bool read_device_refs(const located& at, const node_config& n, bool sensors, std::vector<std::string>& out);
    void check_node_signals(const located& at, const node_config& n);
    bool read_task_vls(const located& at, const node_config& n, bool sends, std::vector<std::uint16_t>& out);
    void check_node_load(const located& tasks_at, const node_config& n);

    // Cross-section checks.
    bool derive_routes(virtual_link_config& vl, vl_source& src);
    bool read_given_routes(virtual_link_config& vl, vl_source& src);
    bool check_route(const located& at, const std::vector<std::pair<std::string, located>>& path,
                     const virtual_link_config& vl, const std::set<std::string>& destinations);
    bool check_route_tree(const std::vector<std::vector<std::pair<std::string, located>>>& paths);
    bool check_schedule_devices(const virtual_link_config& vl, const vl_source& src);
    void resolve_cycles();
    void check_tt_schedule();
    bool check_tt_hops(const tt_vl_plan& p, const virtual_link_config& vl, const vl_source& src);

    // Helpers over what has been read.
    const device_config* device(const std::string& name) const { return s_.find_device(name); }
    bool is_end_system(const std::string& name) const {
        const device_config* dv = device(name);
        return dv && dv->kind == device_kind::end_system;
    }
    const link_config* link_between(const std::string& a, const std::string& b) const;
    std::vector<std::string> neighbours(const std::string& name) const;
    // Per device, its links in file order (peer, index into links); rebuilt when the number
    // of links has changed. Paths of thousands of VLs over a thousand links ask often.
    struct adjacent {
        std::string peer;
        std::size_t link;
    };
    const std::vector<adjacent>& adjacency(const std::string& name) const;
    mutable std::unordered_map<std::string, std::vector<adjacent>> adjacency_;
    mutable std::size_t adjacency_links_ = std::numeric_limits<std::size_t>::max();
    bool has_link(const std::string& name) const { return !neighbours(name).empty(); }
    // Shortest path over links (BFS in file order); only switches forward.
    std::optional<std::vector<std::string>> shortest_path(const std::string& from, const std::string& to) const;
    bool known_device(const std::pair<std::string, located>& name, const std::string& role);

    diagnostics& d_;
    scenario s_;
    std::optional<located> integration_cycle_, cluster_cycle_;   // where they are, if given
    bool precision_bad_ = false;                       // network.precision given but unreadable
    std::optional<located> sync_;                      // network.sync, if given
    std::map<std::string, located> sync_role_at_;      // device name -> its `sync:` value, if given
    std::map<std::string, located> device_names_;      // name -> where it is defined
    std::map<std::string, located> mac_at_;            // device name -> its `mac:` value, if given
    std::map<std::uint16_t, std::size_t> ct_ids_;      // CT-ID -> virtual_links index
    std::vector<link_source> link_sources_;            // aligned with s_.network.links
    std::vector<vl_source> vl_sources_;                // aligned with s_.network.virtual_links
    std::set<std::string> rejected_devices_;           // sensors/actuators of the current node with errors
    std::set<std::string> rejected_nodes_;             // nodes with errors (not in s_.nodes)
};

// ---------------------------------------------------------------- top level

void scenario_reader::read(const YAML::Node& root) {
    // The root's own position (after any leading comments); line 1 for an empty document.
    const source_pos root_pos = detail::pos_of(root).line > 0 ? detail::pos_of(root) : source_pos{1, 1};
    const located top{root, "", root_pos, root_pos};
    if (root.IsNull() || !root.IsDefined()) {
        d_.error(top, "the scenario is empty: expected a map with name, duration and network");
        return;
    }
    const map_view m(d_, top, {"name", "duration", "seed", "network", "nodes", "plant", "traces", "faults"},
                     "a map of scenario keys");
    if (!m.valid()) return;
    if (auto v = m.require("name"); v)
        if (auto n = detail::read_name(d_, *v)) s_.name = *n;
    if (auto v = m.require("duration"); v) {
        if (auto t = detail::read_positive_time(d_, *v)) {
            if (*t > scenario_limits::max_duration)
                d_.error(*v, "duration " + format_time(*t) + " is longer than the longest run, 30 days (" +
                                 format_time(scenario_limits::max_duration) +
                                 "): local clock times must stay within 64-bit picoseconds");
            else s_.duration = *t;
        }
    }
    if (auto v = m.get("seed"))
        if (auto n = detail::read_integer(d_, *v, 0, std::numeric_limits<std::uint64_t>::max())) s_.seed = *n;
    if (auto v = m.require("network")) read_network(*v);
    if (auto v = m.get("faults")) read_faults(*v);
    if (auto v = m.get("plant")) detail::read_plant(d_, *v, s_.plant);
    if (auto v = m.get("nodes")) read_nodes(*v);
    if (auto v = m.get("traces")) read_traces(*v);
}

// ---------------------------------------------------------------- network

void scenario_reader::read_network(const located& at) {
    const map_view m(d_, at,
                     {"rate", "ct_marker", "ct_mask", "integration_cycle", "cluster_cycle", "precision",
                      "switch_latency", "policy", "timely_block_margin", "be_queue", "rc_queue", "devices", "links",
                      "virtual_links", "best_effort", "clock", "sync"},
                     "a map of network keys");
    if (!m.valid()) return;
    read_network_settings(m);
    if (auto v = m.get("clock")) read_clock(*v);
    sync_ = m.get("sync");
    // Order matters: devices before links (ends), links before routes and BE flows.
    if (auto v = m.require("devices")) read_devices(*v);
    if (auto v = m.require("links")) read_links(*v);
    check_end_system_ports();
    if (auto v = m.get("virtual_links")) read_virtual_links(*v);
    resolve_cycles();
    check_tt_schedule();
    // After the devices (roles), links (CM neighbours), VLs (CT-IDs) and cycles.
    if (sync_) read_sync(*sync_);
    check_sync_roles();
    if (auto v = m.get("best_effort")) read_best_effort(*v);
}

const std::vector<std::string> policy_names{"timely_block", "shuffling", "preemption"};

void scenario_reader::read_network_settings(const map_view& m) {
    network_config& n = s_.network;
    if (auto v = m.get("rate"))
        if (auto r = detail::read_rate(d_, *v)) n.rate_bps = *r;
    if (auto v = m.get("ct_marker"))
        if (auto x = detail::read_integer(d_, *v, 0, 0xffffffff)) n.ct.marker = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("ct_mask"))
        if (auto x = detail::read_integer(d_, *v, 0, 0xffffffff)) n.ct.mask = static_cast<std::uint32_t>(*x);
    if ((integration_cycle_ = m.get("integration_cycle")))
        if (auto t = detail::read_positive_time(d_, *integration_cycle_)) n.integration_cycle = *t;
    if ((cluster_cycle_ = m.get("cluster_cycle")))
        if (auto t = detail::read_positive_time(d_, *cluster_cycle_)) n.cluster_cycle = *t;
    if (auto v = m.get("precision")) {
        if (auto t = detail::read_time(d_, *v)) n.precision = *t;
        else precision_bad_ = true;
    }
    if (auto v = m.get("switch_latency"))
        if (auto t = detail::read_time(d_, *v)) n.switch_latency = *t;
    if (auto v = m.get("policy"))
        if (auto p = detail::read_choice(d_, *v, policy_names)) n.policy = static_cast<egress_policy>(*p);
    if (auto v = m.get("timely_block_margin"))
        if (auto t = detail::read_time(d_, *v)) n.timely_block_margin = *t;
    if (auto v = m.get("be_queue"))
        if (auto x = detail::read_integer(d_, *v, 1, 0xffffffff)) n.be_queue_frames = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("rc_queue"))
        if (auto x = detail::read_integer(d_, *v, 1, 0xffffffff)) n.rc_queue_frames = static_cast<std::uint32_t>(*x);
}

// ---------------------------------------------------------------- devices

void scenario_reader::read_devices(const located& at) {
    const auto items = detail::read_list(d_, at, "a list of devices");
    if (!items) return;
    if (items->empty()) d_.error(at, "a network needs at least one device");
    for (std::size_t i = 0; i < items->size(); ++i) read_device((*items)[i], i);

    // SM bit index = position among the SMs in list order.
    std::uint32_t sms = 0;
    for (device_config& dv : s_.network.devices) {
        if (dv.sync != sync_role_kind::sm) continue;
        if (sms == max_sync_masters)
            d_.error(sync_role_at_.at(dv.name), "more than " + std::to_string(max_sync_masters) + " SMs ('" + dv.name +
                                                    "' is number " + std::to_string(max_sync_masters + 1) +
                                                    "): the PCF membership vector has 32 bits");
        if (sms < max_sync_masters) dv.sm_bit = sms;
        ++sms;
    }

    // MACs must be unique: frames are addressed (and BE switches learn) by MAC.
    std::map<mac_address, const device_config*> macs;
    for (const device_config& dv : s_.network.devices) {
        auto [it, fresh] = macs.emplace(dv.mac, &dv);
        if (fresh) continue;
        const auto mac = mac_at_.find(dv.name);
        d_.error(mac != mac_at_.end() ? mac->second : device_names_.at(dv.name),
                 "device '" + dv.name + "' has the same MAC " + dv.mac.to_string() + " as '" + it->second->name + "'");
    }
}

const std::vector<std::string> kind_names{"end_system", "switch"};
const std::vector<std::string> forwarding_names{"learning", "static"};
const std::vector<std::string> sync_role_names{"SM", "CM", "SC"};

void scenario_reader::read_device(const located& at, std::size_t index) {
    const map_view m(d_, at,
                     {"name", "kind", "mac", "latency", "policy", "margin", "forwarding", "be_queue", "rc_queue", "sync",
                      "drift", "power_on", "software_latency"},
                     "a device map, e.g. { name: node1, kind: end_system }");
    if (!m.valid()) return;
    const network_config& n = s_.network;
    device_config dv;
    dv.pos = at.pos;
    dv.mac = mac_address::from_u64(0x0A0000000000ULL + index + 1);
    dv.technology_latency = n.switch_latency;
    dv.policy = n.policy;
    dv.timely_block_margin = n.timely_block_margin;
    dv.be_queue_frames = n.be_queue_frames;
    dv.rc_queue_frames = n.rc_queue_frames;

    bool name_ok = false, kind_ok = false;
    const std::optional<located> name_at = m.require("name");
    if (name_at)
        if (auto name = detail::read_name(d_, *name_at)) {
            dv.name = *name;
            if (!valid_device_name(dv.name))
                d_.error(*name_at, "device name '" + dv.name + "' may only contain letters, digits, '_' and '-'");
            else if (auto first = device_names_.find(dv.name); first != device_names_.end())
                d_.error(*name_at, "duplicate device name '" + dv.name + "' (first at " + line_of(first->second) + ")");
            else name_ok = true;
        }
    if (auto kind_at = m.require("kind"))
        if (auto k = detail::read_choice(d_, *kind_at, kind_names)) {
            dv.kind = *k == 0 ? device_kind::end_system : device_kind::switch_device;
            kind_ok = true;
        }
    const bool is_switch = kind_ok && dv.kind == device_kind::switch_device;
    const bool is_es = kind_ok && dv.kind == device_kind::end_system;

    if (auto v = m.get("mac")) {
        mac_at_.emplace(dv.name, *v);
        if (auto text = detail::read_scalar(d_, *v, "a MAC address, e.g. 0A-00-00-00-00-01")) {
            if (auto mac = mac_address::parse(*text); !mac)
                d_.error(*v, "'" + *text + "' is not a MAC address (expected six hex bytes, e.g. 0A-00-00-00-00-01)");
            else if (mac->is_multicast())
                d_.error(*v, "a device MAC must be unicast (bit 0 of the first byte clear), got " + *text);
            else dv.mac = *mac;
        }
    }
    // Switch-only settings on an end system are almost certainly a mix-up.
    for (const char* key : {"latency", "forwarding"})
        if (auto v = m.get(key); v && is_es)
            d_.error(v->key_pos, v->path, std::string("'") + key + "' applies to switches only");
    if (auto v = m.get("software_latency")) {
        if (is_switch)
            d_.error(v->key_pos, v->path,
                     "'software_latency' applies to end systems only (a switch has 'latency', its technology latency)");
        else read_software_latency(*v, dv.host_latency);
    }
    if (auto v = m.get("latency"); v && is_switch)
        if (auto t = detail::read_time(d_, *v)) dv.technology_latency = *t;
    if (auto v = m.get("forwarding"); v && is_switch)
        if (auto f = detail::read_choice(d_, *v, forwarding_names))
            dv.forwarding = *f == 0 ? be_forwarding::learning : be_forwarding::static_tables;
    if (auto v = m.get("policy"))
        if (auto p = detail::read_choice(d_, *v, policy_names)) dv.policy = static_cast<egress_policy>(*p);
    if (auto v = m.get("margin"))
        if (auto t = detail::read_time(d_, *v)) dv.timely_block_margin = *t;
    if (auto v = m.get("be_queue"))
        if (auto x = detail::read_integer(d_, *v, 1, 0xffffffff)) dv.be_queue_frames = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("rc_queue"))
        if (auto x = detail::read_integer(d_, *v, 1, 0xffffffff)) dv.rc_queue_frames = static_cast<std::uint32_t>(*x);
    // Synchronisation role: SM and SC are end systems, CM a switch.
    const std::optional<located> sync_at = m.get("sync");
    if (sync_at)
        if (auto r = detail::read_choice(d_, *sync_at, sync_role_names); r && kind_ok) {
            const sync_role_kind role = *r == 0 ? sync_role_kind::sm : *r == 1 ? sync_role_kind::cm : sync_role_kind::sc;
            if (role == sync_role_kind::cm && is_es)
                d_.error(*sync_at, "sync role CM applies to switches only, '" + dv.name + "' is an end system");
            else if (role != sync_role_kind::cm && is_switch)
                d_.error(*sync_at, std::string("sync role ") + to_string(role) + " applies to end systems only, '" +
                                       dv.name + "' is a switch");
            else dv.sync = role;
        }
    if (auto v = m.get("drift"))
        if (auto p = detail::read_ppm(d_, *v, true)) dv.drift_ppm = *p;
    if (auto v = m.get("power_on"))
        if (auto t = detail::read_time(d_, *v)) {
            if (s_.duration > 0 && *t >= s_.duration)
                d_.error(*v, "power_on " + format_time(*t) + " must be before the end of the simulation (duration " +
                                 format_time(s_.duration) + ")");
            else dv.power_on = *t;
        }
    // A device with a bad name or kind is left out (references to it then read "unknown
    // device"); one with other bad fields stays, so that its links and VLs are still checked.
    if (name_ok && kind_ok) {
        device_names_.emplace(dv.name, *name_at);
        if (sync_at) sync_role_at_.emplace(dv.name, *sync_at);
        s_.network.devices.push_back(std::move(dv));
    }
}

// `software_latency: { base, per_byte, steps: [{ above, add }], classes }` of an end system
// (ttethernet/core/software_latency.h). Steps must be given in increasing `above`, so that a
// profile reads as a table; an unusable profile is left out whole (no partial profile).
void scenario_reader::read_software_latency(const located& at, software_latency& out) {
    const map_view m(d_, at, {"base", "per_byte", "steps", "classes"},
                     "a map, e.g. { base: 40 us, per_byte: 0 ns, steps: [{ above: 123 B, add: 90 us }] }");
    if (!m.valid()) return;
    const std::size_t errors = d_.count();
    software_latency p;
    if (auto v = m.get("base"))
        if (auto t = detail::read_time(d_, *v)) p.base = *t;
    // A time per byte ("80 ns" means 80 ns more for each byte of the frame).
    if (auto v = m.get("per_byte"))
        if (auto t = detail::read_time(d_, *v)) p.per_byte = *t;
    if (auto v = m.get("steps"))
        if (auto items = detail::read_list(d_, *v, "a list of steps, e.g. [{ above: 123 B, add: 90 us }]"))
            for (const located& item : *items) {
                const map_view sm(d_, item, {"above", "add"}, "a step map, e.g. { above: 123 B, add: 90 us }");
                if (!sm.valid()) continue;
                software_latency::step st;
                bool ok = true;
                if (auto a = sm.require("above")) {
                    if (auto n = detail::read_size(d_, *a)) {
                        if (*n >= max_frame_bytes) {
                            d_.error(*a, "a step above " + std::to_string(*n) + " B never applies (frames are at most " +
                                             std::to_string(max_frame_bytes) + " B)");
                            ok = false;
                        } else if (!p.steps.empty() && *n <= p.steps.back().above) {
                            d_.error(*a, "steps must be in increasing 'above' order: " + std::to_string(*n) +
                                             " B after " + std::to_string(p.steps.back().above) + " B");
                            ok = false;
                        } else {
                            st.above = static_cast<std::uint32_t>(*n);
                        }
                    } else ok = false;
                } else ok = false;
                if (auto a = sm.require("add")) {
                    if (auto t = detail::read_time(d_, *a)) st.add = *t;
                    else ok = false;
                } else ok = false;
                if (ok) p.steps.push_back(st);
            }
    if (auto v = m.get("classes")) {
        p.classes = {false, false, false};
        if (auto names = detail::read_names(d_, *v)) {
            if (names->empty()) d_.error(*v, "'classes' needs at least one of TT, RC, BE");
            for (const auto& [name, where] : *names) {
                const std::vector<std::string> cls{"TT", "RC", "BE"};
                const auto i = std::find(cls.begin(), cls.end(), name) - cls.begin();
                if (i == static_cast<long>(cls.size()))
                    d_.error(where, "unknown traffic class '" + name + "' (expected TT, RC or BE)");
                else if (p.classes[static_cast<std::size_t>(i)])
                    d_.error(where, "traffic class '" + name + "' listed twice");
                else p.classes[static_cast<std::size_t>(i)] = true;
            }
        }
    }
    if (d_.count() == errors) out = p;
}

// ---------------------------------------------------------------- links

const std::vector<scenario_reader::adjacent>& scenario_reader::adjacency(const std::string& name) const {
    const auto& links = s_.network.links;
    if (adjacency_links_ != links.size()) {
        adjacency_.clear();
        for (std::size_t i = 0; i < links.size(); ++i) {
            adjacency_[links[i].a].push_back({links[i].b, i});
            if (links[i].b != links[i].a) adjacency_[links[i].b].push_back({links[i].a, i});
        }
        adjacency_links_ = links.size();
    }
    static const std::vector<adjacent> none;
    const auto it = adjacency_.find(name);
    return it == adjacency_.end() ? none : it->second;
}

const link_config* scenario_reader::link_between(const std::string& a, const std::string& b) const {
    for (const adjacent& x : adjacency(a))
        if (x.peer == b) return &s_.network.links[x.link];
    return nullptr;
}

std::vector<std::string> scenario_reader::neighbours(const std::string& name) const {
    std::vector<std::string> out;
    for (const adjacent& x : adjacency(name)) out.push_back(x.peer);
    return out;
}

bool scenario_reader::known_device(const std::pair<std::string, located>& name, const std::string& role) {
    if (device(name.first)) return true;
    d_.error(name.second, std::string("unknown device '") + name.first + "'" + role);
    return false;
}

void scenario_reader::read_links(const located& at) {
    const auto items = detail::read_list(d_, at, "a list of links");
    if (!items) return;
    for (const located& item : *items) read_link(item);
}

void scenario_reader::read_link(const located& at) {
    const map_view m(d_, at, {"ends", "length", "delay", "rate"}, "a link map, e.g. { ends: [node1, switch1], length: 20 m }");
    if (!m.valid()) return;
    link_config l;
    l.pos = at.pos;
    l.rate_bps = s_.network.rate_bps;

    const auto ends_at = m.require("ends");
    if (ends_at) read_link_ends(*ends_at, l);

    const auto length = m.get("length");
    const auto delay = m.get("delay");
    if (length && delay)
        d_.error(delay->key_pos, delay->path, "give either 'length' or 'delay', not both");
    else if (!length && !delay)
        d_.error(at, "missing 'length' (e.g. 20 m) or 'delay' (e.g. 100 ns)");
    else if (length) {
        if (auto p = detail::read_length(d_, *length)) l.propagation = *p;
    } else if (auto p = detail::read_time(d_, *delay)) l.propagation = *p;

    if (auto v = m.get("rate"))
        if (auto r = detail::read_rate(d_, *v)) l.rate_bps = *r;
    // A link with bad ends is left out, so that it creates no follow-on errors; one with only
    // a bad length keeps its topology role (its timing is never used: the file has errors).
    if (!l.a.empty()) {
        s_.network.links.push_back(l);
        link_sources_.push_back({at, *ends_at});
    }
}

// Fills l.a and l.b if `ends` names two distinct known devices not linked yet.
void scenario_reader::read_link_ends(const located& at, link_config& l) {
    const auto ends = detail::read_list(d_, at, "a list of the two device names [a, b]");
    if (!ends) return;
    if (ends->size() != 2) {
        d_.error(at, "a link has exactly two ends, got " + std::to_string(ends->size()));
        return;
    }
    std::vector<std::string> names;
    for (const located& e : *ends)
        if (auto n = detail::read_name(d_, e); n && known_device({*n, e}, "")) names.push_back(*n);
    if (names.size() != 2) return;
    if (names[0] == names[1]) {
        d_.error(at, "a link between '" + names[0] + "' and itself");
    } else if (const link_config* first = link_between(names[0], names[1])) {
        const auto i = static_cast<std::size_t>(first - s_.network.links.data());
        d_.error(at, "duplicate link between '" + names[0] + "' and '" + names[1] + "' (first at " +
                         line_of(link_sources_[i].self) + ")");
    } else {
        l.a = names[0];
        l.b = names[1];
    }
}

// An end system has one port per link: at least one, at most max_end_system_links (several
// for SMs with one channel per CM).
void scenario_reader::check_end_system_ports() {
    for (const device_config& dv : s_.network.devices) {
        if (dv.kind != device_kind::end_system) continue;
        std::vector<std::size_t> links;
        for (std::size_t i = 0; i < s_.network.links.size(); ++i) {
            const link_config& l = s_.network.links[i];
            if (l.a != dv.name && l.b != dv.name) continue;
            links.push_back(i);
            if (links.size() <= max_end_system_links) continue;
            const std::string other = l.a == dv.name ? l.b : l.a;
            d_.error(link_sources_[i].ends, "end system '" + dv.name + "' has more than " +
                                                std::to_string(max_end_system_links) + " links (this one to '" + other +
                                                "'; the first at " + line_of(link_sources_[links.front()].self) +
                                                "): an end system has at most " +
                                                std::to_string(max_end_system_links) + " ports");
        }
        if (links.empty()) d_.error(device_names_.at(dv.name), "end system '" + dv.name + "' has no link");
    }
}

std::optional<std::vector<std::string>> scenario_reader::shortest_path(const std::string& from,
                                                                      const std::string& to) const {
    std::map<std::string, std::string> parent{{from, ""}};
    std::vector<std::string> queue{from};
    for (std::size_t i = 0; i < queue.size(); ++i) {
        const std::string u = queue[i];
        if (u == to) break;
        if (u != from && !(device(u) && device(u)->kind == device_kind::switch_device)) continue;
        for (const std::string& v : neighbours(u))
            if (parent.emplace(v, u).second) queue.push_back(v);
    }
    if (!parent.count(to)) return std::nullopt;
    std::vector<std::string> path;
    for (std::string v = to; !v.empty(); v = parent[v]) path.push_back(v);
    std::reverse(path.begin(), path.end());
    return path;
}

// ---------------------------------------------------------------- virtual links

void scenario_reader::read_virtual_links(const located& at) {
    const auto items = detail::read_list(d_, at, "a list of virtual links");
    if (!items) return;
    for (const located& item : *items) read_virtual_link(item);
}

const std::vector<std::string> tt_only_keys{"period", "offset", "schedule"};
const std::vector<std::string> rc_only_keys{"bag", "jitter", "interval", "start", "priority"};

void scenario_reader::read_virtual_link(const located& at) {
    const map_view m(d_, at,
                     {"id", "class", "from", "to", "route", "size", "period", "offset", "schedule", "bag", "jitter",
                      "interval", "start", "priority", "signals"},
                     "a virtual link map, e.g. { id: 100, class: TT, from: node1, to: [node2], ... }");
    if (!m.valid()) return;
    virtual_link_config vl;
    vl_source src;
    vl.pos = at.pos;
    src.self = at;

    bool ok = read_vl_id(m, vl);
    std::optional<std::size_t> cls;
    if (auto v = m.require("class")) {
        cls = detail::read_choice(d_, *v, {"TT", "RC"});
        if (cls) vl.cls = *cls == 0 ? traffic_class::tt : traffic_class::rc;
    }
    const bool endpoints = read_vl_endpoints(m, vl, src);
    ok = ok && cls && endpoints;
    if (auto v = m.require("size")) {
        if (auto sz = detail::read_frame_size(d_, *v)) vl.size = *sz;
        else ok = false;
    } else ok = false;

    if (cls) {
        // Keys of the other class are a mistake, not something to ignore.
        const auto& foreign = *cls == 0 ? rc_only_keys : tt_only_keys;
        for (const std::string& key : foreign)
            if (auto v = m.get(key)) {
                d_.error(v->key_pos, v->path,
                         "'" + key + "' applies to " + (*cls == 0 ? "RC" : "TT") + " virtual links only, this one is " +
                             (*cls == 0 ? "TT" : "RC"));
                ok = false;
            }
        if (*cls == 0) read_tt_fields(m, vl, src, ok);
        else read_rc_fields(m, vl, ok);
    }
    if (auto v = m.get("signals")) {
        if (auto names = detail::read_names(d_, *v)) {
            for (const auto& [name, where] : *names) {
                if (std::find(vl.signals.begin(), vl.signals.end(), name) != vl.signals.end()) {
                    d_.error(where, "signal '" + name + "' is listed twice");
                    continue;
                }
                vl.signals.push_back(name);
            }
            // Payload room: the frame minus Ethernet header, ttesim header and FCS, at most 64 B.
            const std::size_t overhead = eth_header_bytes + ttesim_header_bytes + fcs_bytes;
            const std::size_t room = std::min<std::size_t>(64, vl.size > overhead ? vl.size - overhead : 0);
            if (vl.size > 0 && vl.signals.size() * 8 > room)
                d_.error(*v, std::to_string(vl.signals.size()) + " signals need " + std::to_string(vl.signals.size() * 8) +
                                 " B of payload but a " + std::to_string(vl.size) + " B frame carries " +
                                 std::to_string(room) + " B (size - " + std::to_string(overhead) +
                                 " B of headers, at most 64 B)");
        }
    }
    // Routes need only a valid source and destinations: check them even when other fields
    // are bad, now that the links are known.
    src.route = m.get("route");
    const bool routes = endpoints && derive_routes(vl, src);
    const bool schedule = routes && check_schedule_devices(vl, src);
    src.complete = ok && routes && schedule;
    s_.network.virtual_links.push_back(std::move(vl));
    vl_sources_.push_back(std::move(src));
}

bool scenario_reader::read_vl_id(const map_view& m, virtual_link_config& vl) {
    const auto v = m.require("id");
    if (!v) return false;
    const auto id = detail::read_integer(d_, *v, 0, 0xffff);
    if (!id) return false;
    vl.id = static_cast<std::uint16_t>(*id);
    if (auto first = ct_ids_.find(vl.id); first != ct_ids_.end()) {
        d_.error(*v, "duplicate CT-ID " + std::to_string(vl.id) + " (first at " +
                         line_of(vl_sources_[first->second].self) + ")");
        return false;
    }
    ct_ids_.emplace(vl.id, s_.network.virtual_links.size());
    return true;
}

// `from`: one end system; `to`: one or more other end systems, each once.
bool scenario_reader::read_vl_endpoints(const map_view& m, virtual_link_config& vl, vl_source& src) {
    bool ok = false;
    if (auto v = m.require("from"))
        if (auto n = detail::read_name(d_, *v); n && known_device({*n, *v}, " in 'from'")) {
            vl.from = *n;
            ok = is_end_system(*n);
            if (!ok) d_.error(*v, "the source of a virtual link must be an end system, '" + *n + "' is a switch");
        }
    const auto v = m.require("to");
    if (!v) return false;
    bool all_good = true;
    const auto names = detail::read_names(d_, *v, &all_good);
    if (!names) return false;
    ok = ok && all_good;
    for (const auto& name : *names) {
        if (!known_device(name, " in 'to'")) {
            ok = false;
        } else if (!is_end_system(name.first)) {
            d_.error(name.second, "a destination must be an end system, '" + name.first + "' is a switch");
            ok = false;
        } else if (name.first == vl.from) {
            d_.error(name.second, "'" + name.first + "' is the source of this virtual link");
            ok = false;
        } else if (std::find(vl.to.begin(), vl.to.end(), name.first) != vl.to.end()) {
            d_.error(name.second, "destination '" + name.first + "' is listed twice");
            ok = false;
        } else {
            vl.to.push_back(name.first);
            src.to_items.push_back(name.second);
        }
    }
    return ok;
}

void scenario_reader::read_tt_fields(const map_view& m, virtual_link_config& vl, vl_source& src, bool& ok) {
    if ((src.period = m.require("period"))) {
        if (auto t = detail::read_positive_time(d_, *src.period)) vl.period = *t;
        else ok = false;
    } else ok = false;
    if (auto v = m.get("offset")) {
        if (auto t = detail::read_time(d_, *v)) {
            vl.offset = *t;
            if (vl.period > 0 && vl.offset >= vl.period) {
                d_.error(*v, "offset " + format_time(vl.offset) + " must be less than the period " + format_time(vl.period));
                ok = false;
            }
        } else ok = false;
    }
    if (auto v = m.get("schedule")) read_schedule(*v, vl, src, ok);
}

void scenario_reader::read_rc_fields(const map_view& m, virtual_link_config& vl, bool& ok) {
    if (auto v = m.require("bag")) {
        if (auto t = detail::read_time_at_least(d_, *v, scenario_limits::min_frame_interval, frame_rate_limit)) vl.bag = *t;
        else ok = false;
    } else ok = false;
    if (const auto jitter_at = m.get("jitter")) {
        if (auto t = detail::read_time(d_, *jitter_at)) {
            vl.jitter = *t;
            if (vl.bag > 0 && vl.jitter >= vl.bag) {
                d_.error(*jitter_at, "jitter " + format_time(vl.jitter) + " must be less than the BAG " + format_time(vl.bag));
                ok = false;
            }
        } else ok = false;
    }
    vl.interval = vl.bag;
    if (auto v = m.get("interval")) {
        if (auto t = detail::read_time_at_least(d_, *v, scenario_limits::min_frame_interval, frame_rate_limit))
            vl.interval = *t;
        else ok = false;
    }
    if (auto v = m.get("start")) {
        if (auto t = detail::read_time(d_, *v)) vl.start = *t;
        else ok = false;
    }
    if (auto v = m.get("priority")) {
        if (auto p = detail::read_integer(d_, *v, 0, 7)) vl.priority = static_cast<std::uint8_t>(*p);
        else ok = false;
    }
}

// schedule: { device: { window: [start, end], send: t }, ... }. Device names are keys here,
// so the map is walked directly rather than through a map_view of fixed keys.
void scenario_reader::read_schedule(const located& at, virtual_link_config& vl, vl_source& src, bool& ok) {
    if (!at.node.IsMap()) {
        d_.error(at, "expected a map from device name to { window: [start, end], send: time }, got " +
                         detail::node_kind(at.node));
        ok = false;
        return;
    }
    for (const auto& kv : at.node) {
        const source_pos key_pos = detail::pos_of(kv.first);
        if (!kv.first.IsScalar()) {
            d_.error(key_pos, at.path, "expected a device name as key, got " + detail::node_kind(kv.first));
            ok = false;
            continue;
        }
        const std::string name = kv.first.Scalar();
        const std::string path = detail::child_path(at.path, name);
        const source_pos value_pos = detail::pos_of(kv.second);
        const located entry{kv.second, path, kv.second.IsNull() || value_pos.line == 0 ? key_pos : value_pos, key_pos};
        if (src.schedule_entry.count(name)) {
            d_.error(key_pos, path, "duplicate key '" + name + "' (first at " + line_of(src.schedule_entry.at(name)) + ")");
            ok = false;
            continue;
        }
        src.schedule_entry.emplace(name, entry);
        if (!device(name)) {
            d_.error(key_pos, path, "unknown device '" + name + "' in the schedule");
            ok = false;
        }
        const map_view m(d_, entry, {"window", "send"}, "a map { window: [start, end], send: time }");
        if (!m.valid()) {
            ok = false;
            continue;
        }
        tt_hop_override o;
        o.pos = entry.pos;
        if (auto w = m.get("window")) {
            src.schedule_window.emplace(name, *w);
            const auto bounds = detail::read_list(d_, *w, "a window [start, end]");
            if (bounds && bounds->size() != 2) {
                d_.error(*w, "a window is [start, end], got " + std::to_string(bounds->size()) + " values");
                ok = false;
            } else if (bounds) {
                const auto start = detail::read_time(d_, (*bounds)[0]);
                const auto end = detail::read_time(d_, (*bounds)[1]);
                if (start && end && *start > *end) {
                    d_.error(*w, "the window starts (" + format_time_us(*start) + ") after it ends (" + format_time_us(*end) + ")");
                    ok = false;
                } else if (start && end) {
                    o.window_start = *start;
                    o.window_end = *end;
                } else ok = false;
            } else ok = false;
        }
        if (auto t = m.get("send")) {
            src.schedule_send.emplace(name, *t);
            if (is_end_system(name)) {
                d_.error(t->key_pos, t->path,
                         "'send' applies to switches only ('" + name + "' is an end system, it only receives)");
                ok = false;
            } else if (auto v = detail::read_time(d_, *t)) o.send = *v;
            else ok = false;
        }
        if (!m.get("window") && !m.get("send")) {
            d_.error(entry, "expected 'window' and/or 'send'");
            ok = false;
        }
        vl.schedule[name] = o;
    }
}

// ---------------------------------------------------------------- routes

// The given routes, checked, or the shortest path to each destination.
bool scenario_reader::derive_routes(virtual_link_config& vl, vl_source& src) {
    if (src.route) return read_given_routes(vl, src);
    bool ok = true;
    for (std::size_t i = 0; i < vl.to.size(); ++i) {
        auto path = shortest_path(vl.from, vl.to[i]);
        if (!path) {
            // An end system without a link has been reported as such; do not say it again.
            if (has_link(vl.from) && has_link(vl.to[i]))
                d_.error(src.to_items[i], "destination '" + vl.to[i] + "' is unreachable from '" + vl.from + "'");
            ok = false;
            continue;
        }
        vl.routes.push_back(std::move(*path));
    }
    return ok;
}

bool scenario_reader::read_given_routes(virtual_link_config& vl, vl_source& src) {
    const located& at = *src.route;
    if (!at.node.IsSequence() || at.node.size() == 0) {
        d_.error(at, "expected a route: a list of device names, or a list of such lists (one per destination), got " +
                         (at.node.IsSequence() ? std::string("an empty list") : detail::node_kind(at.node)));
        return false;
    }
    // One path [a, b, c], or a list of paths [[a, b, c], [a, b, d]].
    std::vector<located> path_nodes;
    if ((*at.node.begin()).IsSequence()) path_nodes = *detail::read_list(d_, at);
    else path_nodes.push_back(at);

    const std::set<std::string> destinations(vl.to.begin(), vl.to.end());
    std::vector<std::vector<std::pair<std::string, located>>> paths;
    bool ok = true;
    for (const located& p : path_nodes) {
        const auto items = detail::read_list(d_, p, "a route: a list of device names");
        if (!items) {
            ok = false;
            continue;
        }
        std::vector<std::pair<std::string, located>> path;
        bool names_ok = true;
        for (const located& item : *items) {
            auto n = detail::read_name(d_, item);
            if (n && known_device({*n, item}, " in the route")) path.emplace_back(*n, item);
            else names_ok = false;
        }
        if (!names_ok || !check_route(p, path, vl, destinations)) {
            ok = false;
            continue;
        }
        paths.push_back(std::move(path));
    }
    if (!ok) return false;

    // Exactly one path per destination, stored in `to` order.
    std::map<std::string, std::size_t> by_destination;
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const auto& last = paths[i].back();
        if (!by_destination.emplace(last.first, i).second) {
            d_.error(last.second, "a second route to '" + last.first + "'");
            ok = false;
        }
    }
    for (const std::string& dest : vl.to)
        if (!by_destination.count(dest)) {
            d_.error(at, "destination '" + dest + "' has no route");
            ok = false;
        }
    if (!ok || !check_route_tree(paths)) return false;
    for (const std::string& dest : vl.to) {
        std::vector<std::string> names;
        for (const auto& step : paths[by_destination[dest]]) names.push_back(step.first);
        vl.routes.push_back(std::move(names));
    }
    return true;
}

// A route is a path of links from the source to one destination through switches only.
bool scenario_reader::check_route(const located& at, const std::vector<std::pair<std::string, located>>& path,
                                  const virtual_link_config& vl, const std::set<std::string>& destinations) {
    if (path.size() < 2) {
        d_.error(at, "a route needs at least the source and a destination");
        return false;
    }
    bool ok = true;
    if (path.front().first != vl.from) {
        d_.error(path.front().second,
                 "the route starts at '" + path.front().first + "', not at the source '" + vl.from + "'");
        ok = false;
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < path.size(); ++i) {
        const auto& [name, where] = path[i];
        if (!seen.insert(name).second) {
            d_.error(where, "device '" + name + "' appears twice in the route");
            ok = false;
        }
        if (i > 0 && !link_between(path[i - 1].first, name)) {
            d_.error(where, "no link between '" + path[i - 1].first + "' and '" + name + "'");
            ok = false;
        }
        if (i > 0 && i + 1 < path.size() && is_end_system(name)) {
            d_.error(where, "end system '" + name + "' cannot forward: only switches can be inside a route");
            ok = false;
        }
    }
    if (!destinations.count(path.back().first)) {
        d_.error(path.back().second,
                 "the route ends at '" + path.back().first + "', which is not a destination of this virtual link");
        ok = false;
    }
    return ok;
}

// A multicast VL's routes must form a tree: a device that received the frame from two
// neighbours would forward it twice.
bool scenario_reader::check_route_tree(const std::vector<std::vector<std::pair<std::string, located>>>& paths) {
    std::map<std::string, std::string> predecessor;
    bool ok = true;
    for (const auto& path : paths)
        for (std::size_t i = 1; i < path.size(); ++i) {
            auto [it, fresh] = predecessor.emplace(path[i].first, path[i - 1].first);
            if (!fresh && it->second != path[i - 1].first) {
                d_.error(path[i].second, "'" + path[i].first + "' is reached from both '" + it->second + "' and '" +
                                             path[i - 1].first + "': the routes of a virtual link must form a tree");
                ok = false;
            }
        }
    return ok;
}

// Schedule entries name receiving devices of this VL: on its routes, not the source
// (whose send time is `offset`), and only switches forward (`send`).
bool scenario_reader::check_schedule_devices(const virtual_link_config& vl, const vl_source& src) {
    bool ok = true;
    std::set<std::string> on_route;
    for (const auto& r : vl.routes) on_route.insert(r.begin() + 1, r.end());
    for (const auto& [name, entry] : src.schedule_entry) {
        const device_config* dv = device(name);
        if (!dv) continue;   // reported while reading
        if (name == vl.from) {
            d_.error(entry.key_pos, entry.path,
                     "'" + name + "' is the source: its send time is the VL's 'offset', it has no schedule entry");
            ok = false;
        } else if (!on_route.count(name)) {
            d_.error(entry.key_pos, entry.path, "'" + name + "' is not on the route of this virtual link");
            ok = false;
        }
    }
    return ok;
}

// ---------------------------------------------------------------- cycles and TT schedule

// cluster_cycle: given, or the lcm of the TT periods; every period must divide it.
// integration_cycle: given, or the cluster cycle; it must divide the cluster cycle.
void scenario_reader::resolve_cycles() {
    network_config& n = s_.network;
    if (cluster_cycle_ && n.cluster_cycle == 0) return;   // given but invalid: reported already
    const bool derive = n.cluster_cycle == 0;
    std::uint64_t lcm = 1;
    bool any_period = false;
    for (std::size_t i = 0; i < n.virtual_links.size(); ++i) {
        virtual_link_config& vl = n.virtual_links[i];
        vl_source& src = vl_sources_[i];
        if (vl.cls != traffic_class::tt || vl.period <= 0) continue;
        any_period = true;
        if (derive) {
            if (lcm != 0) {
                lcm = lcm_or_zero(lcm, static_cast<std::uint64_t>(vl.period));
                if (lcm == 0)
                    d_.error(*src.period, "the least common multiple of the TT periods is too large; set "
                                          "network.cluster_cycle");
            }
        } else if (n.cluster_cycle % vl.period != 0) {
            d_.error(*src.period, "period " + format_time(vl.period) + " does not divide the cluster cycle " +
                                      format_time(n.cluster_cycle));
            src.complete = false;
        }
    }
    if (derive) {
        if (any_period) n.cluster_cycle = static_cast<ps_t>(lcm);
        else n.cluster_cycle = n.integration_cycle > 0 ? n.integration_cycle : default_cluster_cycle;
    }
    if (n.cluster_cycle == 0) return;
    if (n.integration_cycle == 0 && !integration_cycle_) n.integration_cycle = n.cluster_cycle;
    else if (n.integration_cycle > 0 && n.cluster_cycle % n.integration_cycle != 0)
        d_.error(*integration_cycle_, "the integration cycle " + format_time(n.integration_cycle) +
                                          " does not divide the cluster cycle " + format_time(n.cluster_cycle));
}

void scenario_reader::check_tt_schedule() {
    if (s_.network.cluster_cycle <= 0) return;
    // Plan only the TT VLs that are fully valid, so that the checks see sound input.
    scenario planned = s_;
    planned.network.virtual_links.clear();
    std::vector<std::size_t> index_of;   // planned VL -> s_ VL index
    for (std::size_t i = 0; i < s_.network.virtual_links.size(); ++i)
        if (s_.network.virtual_links[i].cls == traffic_class::tt && vl_sources_[i].complete) {
            planned.network.virtual_links.push_back(s_.network.virtual_links[i]);
            index_of.push_back(i);
        }
    std::vector<tt_vl_plan> plan;
    {
        std::vector<tt_vl_plan> all = plan_tt(planned);
        std::vector<std::size_t> kept;
        for (std::size_t p = 0; p < all.size(); ++p)
            if (check_tt_hops(all[p], s_.network.virtual_links[index_of[p]], vl_sources_[index_of[p]])) {
                plan.push_back(std::move(all[p]));
                kept.push_back(index_of[p]);
            }
        index_of = std::move(kept);
    }

    const std::uint64_t transmissions = tt_transmissions_per_cluster(planned, plan);
    if (transmissions > max_tt_transmissions) {
        const located& at = cluster_cycle_ ? *cluster_cycle_ : vl_sources_[index_of.front()].self;
        d_.error(at, "the TT schedule has " + std::to_string(transmissions) + " transmissions per cluster cycle of " +
                         format_time(s_.network.cluster_cycle) + " (limit " + std::to_string(max_tt_transmissions) +
                         "): shorten the cluster cycle or lengthen the periods");
        return;
    }
    for (const tt_conflict& c : find_tt_conflicts(planned, plan)) {
        const std::size_t b = index_of[static_cast<std::size_t>(
            std::find_if(plan.begin(), plan.end(), [&](const tt_vl_plan& x) { return x.id == c.vl_b; }) - plan.begin())];
        d_.error(vl_sources_[b].self, "TT VL " + std::to_string(c.vl_a) + " and VL " + std::to_string(c.vl_b) +
                                          " overlap on the egress port of '" + c.device + "' towards '" + c.next +
                                          "' at " + format_time_us(c.at) + " in the cluster cycle of " +
                                          format_time(s_.network.cluster_cycle));
    }
}

// Per-hop sanity of one TT VL's plan. False if the VL collides with itself (it would then
// overlap with everything on its ports, which says nothing more).
bool scenario_reader::check_tt_hops(const tt_vl_plan& p, const virtual_link_config& vl, const vl_source& src) {
    bool slot_reported = false;
    for (const tt_hop_plan& h : p.hops) {
        // The frame must fit in its period on every link, else it collides with itself.
        const ps_t slot = frame_slot_time(p.size, h.rate_bps);
        if (slot > p.period && !slot_reported) {
            d_.error(*src.period, "period " + format_time(p.period) + " is shorter than one " + std::to_string(p.size) +
                                      " B frame slot on the link " + h.device + "-" + h.next + " (" +
                                      format_time(slot) + ")");
            slot_reported = true;
        }
        // Windows of consecutive periods must not overlap, else a frame's period is ambiguous.
        const auto window = src.schedule_window.find(h.next);
        if (h.window_end - h.window_start >= p.period)
            d_.error(window != src.schedule_window.end() ? window->second : *src.period,
                     "the receive window at '" + h.next + "' (" + format_time_us(h.window_start) + " to " +
                         format_time_us(h.window_end) + ") is not shorter than the period " + format_time_us(p.period));
        // A switch cannot send before it has accepted the frame and passed it through.
        const device_config* dv = device(h.next);
        const auto o = vl.schedule.find(h.next);
        if (!dv || dv->kind != device_kind::switch_device || o == vl.schedule.end() || !o->second.send) continue;
        const ps_t earliest = h.window_end + dv->technology_latency;
        if (*o->second.send < earliest)
            d_.error(src.schedule_send.at(h.next),
                     "send " + format_time_us(*o->second.send) + " is earlier than the end of the receive window " +
                         (window != src.schedule_window.end() ? "" : "(derived) ") + format_time_us(h.window_end) +
                         " + the technology latency " + format_time_us(dv->technology_latency) + " = " +
                         format_time_us(earliest));
    }
    return !slot_reported;
}

// ---------------------------------------------------------------- best effort

// The scalar value of `key` in a map node, without any diagnostics.
std::optional<std::string> peek_scalar(const YAML::Node& map, const char* key) {
    if (!map.IsMap()) return std::nullopt;
    for (const auto& kv : map)
        if (kv.first.IsScalar() && kv.first.Scalar() == key && kv.second.IsScalar()) return kv.second.Scalar();
    return std::nullopt;
}

void scenario_reader::read_best_effort(const located& at) {
    const auto items = detail::read_list(d_, at, "a list of best-effort flows");
    if (!items) return;
    // Explicit names are reserved first, so that a default name steps aside for them.
    std::set<std::string> explicit_names;
    for (const located& item : *items)
        if (auto n = peek_scalar(item.node, "name")) explicit_names.insert(*n);
    std::set<std::string> used;
    for (const located& item : *items) read_be_flow(item, explicit_names, used);
}

void scenario_reader::read_be_flow(const located& at, const std::set<std::string>& explicit_names,
                                   std::set<std::string>& used) {
    const map_view m(d_, at, {"name", "from", "to", "size", "interval", "load", "start"},
                     "a best-effort flow map, e.g. { from: node1, to: node2, size: 1518 B, load: 35 % }");
    if (!m.valid()) return;
    be_flow_config f;
    f.pos = at.pos;
    bool ok = true;

    const auto end_system = [&](const char* key, std::string& out) {
        const auto v = m.require(key);
        if (!v) return false;
        const auto n = detail::read_name(d_, *v);
        if (!n || !known_device({*n, *v}, "")) return false;
        if (!is_end_system(*n)) {
            d_.error(*v, "best-effort flows run between end systems, '" + *n + "' is a switch");
            return false;
        }
        out = *n;
        return true;
    };
    const bool from_ok = end_system("from", f.from);
    const bool to_ok = end_system("to", f.to);
    ok = from_ok && to_ok;
    if (ok && f.from == f.to) {
        d_.error(*m.get("to"), "a flow from '" + f.from + "' to itself");
        ok = false;
    } else if (ok && !shortest_path(f.from, f.to)) {
        if (has_link(f.from) && has_link(f.to))
            d_.error(*m.get("to"), "destination '" + f.to + "' is unreachable from '" + f.from + "'");
        ok = false;
    }

    if (auto v = m.get("name")) {
        if (auto n = detail::read_name(d_, *v)) {
            if (!used.insert(*n).second) {
                d_.error(*v, "duplicate best-effort flow name '" + *n + "'");
                ok = false;
            }
            f.name = *n;
        } else ok = false;
    } else if (ok) {
        // Default "<from>-><to>", numbered when several flows share the endpoints.
        const std::string base = f.from + "->" + f.to;
        f.name = base;
        for (int k = 2; explicit_names.count(f.name) || used.count(f.name); ++k) f.name = base + "#" + std::to_string(k);
        used.insert(f.name);
    }

    if (auto v = m.require("size")) {
        if (auto sz = detail::read_frame_size(d_, *v)) f.size = *sz;
        else ok = false;
    } else ok = false;

    const auto interval = m.get("interval");
    const auto load = m.get("load");
    if (interval && load) {
        d_.error(load->key_pos, load->path, "give either 'interval' or 'load', not both");
        ok = false;
    } else if (!interval && !load) {
        d_.error(at, "missing 'interval' (e.g. 1 ms or uniform(200 us, 500 us)) or 'load' (e.g. 35 %)");
        ok = false;
    } else if (interval) {
        if (auto spec = read_interval(*interval)) f.interval = *spec;
        else ok = false;
    } else if (auto ppm = detail::read_percent(d_, *load)) {
        if (*ppm == 0 || *ppm > 1'000'000) {
            d_.error(*load, "load must be in (0, 100] %, got '" + load->node.Scalar() + "'");
            ok = false;
        } else if (from_ok && f.size > 0) {
            // Share of the capacity of the source's link to its first hop (an end system may
            // have several), preamble, SFD and IFG included: 100 % is back-to-back frames.
            // Rounded to the nearest ps.
            const link_config* l = nullptr;
            if (to_ok && f.from != f.to)
                if (const auto path = shortest_path(f.from, f.to)) l = link_between((*path)[0], (*path)[1]);
            if (l) {
                const ps_t slot = frame_slot_time(f.size, l->rate_bps);
                const auto num = static_cast<unsigned __int128>(slot) * 1'000'000 + *ppm / 2;
                const ps_t t = static_cast<ps_t>(num / *ppm);
                f.interval = {t, t};
            }
        }
    } else ok = false;

    if (auto v = m.get("start")) {
        if (auto t = detail::read_time(d_, *v)) f.start = *t;
        else ok = false;
    }
    if (ok) s_.network.best_effort.push_back(std::move(f));
}

// "1 ms" (fixed) or "uniform(200 us, 500 us)" (uniform in [a, b]); must be > 0.
std::optional<interval_spec> scenario_reader::read_interval(const located& at) {
    const auto text = detail::read_scalar(d_, at, "an interval, e.g. '1 ms' or 'uniform(200 us, 500 us)'");
    if (!text) return std::nullopt;
    interval_spec spec;
    const std::string prefix = "uniform(";
    if (text->compare(0, prefix.size(), prefix) == 0) {
        // In a flow map "{ ..., interval: uniform(a, b) }" YAML splits the value at its comma.
        if (text->find(')') == std::string::npos) {
            d_.error(at, "'" + *text + "' is cut at its comma: in a { ... } map, quote it, e.g. interval: "
                                       "\"uniform(200 us, 500 us)\"");
            return std::nullopt;
        }
        const std::size_t comma = text->find(',');
        if (text->back() != ')' || comma == std::string::npos || text->find(',', comma + 1) != std::string::npos) {
            d_.error(at, "expected 'uniform(a, b)' with two times, got '" + *text + "'");
            return std::nullopt;
        }
        const auto a = parse_time(text->substr(prefix.size(), comma - prefix.size()));
        const auto b = parse_time(text->substr(comma + 1, text->size() - comma - 2));
        if (!a || !b) {
            d_.error(at, "in '" + *text + "': " + (!a ? a.error : b.error));
            return std::nullopt;
        }
        if (*a > *b) {
            d_.error(at, "uniform(a, b) needs a <= b, got '" + *text + "'");
            return std::nullopt;
        }
        spec = {*a, *b};
    } else {
        const auto t = parse_time(*text);
        if (!t) {
            d_.error(at, t.error);
            return std::nullopt;
        }
        spec = {*t, *t};
    }
    if (spec.min <= 0) {
        d_.error(at, "the interval must be greater than 0, got '" + *text + "'");
        return std::nullopt;
    }
    if (spec.min < scenario_limits::min_frame_interval) {
        d_.error(at, "'" + *text + "': " + format_time(spec.min) + " is shorter than " +
                         format_time(scenario_limits::min_frame_interval) + ", " + frame_rate_limit);
        return std::nullopt;
    }
    return spec;
}

// ---------------------------------------------------------------- clocks

// network.clock: { min_ppm, max_ppm, tick, walk: { every, step, max } }. Absent: perfect clocks.
void scenario_reader::read_clock(const located& at) {
    const map_view m(d_, at, {"min_ppm", "max_ppm", "tick", "walk"},
                     "a map of clock settings, e.g. { min_ppm: 5 ppm, max_ppm: 50 ppm }");
    if (!m.valid()) return;
    clock_config& c = s_.network.clock;
    bool bounds_ok = true;
    const auto min_at = m.get("min_ppm");
    if (min_at) {
        if (auto v = detail::read_ppm(d_, *min_at)) c.min_ppm = *v;
        else bounds_ok = false;
    }
    if (auto v = m.get("max_ppm")) {
        if (auto x = detail::read_ppm(d_, *v)) c.max_ppm = *x;
        else bounds_ok = false;
    }
    if (bounds_ok && c.min_ppm > c.max_ppm)
        d_.error(*min_at, "min_ppm " + format_ppm(c.min_ppm) + " is greater than max_ppm " + format_ppm(c.max_ppm) +
                              (m.get("max_ppm") ? "" : " (max_ppm not given)"));
    if (auto v = m.get("tick"))
        if (auto t = detail::read_time(d_, *v)) c.tick = *t;
    if (auto v = m.get("walk")) {
        c.walk_max_ppm = c.max_ppm;
        read_clock_walk(*v);
    }
}

// walk: every `every` the drift moves by a uniform step in [-step, step], capped at +-max.
void scenario_reader::read_clock_walk(const located& at) {
    const map_view m(d_, at, {"every", "step", "max"},
                     "a map { every: time, step: ppm, max: ppm }, e.g. { every: 5 ms, step: 50 ppm, max: 200 ppm }");
    if (!m.valid()) return;
    clock_config& c = s_.network.clock;
    if (auto v = m.require("every"))
        if (auto t = detail::read_time_at_least(d_, *v, scenario_limits::min_period, period_limit)) c.walk_every = *t;
    if (auto v = m.require("step"))
        if (auto x = detail::read_ppm(d_, *v)) c.walk_step_ppm = *x;
    if (auto v = m.get("max"))
        if (auto x = detail::read_ppm(d_, *v)) {
            if (*x < c.max_ppm)
                d_.error(*v, "the walk's max " + format_ppm(*x) + " is less than max_ppm " + format_ppm(c.max_ppm) +
                                 ": drifts drawn up to max_ppm would be cut");
            else c.walk_max_ppm = *x;
        }
}

// ---------------------------------------------------------------- synchronisation

// network.sync keys that are times, onto their sync_params fields. `positive`: 0 is not a
// value (an absent key is 0 = derived, so an explicit 0 would be silently replaced).
struct sync_time_key {
    const char* key;
    ps_t sync_params::*field;
    bool positive;
};
const sync_time_key sync_time_keys[] = {
    {"max_transmission_delay", &sync_params::max_transmission_delay, true},
    {"observation_window", &sync_params::observation_window, true},
    {"calculation_overhead", &sync_params::calculation_overhead, false},
    {"cm_hardware_delay", &sync_params::cm_hardware_delay, false},
    {"sm_listen_timeout", &sync_params::sm_listen_timeout, true},
    {"cm_listen_timeout", &sync_params::cm_listen_timeout, true},
    {"coldstart_timeout", &sync_params::sm_coldstart_timeout, true},
    {"sm_restart_timeout", &sync_params::sm_restart_timeout, true},
    {"sm_restart_timeout_sync", &sync_params::sm_restart_timeout_sync, true},
    {"sm_restart_timeout_async", &sync_params::sm_restart_timeout_async, true},
    {"cm_restart_timeout", &sync_params::cm_restart_timeout, true},
    {"cs_offset", &sync_params::cs_offset, true},
    {"ca_offset", &sync_params::ca_offset, true},
    {"ca_round_trip", &sync_params::ca_round_trip, true},
    {"ca_acceptance_window", &sync_params::ca_acceptance_window, true},
    {"cm_ca_enabled_timeout", &sync_params::cm_ca_enabled_timeout, true},
    {"cm_wait_4_in_timeout", &sync_params::cm_wait_4_in_timeout, true},
    {"tick", &sync_params::tick, true},
};

// network.sync.thresholds keys = the sync_thresholds field names.
struct threshold_key {
    const char* key;
    std::uint32_t sync_thresholds::*field;
};
const threshold_key threshold_keys[] = {
    {"sm_integrate_to_sync", &sync_thresholds::sm_integrate_to_sync},
    {"sm_integrate_to_wait", &sync_thresholds::sm_integrate_to_wait},
    {"sm_unsync_to_sync", &sync_thresholds::sm_unsync_to_sync},
    {"sm_unsync_to_tentative", &sync_thresholds::sm_unsync_to_tentative},
    {"sm_tentative_to_sync", &sync_thresholds::sm_tentative_to_sync},
    {"sm_tentative_sync_sync", &sync_thresholds::sm_tentative_sync_sync},
    {"sm_tentative_sync_async", &sync_thresholds::sm_tentative_sync_async},
    {"sm_sync_sync", &sync_thresholds::sm_sync_sync},
    {"sm_sync_async", &sync_thresholds::sm_sync_async},
    {"sm_stable_sync", &sync_thresholds::sm_stable_sync},
    {"sm_stable_async", &sync_thresholds::sm_stable_async},
    {"sm_wait_async", &sync_thresholds::sm_wait_async},
    {"cm_integrate_to_sync", &sync_thresholds::cm_integrate_to_sync},
    {"cm_integrate_to_wait", &sync_thresholds::cm_integrate_to_wait},
    {"cm_unsync_to_sync", &sync_thresholds::cm_unsync_to_sync},
    {"cm_unsync_to_tentative", &sync_thresholds::cm_unsync_to_tentative},
    {"cm_wait_sync", &sync_thresholds::cm_wait_sync},
    {"cm_tentative_to_sync", &sync_thresholds::cm_tentative_to_sync},
    {"cm_tentative_sync_sync", &sync_thresholds::cm_tentative_sync_sync},
    {"cm_tentative_sync_async", &sync_thresholds::cm_tentative_sync_async},
    {"cm_sync_sync", &sync_thresholds::cm_sync_sync},
    {"cm_sync_async", &sync_thresholds::cm_sync_async},
    {"cm_stable_sync", &sync_thresholds::cm_stable_sync},
    {"cm_stable_async", &sync_thresholds::cm_stable_async},
    {"sc_integrate_to_sync", &sync_thresholds::sc_integrate_to_sync},
    {"sc_sync_sync", &sync_thresholds::sc_sync_sync},
    {"sc_sync_async", &sync_thresholds::sc_sync_async},
    {"sc_stable_sync", &sync_thresholds::sc_stable_sync},
    {"sc_stable_async", &sync_thresholds::sc_stable_async},
};

const sync_state all_sync_states[] = {
    sync_state::init,       sync_state::integrate, sync_state::unsync,         sync_state::wait_4_cycle_start,
    sync_state::ca_enabled, sync_state::wait_4_in, sync_state::tentative_sync, sync_state::sync,
    sync_state::stable,     sync_state::flood,     sync_state::wait_4_cycle_start_cs,
};

bool equal_ignoring_case(const std::string& a, const char* b) {
    const std::string bs(b);
    return a.size() == bs.size() && std::equal(a.begin(), a.end(), bs.begin(), [](char x, char y) {
               return std::toupper(static_cast<unsigned char>(x)) == std::toupper(static_cast<unsigned char>(y));
           });
}

// Where the `id` value of a virtual link map is (for a CT-ID clash found later).
located id_of(const located& vl) {
    if (vl.node.IsMap())
        for (const auto& kv : vl.node)
            if (kv.first.IsScalar() && kv.first.Scalar() == "id") {
                const source_pos p = detail::pos_of(kv.second);
                return located{kv.second, detail::child_path(vl.path, "id"), p.line > 0 ? p : vl.pos,
                               detail::pos_of(kv.first)};
            }
    return vl;
}

void scenario_reader::read_sync(const located& at) {
    // In the order of topologies/README.md; every sync_time_keys entry is here.
    const map_view m(d_, at,
                     {"precision", "max_transmission_delay", "observation_window", "faulty_sms", "calculation_overhead",
                      "cm_hardware_delay", "integrity", "five_input_rule", "sync_domain", "sync_priority",
                      "num_stable_cycles", "num_unstable_cycles", "relative_clique_detection", "listen_timeout",
                      "sm_listen_timeout", "cm_listen_timeout", "coldstart_timeout", "restart_timeout",
                      "sm_restart_timeout", "sm_restart_timeout_sync", "sm_restart_timeout_async", "cm_restart_timeout",
                      "cs_offset", "ca_offset", "ca_round_trip", "ca_acceptance_window", "cm_ca_enabled_timeout",
                      "cm_wait_4_in_timeout", "tick", "thresholds", "pcf_ct_id", "tt_dispatch"},
                     "a map of synchronisation settings (may be empty: {})");
    if (!m.valid()) return;
    const network_config& n = s_.network;
    sync_config& c = s_.network.sync;
    sync_params& p = c.params;
    c.enabled = true;
    c.pos = at.key_pos;
    const located self{at.node, at.path, at.key_pos, at.key_pos};   // problems of the whole section: at its key

    // Precision: its own, else the network's; synchronisation cannot work without one.
    if (auto v = m.get("precision")) {
        if (auto t = detail::read_positive_time(d_, *v)) p.precision = *t;
    } else if (n.precision > 0) {
        p.precision = n.precision;
    } else if (!precision_bad_) {
        d_.error(self, "synchronisation needs a precision > 0: set network.sync.precision or network.precision");
    }

    // Clock granularity for the "+1 tick" terms: the clock's tick unless given.
    if (n.clock.tick > 0) p.tick = n.clock.tick;
    // Generic timeouts first; the role-specific keys below override them.
    if (auto v = m.get("listen_timeout"))
        if (auto t = detail::read_positive_time(d_, *v)) p.sm_listen_timeout = p.cm_listen_timeout = *t;
    if (auto v = m.get("restart_timeout"))
        if (auto t = detail::read_positive_time(d_, *v))
            p.sm_restart_timeout = p.sm_restart_timeout_sync = p.sm_restart_timeout_async = p.cm_restart_timeout = *t;
    for (const sync_time_key& k : sync_time_keys)
        if (auto v = m.get(k.key))
            if (auto t = k.positive ? detail::read_positive_time(d_, *v) : detail::read_time(d_, *v)) p.*k.field = *t;

    if (auto v = m.get("faulty_sms"))
        if (auto x = detail::read_integer(d_, *v, 0, 2)) p.faulty_sms = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("integrity"))
        if (auto x = detail::read_choice(d_, *v, {"standard", "high"}))
            p.mode = *x == 0 ? integrity::standard : integrity::high;
    if (auto v = m.get("five_input_rule"))
        if (auto x = detail::read_choice(d_, *v, {"midpoint", "median"}))
            p.rule5 = *x == 0 ? five_input_rule::midpoint_p2_p4 : five_input_rule::median_p3;
    if (auto v = m.get("sync_domain"))
        if (auto x = detail::read_integer(d_, *v, 0, 255)) p.sync_domain = static_cast<std::uint8_t>(*x);
    if (auto v = m.get("sync_priority"))
        if (auto x = detail::read_integer(d_, *v, 0, 255)) p.sync_priority = static_cast<std::uint8_t>(*x);
    if (auto v = m.get("num_stable_cycles"))
        if (auto x = detail::read_integer(d_, *v, 0, 0xffffffff)) p.num_stable_cycles = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("num_unstable_cycles"))
        if (auto x = detail::read_integer(d_, *v, 0, 0xffffffff)) p.num_unstable_cycles = static_cast<std::uint32_t>(*x);
    if (auto v = m.get("relative_clique_detection"))
        if (auto b = detail::read_bool(d_, *v)) p.relative_clique_detection = *b;

    // From the topology: the cycles and the number of SMs (= bits of a full membership).
    p.int_cycle_duration = n.integration_cycle;
    if (n.integration_cycle > 0 && n.cluster_cycle > 0 && n.cluster_cycle % n.integration_cycle == 0)
        p.max_integration_cycles = static_cast<std::uint32_t>(
            std::min<ps_t>(n.cluster_cycle / n.integration_cycle, std::numeric_limits<std::uint32_t>::max()));
    std::uint32_t sms = 0, cms = 0;
    for (const device_config& dv : n.devices) {
        sms += dv.sync == sync_role_kind::sm;
        cms += dv.sync == sync_role_kind::cm;
    }
    p.max_pcf_membership = std::min(sms, max_sync_masters);
    if (sms == 0) d_.error(self, "synchronisation needs at least one SM (a device with sync: SM)");
    if (cms == 0) d_.error(self, "synchronisation needs at least one CM (a switch with sync: CM)");
    if (auto v = m.get("thresholds")) read_sync_thresholds(*v, p.thresholds, p.max_pcf_membership);

    // The PCF CT-ID must not be taken by a virtual link.
    const auto ct_at = m.get("pcf_ct_id");
    bool ct_ok = true;
    if (ct_at) {
        if (auto x = detail::read_integer(d_, *ct_at, 0, 0xffff)) c.pcf_ct_id = static_cast<std::uint16_t>(*x);
        else ct_ok = false;
    }
    if (const auto vl = ct_ids_.find(c.pcf_ct_id); ct_ok && vl != ct_ids_.end()) {
        const std::string id = std::to_string(c.pcf_ct_id);
        if (ct_at)
            d_.error(*ct_at, "PCF CT-ID " + id + " is also the CT-ID of virtual link " + id + " (" +
                                 line_of(vl_sources_[vl->second].self) + ")");
        else
            d_.error(id_of(vl_sources_[vl->second].self),
                     "CT-ID " + id + " is the PCF CT-ID (network.sync.pcf_ct_id, default 0xfffe): choose another "
                     "id or set pcf_ct_id");
    }
    if (auto v = m.get("tt_dispatch")) read_tt_dispatch(*v, c);
}

void scenario_reader::read_sync_thresholds(const located& at, sync_thresholds& t, std::uint32_t sms) {
    std::vector<const char*> keys;
    for (const threshold_key& k : threshold_keys) keys.push_back(k.key);
    const map_view m(d_, at, keys, "a map of popcount thresholds, e.g. { sm_integrate_to_sync: 3 }");
    if (!m.valid()) return;
    for (const threshold_key& k : threshold_keys) {
        const auto v = m.get(k.key);
        if (!v) continue;
        const auto x = detail::read_integer(d_, *v, 1, max_sync_masters);
        if (!x) continue;
        if (sms > 0 && *x > sms)
            d_.error(*v, "threshold " + std::to_string(*x) + " is more than the " + std::to_string(sms) +
                             " SMs: a membership can never reach it");
        else t.*k.field = static_cast<std::uint32_t>(*x);
    }
}

// tt_dispatch: [SYNC, STABLE]: state names as printed (to_string(sync_state)), any case.
void scenario_reader::read_tt_dispatch(const located& at, sync_config& c) {
    const auto items = detail::read_list(d_, at, "a list of sync states, e.g. [SYNC, STABLE]");
    if (!items) return;
    std::vector<sync_state> states;
    bool ok = true;
    for (const located& item : *items) {
        const auto name = detail::read_name(d_, item);
        if (!name) {
            ok = false;
            continue;
        }
        const auto* st = std::find_if(std::begin(all_sync_states), std::end(all_sync_states),
                                      [&](sync_state x) { return equal_ignoring_case(*name, to_string(x)); });
        if (st == std::end(all_sync_states)) {
            std::string expected;
            for (sync_state x : all_sync_states) expected += (expected.empty() ? "" : " | ") + std::string(to_string(x));
            d_.error(item, "unknown sync state '" + *name + "' (expected " + expected + ")");
            ok = false;
        } else if (std::find(states.begin(), states.end(), *st) != states.end()) {
            d_.error(item, std::string("state ") + to_string(*st) + " is listed twice");
            ok = false;
        } else {
            states.push_back(*st);
        }
    }
    if (ok) c.tt_dispatch_states = std::move(states);
}

// Roles need network.sync; SMs and SCs hang directly off a CM (for now).
void scenario_reader::check_sync_roles() {
    for (const device_config& dv : s_.network.devices) {
        if (dv.sync == sync_role_kind::none) continue;
        const located& at = sync_role_at_.at(dv.name);
        if (!sync_) {
            d_.error(at, std::string("sync role without network.sync: add a network.sync map (e.g. sync: {}) to run "
                                     "AS6802 synchronisation, or remove 'sync: ") + to_string(dv.sync) + "'");
            continue;
        }
        if (dv.sync == sync_role_kind::cm || !has_link(dv.name)) continue;   // no link: reported already
        const auto ns = neighbours(dv.name);
        const bool to_cm = std::any_of(ns.begin(), ns.end(), [&](const std::string& x) {
            const device_config* o = device(x);
            return o && o->sync == sync_role_kind::cm;
        });
        if (!to_cm)
            d_.error(at, std::string(to_string(dv.sync)) + " '" + dv.name +
                             "' is not linked to a CM: an SM or SC must be linked directly to a switch with sync: CM");
    }
}

// ---------------------------------------------------------------- faults

void scenario_reader::read_faults(const located& at) {
    const auto items = detail::read_list(d_, at, "a list of faults");
    if (!items) return;
    for (const located& item : *items) read_fault(item);
}

// Device faults: { at, device, fail: silent }, { at, until, device, fail: restart },
// { at, until?, device: es, babble: { vl, interval } }, { at, until?, device: sm,
// sync_fault: { membership?, offset? } }, { at, device, drift: 500 ppm }. Link faults:
// { at, until?, link: [a, b], down: true }, { at, until?, link: [a, b], corrupt: { every: N } }.
void scenario_reader::read_fault(const located& at) {
    const map_view m(d_, at, {"at", "until", "device", "fail", "link", "down", "babble", "sync_fault", "drift", "corrupt"},
                     "a fault map, e.g. { at: 50 ms, device: sm3, fail: silent } or "
                     "{ at: 20 ms, until: 80 ms, link: [sm1, sw1], down: true }");
    if (!m.valid()) return;
    fault_config f;
    f.pos = at.pos;
    bool ok = true, at_ok = false;
    const auto before_end = [&](const located& v, const char* key, ps_t t) {
        if (s_.duration > 0 && t >= s_.duration) {
            d_.error(v, std::string(key) + " " + format_time(t) + " must be before the end of the simulation (duration " +
                            format_time(s_.duration) + ")");
            return false;
        }
        return true;
    };
    if (auto v = m.require("at")) {
        if (auto t = detail::read_time(d_, *v); t && before_end(*v, "at", *t)) {
            f.at = *t;
            at_ok = true;
        } else ok = false;
    } else ok = false;

    const auto device_at = m.get("device");
    const auto link_at = m.get("link");
    if (device_at && link_at) {
        d_.error(link_at->key_pos, link_at->path, "give either 'device' (fail: silent) or 'link' (down: true), not both");
        return;
    }
    if (!device_at && !link_at) {
        d_.error(at, "missing 'device' (e.g. device: sm3, fail: silent) or 'link' (e.g. link: [sm1, sw1], down: true)");
        return;
    }
    // Keys of the other kind of fault are a mistake.
    const auto foreign = [&](const std::vector<const char*>& keys, const char* kind) {
        for (const char* key : keys)
            if (auto v = m.get(key)) {
                d_.error(v->key_pos, v->path, std::string("'") + key + "' applies to " + kind + " faults only");
                ok = false;
            }
    };
    // Exactly one of the keys that say what the fault is.
    const auto one_of = [&](const std::vector<const char*>& keys) -> std::optional<std::pair<std::string, located>> {
        std::optional<std::pair<std::string, located>> found;
        for (const char* key : keys)
            if (auto v = m.get(key)) {
                if (found) {
                    d_.error(v->key_pos, v->path, std::string("one fault per entry: '") + key + "' and '" + found->first +
                                                      "' given");
                    ok = false;
                    return std::nullopt;
                }
                found.emplace(key, *v);
            }
        if (!found) {
            std::string list;
            for (const char* key : keys) list += (list.empty() ? "'" : ", '") + std::string(key) + "'";
            d_.error(at, "missing what the fault does: one of " + list);
            ok = false;
        }
        return found;
    };
    const auto read_until = [&](bool required) {
        const auto v = required ? m.require("until") : m.get("until");
        if (!v) {
            if (required) ok = false;
            return;
        }
        if (auto t = detail::read_time(d_, *v); !t || !before_end(*v, "until", *t)) {
            ok = false;
        } else if (at_ok && *t <= f.at) {
            d_.error(*v, "until " + format_time(*t) + " must be after at " + format_time(f.at));
            ok = false;
        } else f.until = *t;
    };
    const auto no_until = [&](const char* why) {
        if (auto v = m.get("until")) {
            d_.error(v->key_pos, v->path, std::string("'until' does not apply to ") + why);
            ok = false;
        }
    };
    if (device_at) {
        foreign({"down", "corrupt"}, "link");
        const device_config* dv = nullptr;
        if (auto n = detail::read_name(d_, *device_at); n && known_device({*n, *device_at}, "")) {
            f.device = *n;
            dv = device(*n);
        } else ok = false;
        const auto what = one_of({"fail", "babble", "sync_fault", "drift"});
        if (!what) return;
        const located& v = what->second;
        if (what->first == "fail") {
            const auto c = detail::read_choice(d_, v, {"silent", "restart"});
            if (!c) ok = false;
            else if (*c == 0) {
                f.what = fault_config::kind::fail_silent;
                no_until("fail: silent (a fail-silent device stays off; fail: restart powers it on again at 'until')");
            } else {
                f.what = fault_config::kind::restart;
                read_until(true);
            }
        } else if (what->first == "babble") {
            f.what = fault_config::kind::babble;
            read_until(false);
            if (dv && dv->kind != device_kind::end_system) {
                d_.error(*device_at, "a babbling idiot is an end system; '" + f.device + "' is a switch");
                ok = false;
            }
            const map_view b(d_, v, {"vl", "interval"}, "a babble map, e.g. { vl: 20, interval: 10 us }");
            if (!b.valid()) return;
            if (auto x = b.require("vl")) {
                if (auto id = detail::read_integer(d_, *x, 0, 0xffff)) {
                    f.vl = static_cast<std::uint16_t>(*id);
                    const virtual_link_config* vl = nullptr;
                    for (const auto& c : s_.network.virtual_links)
                        if (c.id == f.vl) vl = &c;
                    if (!vl) {
                        d_.error(*x, "no virtual link " + std::to_string(f.vl));
                        ok = false;
                    } else if (vl->cls != traffic_class::tt && vl->cls != traffic_class::rc) {
                        d_.error(*x, "virtual link " + std::to_string(f.vl) + " is not TT or RC");
                        ok = false;
                    } else if (dv && vl->from != f.device) {
                        d_.error(*x, "virtual link " + std::to_string(f.vl) + " is sent by '" + vl->from + "', not by '" +
                                         f.device + "'");
                        ok = false;
                    }
                } else ok = false;
            } else ok = false;
            if (auto x = b.require("interval")) {
                if (auto t = detail::read_positive_time(d_, *x)) {
                    f.interval = *t;
                    // A port cannot send faster than one frame slot (frame + IFG) per frame.
                    for (const auto& c : s_.network.virtual_links)
                        if (c.id == f.vl && c.from == f.device && !c.routes.empty() && c.routes[0].size() > 1)
                            if (const link_config* l = link_between(c.from, c.routes[0][1])) {
                                const ps_t slot = frame_slot_time(c.size, l->rate_bps);
                                if (*t < slot) {
                                    d_.error(*x, "interval " + format_time(*t) + " is shorter than one " +
                                                     std::to_string(c.size) + " B frame slot on the link to '" +
                                                     c.routes[0][1] + "' (" + format_time(slot) +
                                                     " with the IFG): no port sends that fast");
                                    ok = false;
                                }
                            }
                } else ok = false;
            } else ok = false;
        } else if (what->first == "sync_fault") {
            f.what = fault_config::kind::sync_fault;
            read_until(false);
            if (dv && dv->sync != sync_role_kind::sm) {
                d_.error(*device_at, "a sync_fault is a faulty synchronisation master; '" + f.device + "' is no SM");
                ok = false;
            }
            const map_view b(d_, v, {"membership", "offset"}, "a sync_fault map, e.g. { membership: [sm1, sm2], offset: 2 us }");
            if (!b.valid()) return;
            if (auto x = b.get("membership")) {
                f.replace_membership = true;
                if (x->node.IsSequence()) {
                    // SM names: their bits (SM bit index = order of the SMs in the device list).
                    bool all = true;
                    if (auto names = detail::read_names(d_, *x, &all)) {
                        for (const auto& [n, where] : *names) {
                            const device_config* sm = device(n);
                            if (!known_device({n, where}, "")) ok = false;
                            else if (sm->sync != sync_role_kind::sm) {
                                d_.error(where, "'" + n + "' is no SM: membership bits belong to SMs");
                                ok = false;
                            } else f.membership |= 1u << sm->sm_bit;
                        }
                    }
                    if (!all) ok = false;
                } else if (auto bits = detail::read_integer(d_, *x, 0, 0xffffffffu)) {
                    f.membership = static_cast<std::uint32_t>(*bits);
                } else ok = false;
            }
            if (auto x = b.get("offset")) {
                if (auto t = detail::read_time(d_, *x, /*allow_negative=*/true)) {
                    const ps_t ic = s_.network.integration_cycle;
                    if (*t == 0) {
                        d_.error(*x, "offset 0 moves no PCF: leave it out");
                        ok = false;
                    } else if (ic > 0 && (*t >= ic || -*t >= ic)) {
                        d_.error(*x, "|offset| " + format_time(*t < 0 ? -*t : *t) +
                                         " must be shorter than the integration cycle " + format_time(ic));
                        ok = false;
                    } else f.offset = *t;
                } else ok = false;
            }
            if (!b.get("membership") && !b.get("offset")) {
                d_.error(v, "a sync_fault needs 'membership' and/or 'offset'");
                ok = false;
            }
        } else {
            f.what = fault_config::kind::drift;
            no_until("drift (the clock keeps the new drift; add another drift fault to change it again)");
            if (auto p = detail::read_ppm(d_, v, /*allow_negative=*/true)) f.drift_ppb = static_cast<std::int64_t>(std::llround(*p * 1000.0));
            else ok = false;
        }
    } else {
        foreign({"fail", "babble", "sync_fault", "drift"}, "device");
        if (auto ends = detail::read_list(d_, *link_at, "a link [a, b]"); !ends) {
            ok = false;
        } else if (ends->size() != 2) {
            d_.error(*link_at, "a link has exactly two ends, got " + std::to_string(ends->size()));
            ok = false;
        } else {
            std::vector<std::string> names;
            for (const located& e : *ends)
                if (auto n = detail::read_name(d_, e); n && known_device({*n, e}, "")) names.push_back(*n);
            if (names.size() != 2) {
                ok = false;
            } else if (!link_between(names[0], names[1])) {
                d_.error(*link_at, "no link between '" + names[0] + "' and '" + names[1] + "'");
                ok = false;
            } else {
                f.a = names[0];
                f.b = names[1];
            }
        }
        const auto what = one_of({"down", "corrupt"});
        if (!what) return;
        const located& v = what->second;
        if (what->first == "down") {
            f.what = fault_config::kind::link_down;
            if (auto b = detail::read_bool(d_, v); b && !*b) {
                d_.error(v, "'down: false' is no fault: a link fault takes the link down (from 'at' to 'until')");
                ok = false;
            } else if (!b) ok = false;
        } else {
            f.what = fault_config::kind::corrupt;
            const map_view c(d_, v, {"every", "probability"}, "a corrupt map, e.g. { every: 10 } or { probability: 1 % }");
            if (!c.valid()) return;
            const auto every = c.get("every");
            const auto prob = c.get("probability");
            if (every && prob) {
                d_.error(prob->key_pos, prob->path, "give either 'every' or 'probability', not both");
                ok = false;
            } else if (every) {
                if (auto n = detail::read_integer(d_, *every, 1, 0xffffffffu)) f.every = static_cast<std::uint32_t>(*n);
                else ok = false;
            } else if (prob) {
                if (auto ppm = detail::read_percent(d_, *prob); ppm && *ppm > 0 && *ppm <= 1'000'000) {
                    f.probability_ppm = static_cast<std::uint32_t>(*ppm);
                } else {
                    if (ppm) d_.error(*prob, "a probability is in (0 %, 100 %]");
                    ok = false;
                }
            } else {
                d_.error(v, "a corrupt fault needs 'every' (every N-th frame) or 'probability' (e.g. 1 %)");
                ok = false;
            }
        }
        read_until(false);
    }
    if (ok && s_.faults.size() >= 254) {
        d_.error(at, "at most 254 faults per scenario");
        ok = false;
    }
    if (ok) s_.faults.push_back(std::move(f));
}

// ---------------------------------------------------------------- nodes

// nodes: { <end system>: { rtos: {...}, tasks: [...] } }, keyed by end-system name.
void scenario_reader::read_nodes(const located& at) {
    if (!at.node.IsMap()) {
        d_.error(at, "expected a map from end-system name to { rtos: {...}, tasks: [...] }, got " +
                         detail::node_kind(at.node));
        return;
    }
    std::map<std::string, located> seen;
    for (const auto& kv : at.node) {
        const source_pos key_pos = detail::pos_of(kv.first);
        if (!kv.first.IsScalar()) {
            d_.error(key_pos, at.path, "expected an end-system name as key, got " + detail::node_kind(kv.first));
            continue;
        }
        const std::string name = kv.first.Scalar();
        const std::string path = detail::child_path(at.path, name);
        const source_pos value_pos = detail::pos_of(kv.second);
        const located entry{kv.second, path, kv.second.IsNull() || value_pos.line == 0 ? key_pos : value_pos, key_pos};
        if (seen.count(name)) {
            d_.error(key_pos, path, "duplicate key '" + name + "' (first at " + line_of(seen.at(name)) + ")");
            continue;
        }
        seen.emplace(name, entry);
        const device_config* dv = device(name);
        if (!dv) {
            d_.error(key_pos, path, "unknown end system '" + name + "': a node is keyed by the name of its end system");
            continue;
        }
        if (dv->kind != device_kind::end_system) {
            d_.error(key_pos, path, "'" + name + "' is a switch: only end systems carry a processing element");
            continue;
        }
        node_config n;
        n.device = name;
        n.pos = key_pos;
        read_node(entry, n);
    }
}

void scenario_reader::read_node(const located& at, node_config& n) {
    const map_view m(d_, at, {"rtos", "bus", "sensors", "actuators", "isrs", "tasks"},
                     "a node map { rtos: {...}, tasks: [...] }");
    if (!m.valid()) return;
    const std::size_t errors = d_.count();
    rejected_nodes_.insert(n.device);   // until it is complete
    if (auto v = m.get("rtos")) read_node_rtos(*v, n);
    if (auto v = m.get("bus")) {
        const map_view bm(d_, *v, {"latency"}, "a map { latency: 100 ns }");
        if (bm.valid())
            if (auto x = bm.get("latency"))
                if (auto t = detail::read_time(d_, *x)) n.bus_latency = *t;
    }
    rejected_devices_.clear();
    if (auto v = m.get("sensors")) read_node_sensors(*v, n);
    if (auto v = m.get("actuators")) read_node_actuators(*v, n);
    if (auto v = m.get("isrs")) read_node_isrs(*v, n);
    const auto tasks_at = m.require("tasks");
    if (!tasks_at) return;
    const auto items = detail::read_list(d_, *tasks_at, "a list of tasks");
    if (!items) return;
    bool ok = true;
    std::map<std::string, located> names;
    for (const isr_config& i : n.isrs) names.emplace(i.name, located{YAML::Node(), "", i.pos, i.pos});
    for (const located& item : *items) {
        node_task_config t;
        bool task_ok = true;
        read_node_task(item, n, t, task_ok);
        if (!task_ok) {
            ok = false;
            continue;
        }
        if (auto it = names.find(t.name); it != names.end()) {
            d_.error(item, "duplicate task name '" + t.name + "' on node '" + n.device + "' (first at line " +
                               std::to_string(it->second.pos.line) + ")");
            ok = false;
            continue;
        }
        names.emplace(t.name, item);
        n.tasks.push_back(std::move(t));
    }
    if (!ok || d_.count() != errors) return;
    check_node_load(*tasks_at, n);
    check_node_signals(*tasks_at, n);
    if (d_.count() == errors) {
        rejected_nodes_.erase(n.device);
        s_.nodes.push_back(std::move(n));
    }
}

void scenario_reader::read_node_rtos(const located& at, node_config& n) {
    const map_view m(d_, at, {"scheduler", "context_switch", "scheduling_overhead", "clock", "drift", "phase"},
                     "a map of RTOS settings, e.g. { scheduler: fixed_priority, context_switch: 5 us }");
    if (!m.valid()) return;
    if (auto v = m.get("scheduler"))
        if (auto x = detail::read_choice(d_, *v, {"fixed_priority", "rate_monotonic", "edf"}))
            n.scheduler = static_cast<node_scheduler>(*x);
    if (auto v = m.get("context_switch"))
        if (auto t = detail::read_time(d_, *v)) n.context_switch = *t;
    if (auto v = m.get("scheduling_overhead"))
        if (auto t = detail::read_time(d_, *v)) n.scheduling_overhead = *t;
    bool clock_ok = true;
    if (auto v = m.get("clock")) {
        if (auto x = detail::read_choice(d_, *v, {"synchronized", "independent"}))
            n.clock = *x == 0 ? node_clock::synchronised : node_clock::independent;
        else clock_ok = false;
    }
    for (const char* key : {"drift", "phase"}) {
        auto v = m.get(key);
        if (!v) continue;
        if (clock_ok && n.clock == node_clock::synchronised) {
            d_.error(v->key_pos, v->path,
                     std::string("'") + key +
                         "' applies to clock: independent only (a synchronized PE runs on its end system's clock)");
            continue;
        }
        if (std::string(key) == "drift") {
            if (auto p = detail::read_ppm(d_, *v, /*allow_negative=*/true)) n.drift_ppm = *p;
        } else if (auto t = detail::read_time(d_, *v)) {
            n.phase = *t;
        }
    }
}

void scenario_reader::read_io_binding(const map_view& m, bool is_sensor, std::string& name, std::string& variable,
                                      std::string& signal) {
    if (auto v = m.require("name"))
        if (auto x = detail::read_name(d_, *v)) name = *x;
    if (auto v = m.require("variable")) {
        if (auto x = detail::read_name(d_, *v)) {
            variable = *x;
            const auto sig = detail::signature_of(s_.plant);
            const auto& known = is_sensor ? sig.outputs : sig.inputs;
            if (!s_.plant.present)
                d_.error(*v, std::string(is_sensor ? "sensor reads" : "actuator writes") + " plant variable '" + *x +
                                 "' but the scenario has no plant: section");
            else if (std::find(known.begin(), known.end(), *x) == known.end())
                d_.error(*v, "the plant (" + s_.plant.model + ") has no " + (is_sensor ? "output" : "input") +
                                 " variable '" + *x + "'");
        }
    }
    signal = name;
    if (auto v = m.get("signal"))
        if (auto x = detail::read_name(d_, *v)) signal = *x;
}

bool scenario_reader::io_name_taken(const located& item, const node_config& n, const std::string& name) {
    bool taken = false;
    for (const sensor_config& o : n.sensors) taken = taken || o.name == name;
    for (const actuator_config& o : n.actuators) taken = taken || o.name == name;
    if (taken) d_.error(item, "duplicate device name '" + name + "' on node '" + n.device + "'");
    return taken;
}

void scenario_reader::read_node_sensors(const located& at, node_config& n) {
    const auto items = detail::read_list(d_, at, "a list of sensors");
    if (!items) return;
    for (const located& item : *items) {
        const map_view m(d_, item, {"name", "variable", "signal", "period", "offset", "irq", "clock", "drift", "noise"},
                         "a sensor map, e.g. { name: speed, variable: v_host, period: 10 ms, irq: 1 }");
        if (!m.valid()) continue;
        sensor_config c;
        c.pos = item.pos;
        const std::size_t errors = d_.count();
        read_io_binding(m, /*is_sensor=*/true, c.name, c.variable, c.signal);
        std::optional<located> period_at, offset_at;
        if ((period_at = m.require("period")))
            if (auto x = detail::read_positive_time(d_, *period_at)) c.period = *x;
        if ((offset_at = m.get("offset")))
            if (auto x = detail::read_time(d_, *offset_at)) c.offset = *x;
        if (auto v = m.get("irq"))
            if (auto x = detail::read_integer(d_, *v, 1, 255)) c.irq = static_cast<std::uint32_t>(*x);
        if (auto v = m.get("clock"))
            if (auto x = detail::read_choice(d_, *v, {"pe", "independent"})) c.own_clock = *x == 1;
        if (auto v = m.get("noise")) {
            // In the variable's SI unit: a bare number, or a speed, distance or acceleration.
            if (auto text = detail::read_scalar(d_, *v, "a noise standard deviation, e.g. 0.1 m")) {
                parse_result<double> r = parse_physical(*text, physical::dimensionless);
                for (const physical k : {physical::speed, physical::distance, physical::acceleration})
                    if (!r) r = parse_physical(*text, k);
                if (!r)
                    d_.error(*v, "expected a standard deviation as a number or with a unit of speed, distance or "
                                 "acceleration, got '" + *text + "'");
                else if (*r < 0) d_.error(*v, "a standard deviation cannot be negative, got '" + *text + "'");
                else c.noise = *r;
            }
        }
        if (auto v = m.get("drift")) {
            if (!c.own_clock) d_.error(v->key_pos, v->path, "'drift' applies to clock: independent only");
            else if (auto p = detail::read_ppm(d_, *v, true)) c.drift_ppm = *p;
        }
        if (!c.name.empty()) rejected_devices_.insert(c.name);   // until it passes every check
        if (d_.count() != errors) continue;
        if (c.offset >= c.period) {
            d_.error(*offset_at, "offset " + format_time(c.offset) + " must be less than the period " + format_time(c.period));
            continue;
        }
        // Paper §3.3: two samples within one plant step would read the same values.
        if (s_.plant.present && c.period < s_.plant.step) {
            d_.error(*period_at, "sensing period " + format_time(c.period) + " is shorter than the plant step " +
                                     format_time(s_.plant.step) + ": successive samples would read the same step");
            continue;
        }
        if (io_name_taken(item, n, c.name)) continue;
        rejected_devices_.erase(c.name);
        n.sensors.push_back(std::move(c));
    }
}

void scenario_reader::read_node_actuators(const located& at, node_config& n) {
    const auto items = detail::read_list(d_, at, "a list of actuators");
    if (!items) return;
    for (const located& item : *items) {
        const map_view m(d_, item, {"name", "variable", "signal"}, "an actuator map, e.g. { name: throttle, variable: throttle }");
        if (!m.valid()) continue;
        actuator_config c;
        c.pos = item.pos;
        const std::size_t errors = d_.count();
        read_io_binding(m, /*is_sensor=*/false, c.name, c.variable, c.signal);
        if (d_.count() != errors) {
            if (!c.name.empty()) rejected_devices_.insert(c.name);
            continue;
        }
        if (io_name_taken(item, n, c.name)) continue;
        n.actuators.push_back(std::move(c));
    }
}

void scenario_reader::read_node_isrs(const located& at, node_config& n) {
    const auto items = detail::read_list(d_, at, "a list of interrupt service routines");
    if (!items) return;
    for (const located& item : *items) {
        const map_view m(d_, item, {"name", "irq", "wcet", "priority", "samples"},
                         "an ISR map, e.g. { name: radar_isr, irq: 1, wcet: 5 us, samples: [radar] }");
        if (!m.valid()) continue;
        isr_config c;
        c.pos = item.pos;
        const std::size_t errors = d_.count();
        if (auto v = m.require("name"))
            if (auto x = detail::read_name(d_, *v)) c.name = *x;
        std::optional<located> irq_at;
        if ((irq_at = m.require("irq")))
            if (auto x = detail::read_integer(d_, *irq_at, 1, 255)) c.irq = static_cast<std::uint32_t>(*x);
        if (auto v = m.require("wcet"))
            if (auto x = detail::read_positive_time(d_, *v)) c.wcet = *x;
        if (auto v = m.get("priority"))
            if (auto x = detail::read_integer(d_, *v, 0, 1'000'000)) c.priority = static_cast<int>(*x);
        if (auto v = m.get("samples")) read_device_refs(*v, n, true, c.samples);
        if (d_.count() != errors) continue;
        bool raised = false;
        for (const sensor_config& s : n.sensors) raised = raised || s.irq == c.irq;
        if (!raised) {
            d_.error(*irq_at, "no sensor of node '" + n.device + "' raises IRQ " + std::to_string(c.irq) +
                                  ": the ISR would never run");
            continue;
        }
        bool dup = false;
        for (const isr_config& o : n.isrs) {
            if (o.name == c.name) {
                d_.error(item, "duplicate ISR name '" + c.name + "'");
                dup = true;
            } else if (o.irq == c.irq) {
                d_.error(*irq_at, "IRQ " + std::to_string(c.irq) + " already has the ISR '" + o.name + "'");
                dup = true;
            }
        }
        if (!dup) n.isrs.push_back(std::move(c));
    }
}

// samples: [sensor] or actuates: [actuator] of this node.
bool scenario_reader::read_device_refs(const located& at, const node_config& n, bool sensors, std::vector<std::string>& out) {
    const auto names = detail::read_names(d_, at);
    if (!names) return false;
    bool ok = true;
    for (const auto& [name, where] : *names) {
        bool known = false;
        if (sensors)
            for (const sensor_config& s : n.sensors) known = known || s.name == name;
        else
            for (const actuator_config& a : n.actuators) known = known || a.name == name;
        if (!known && rejected_devices_.count(name)) {   // reported where it is declared
            ok = false;
            continue;
        }
        if (!known) {
            d_.error(where, std::string("node '") + n.device + "' has no " + (sensors ? "sensor" : "actuator") + " '" +
                                name + "' (declare it under nodes." + n.device + (sensors ? ".sensors" : ".actuators") + ")");
            ok = false;
            continue;
        }
        if (std::find(out.begin(), out.end(), name) != out.end()) {
            d_.error(where, "'" + name + "' is listed twice");
            ok = false;
            continue;
        }
        out.push_back(name);
    }
    return ok;
}

void scenario_reader::read_task_component(const map_view& m, node_task_config& t) {
    const auto comp_at = m.get("component");
    if (comp_at)
        if (auto x = detail::read_name(d_, *comp_at)) {
            if (*x == "counter" || components::find_component(*x)) t.component = *x;
            else {
                std::string known = "counter";
                for (const auto& c : components::catalogue()) known += ", " + c.kind;
                d_.error(*comp_at, "unknown component '" + *x + "' (built in: " + known + ")");
            }
        }
    const components::component_spec* spec = components::find_component(t.component);
    const auto params_at = m.get("params");
    const auto bind_at = m.get("bind");
    for (const auto& [key, at] : {std::pair<const char*, std::optional<located>>{"params", params_at}, {"bind", bind_at}})
        if (at && !spec) {
            d_.error(at->key_pos, at->path, std::string("'") + key + "' needs a component with " + key +
                                                (t.component.empty() ? " (this task has none)"
                                                                     : " ('" + t.component + "' has none)"));
        }
    if (!spec) return;
    components::param_values given;
    if (params_at) {
        std::vector<const char*> allowed;
        for (const auto& p : spec->params) allowed.push_back(p.name.c_str());
        const map_view pm(d_, *params_at, allowed, "a map of component parameters");
        if (pm.valid())
            for (const auto& p : spec->params)
                if (auto v = pm.get(p.name)) {
                    const auto text = detail::read_scalar(d_, *v, describe(p.kind));
                    if (!text) continue;
                    const auto r = parse_physical(*text, p.kind);
                    if (!r) d_.error(*v, r.error);
                    else given[p.name] = *r;
                }
    }
    t.params = components::with_defaults(*spec, given);
    if (spec->check)
        for (const std::string& e : spec->check(t.params))
            d_.error(params_at ? *params_at : *comp_at, "component '" + spec->kind + "': " + e);
    if (bind_at) {
        std::vector<const char*> allowed;
        for (const auto& s : spec->inputs) allowed.push_back(s.c_str());
        for (const auto& s : spec->outputs) allowed.push_back(s.c_str());
        const map_view bm(d_, *bind_at, allowed, "a map from component signal to shared variable");
        if (bm.valid())
            for (const auto& [key, v] : bm.entries())
                if (auto x = detail::read_name(d_, v)) t.bind[key] = *x;
    }
}

void scenario_reader::read_node_task(const located& at, const node_config& n, node_task_config& t, bool& ok) {
    const map_view m(d_, at,
                     {"name", "component", "params", "bind", "period", "offset", "wcet", "bcet", "priority", "deadline",
                      "sends", "reads", "samples", "actuates"},
                     "a task map, e.g. { name: ctl, period: 1 ms, wcet: 100 us, priority: 1 }");
    if (!m.valid()) {
        ok = false;
        return;
    }
    t.pos = at.pos;
    const std::size_t errors = d_.count();
    if (auto v = m.require("name"))
        if (auto x = detail::read_name(d_, *v)) t.name = *x;
    read_task_component(m, t);
    std::optional<located> period_at, offset_at, deadline_at, bcet_at;
    if ((period_at = m.require("period")))
        if (auto x = detail::read_time_at_least(d_, *period_at, scenario_limits::min_period, period_limit)) t.period = *x;
    if ((offset_at = m.get("offset")))
        if (auto x = detail::read_time(d_, *offset_at)) t.offset = *x;
    if (auto v = m.require("wcet"))
        if (auto x = detail::read_positive_time(d_, *v)) t.wcet = *x;
    if ((bcet_at = m.get("bcet")))
        if (auto x = detail::read_positive_time(d_, *bcet_at)) t.bcet = *x;
    if (auto v = m.get("priority"))
        if (auto x = detail::read_integer(d_, *v, 0, 1'000'000)) t.priority = static_cast<int>(*x);
    if ((deadline_at = m.get("deadline")))
        if (auto x = detail::read_positive_time(d_, *deadline_at)) t.deadline = *x;
    if (auto v = m.get("sends")) read_task_vls(*v, n, true, t.sends);
    if (auto v = m.get("reads")) read_task_vls(*v, n, false, t.reads);
    if (auto v = m.get("samples")) read_device_refs(*v, n, true, t.samples);
    std::optional<located> actuates_at;
    if ((actuates_at = m.get("actuates"))) read_device_refs(*actuates_at, n, false, t.actuates);
    if (d_.count() != errors) {
        ok = false;
        return;
    }
    if (t.offset >= t.period) {
        d_.error(*offset_at, "offset " + format_time(t.offset) + " must be less than the period " + format_time(t.period));
        ok = false;
    }
    if (t.bcet > t.wcet) {
        d_.error(*bcet_at, "bcet " + format_time(t.bcet) + " must not exceed the wcet " + format_time(t.wcet));
        ok = false;
    }
    if (t.deadline > t.period) {
        d_.error(*deadline_at,
                 "deadline " + format_time(t.deadline) + " must not exceed the period " + format_time(t.period));
        ok = false;
    }
    const ps_t cycle = s_.network.cluster_cycle;
    if (cycle > 0 && cycle % t.period != 0) {
        d_.error(*period_at, "period " + format_time(t.period) + " does not divide the cluster cycle " + format_time(cycle));
        ok = false;
    }
    // Paper §3.3: an actuation period shorter than the plant step loses writes.
    if (actuates_at && s_.plant.present && t.period < s_.plant.step) {
        d_.error(*period_at, "actuation period " + format_time(t.period) + " is shorter than the plant step " +
                                 format_time(s_.plant.step) + ": writes within one step would be lost");
        ok = false;
    }
}

// Every signal a component reads or a VL sends must be written by something on the PE: a
// sensor fetched by a task or ISR, a received VL's signals or another component's outputs.
// Otherwise it would silently stay 0 for the whole run.
void scenario_reader::check_node_signals(const located& at, const node_config& n) {
    std::set<std::string> written;
    auto sensor_signal = [&n](const std::string& sensor) {
        for (const sensor_config& s : n.sensors)
            if (s.name == sensor) return s.signal;
        return sensor;
    };
    for (const isr_config& i : n.isrs)
        for (const std::string& s : i.samples) written.insert(sensor_signal(s));
    auto bound = [](const node_task_config& t, const std::string& sig) {
        const auto it = t.bind.find(sig);
        return it == t.bind.end() ? sig : it->second;
    };
    for (const node_task_config& t : n.tasks) {
        for (const std::string& s : t.samples) written.insert(sensor_signal(s));
        for (const std::uint16_t vl : t.reads)
            for (const std::string& sig : s_.network.virtual_links[ct_ids_.at(vl)].signals) written.insert(sig);
        if (const auto* spec = components::find_component(t.component))
            for (const std::string& o : spec->outputs) written.insert(bound(t, o));
    }
    for (const node_task_config& t : n.tasks) {
        auto need = [&](const std::string& sig, const std::string& what) {
            if (!written.count(sig))
                d_.error(at, "task '" + t.name + "' on node '" + n.device + "' " + what + " signal '" + sig +
                                 "', which nothing on this node writes (no sensor sampled into it, no received "
                                 "virtual link carries it, no component outputs it)");
        };
        if (const auto* spec = components::find_component(t.component))
            for (const std::string& i : spec->inputs) need(bound(t, i), "reads");
        for (const std::uint16_t vl : t.sends)
            for (const std::string& sig : s_.network.virtual_links[ct_ids_.at(vl)].signals)
                need(sig, "sends (VL " + std::to_string(vl) + ")");
        for (const std::string& a : t.actuates)
            for (const actuator_config& ac : n.actuators)
                if (ac.name == a) need(ac.signal, "actuates '" + a + "' with");
    }
}

// sends: [VL id] (VLs that start at this node) or reads: [VL id] (VLs delivered to it).
bool scenario_reader::read_task_vls(const located& at, const node_config& n, bool sends, std::vector<std::uint16_t>& out) {
    const auto items = detail::read_list(d_, at, "a list of virtual link ids, e.g. [200]");
    if (!items) return false;
    bool ok = true;
    for (const located& item : *items) {
        const auto id = detail::read_integer(d_, item, 0, 0xffff);
        if (!id) {
            ok = false;
            continue;
        }
        const auto vl = ct_ids_.find(static_cast<std::uint16_t>(*id));
        if (vl == ct_ids_.end()) {
            d_.error(item, "unknown virtual link " + std::to_string(*id));
            ok = false;
            continue;
        }
        const virtual_link_config& cfg = s_.network.virtual_links[vl->second];
        const std::string vl_line = line_of(vl_sources_[vl->second].self);
        if (sends && cfg.from != n.device) {
            d_.error(item, "virtual link " + std::to_string(*id) + " starts at '" + cfg.from + "' (" + vl_line +
                               "), not at this node '" + n.device + "': a task sends only VLs of its own end system");
            ok = false;
            continue;
        }
        if (!sends && std::find(cfg.to.begin(), cfg.to.end(), n.device) == cfg.to.end()) {
            d_.error(item, "virtual link " + std::to_string(*id) + " is not delivered to '" + n.device + "' (" +
                               vl_line + "): add it to the VL's 'to' or read another VL");
            ok = false;
            continue;
        }
        if (std::find(out.begin(), out.end(), *id) != out.end()) {
            d_.error(item, "virtual link " + std::to_string(*id) + " is listed twice");
            ok = false;
            continue;
        }
        out.push_back(static_cast<std::uint16_t>(*id));
    }
    return ok;
}

// Utilisation (sum of wcet / period, as rtos::utilisation) must not exceed 1. Exact: every
// period divides the cluster cycle C, so it is sum(wcet * C / period) <= C in integers.
void scenario_reader::check_node_load(const located& tasks_at, const node_config& n) {
    const ps_t cycle = s_.network.cluster_cycle;
    if (cycle <= 0 || n.tasks.empty()) return;
    __int128 demand = 0;
    for (const node_task_config& t : n.tasks) demand += static_cast<__int128>(t.wcet) * (cycle / t.period);
    if (demand > cycle) {
        std::ostringstream u;
        u << std::fixed << std::setprecision(3) << static_cast<double>(demand) / static_cast<double>(cycle);
        d_.error(tasks_at, "the tasks of node '" + n.device + "' need a utilisation of " + u.str() +
                               " (sum of wcet / period) > 1: the PE cannot run them");
    }
}

// ---------------------------------------------------------------- traces

void scenario_reader::read_traces(const located& at) {
    const map_view m(d_, at, {"pcap", "snaplen", "stats", "sync", "signals", "tasks", "timing"}, "a map of trace settings");
    if (!m.valid()) return;
    if (auto v = m.get("signals"))
        if (auto names = detail::read_names(d_, *v))
            for (const auto& [name, where] : *names) {
                const std::size_t dot = name.find('.');
                if (dot == std::string::npos || dot == 0 || dot + 1 == name.size()) {
                    d_.error(where, "expected 'plant.<variable>' or '<node>.<signal>', got '" + name + "'");
                    continue;
                }
                const std::string owner = name.substr(0, dot), var = name.substr(dot + 1);
                if (owner == "plant") {
                    if (!s_.plant.present) {
                        d_.error(where, "'" + name + "': the scenario has no plant: section");
                        continue;
                    }
                    const auto sig = detail::signature_of(s_.plant);
                    if (std::find(sig.outputs.begin(), sig.outputs.end(), var) == sig.outputs.end() &&
                        std::find(sig.inputs.begin(), sig.inputs.end(), var) == sig.inputs.end()) {
                        d_.error(where, "the plant (" + s_.plant.model + ") has no variable '" + var + "'");
                        continue;
                    }
                } else {
                    const node_config* node = nullptr;
                    for (const node_config& n : s_.nodes)
                        if (n.device == owner) node = &n;
                    if (!node && rejected_nodes_.count(owner)) continue;   // its errors are reported
                    if (!node) {
                        d_.error(where, "'" + name + "': no node '" + owner + "' (nodes are keyed by end-system name)");
                        continue;
                    }
                }
                s_.traces.signals.push_back(name);
            }
    if (auto v = m.get("tasks"))
        if (auto b = detail::read_bool(d_, *v)) s_.traces.tasks = *b;
    if (auto v = m.get("timing")) {
        const auto w = detail::read_list(d_, *v, "a [from, to] window of simulation time, e.g. [0 ms, 20 ms]");
        if (w && w->size() != 2) d_.error(*v, "expected a [from, to] window of simulation time");
        else if (w) {
            const auto a = detail::read_time(d_, (*w)[0]);
            const auto b = detail::read_time(d_, (*w)[1]);
            if (a && b && *b <= *a) d_.error((*w)[1], "the window must end after it starts");
            else if (a && b) {
                s_.traces.timing_from = *a;
                s_.traces.timing_to = *b;
            }
        }
    }
    auto pcap = m.get("pcap");
    // An empty list is a valid way to switch captures off (e.g. --set 'traces.pcap=[]').
    if (pcap && pcap->node.IsSequence() && pcap->node.size() == 0) pcap.reset();
    if (auto v = pcap)
        if (auto points = detail::read_names(d_, *v))
            for (const auto& [point, where] : *points) {
                // "device" (all its ports) or "device.peer" (its port towards peer).
                const std::size_t dot = point.find('.');
                const std::string dev = point.substr(0, dot);
                if (!known_device({dev, where}, " in the capture point '" + point + "'")) continue;
                if (dot != std::string::npos) {
                    const std::string peer = point.substr(dot + 1);
                    if (!known_device({peer, where}, " in the capture point '" + point + "'")) continue;
                    if (!link_between(dev, peer)) {
                        d_.error(where, "no link between '" + dev + "' and '" + peer + "' (capture point '" + point + "')");
                        continue;
                    }
                }
                if (std::find(s_.traces.pcap.begin(), s_.traces.pcap.end(), point) == s_.traces.pcap.end())
                    s_.traces.pcap.push_back(point);
            }
    if (auto v = m.get("snaplen")) {
        if (const auto n = detail::read_size(d_, *v)) {
            if (*n < eth_header_bytes || *n > 65535)
                d_.error(*v, "snap length must be 14..65535 B (at least the Ethernet header), got " + std::to_string(*n) + " B");
            else
                s_.traces.snaplen = static_cast<std::uint32_t>(*n);
        }
    }
    if (auto v = m.get("stats"))
        if (auto b = detail::read_bool(d_, *v)) s_.traces.stats = *b;
    if (auto v = m.get("sync"))
        if (auto b = detail::read_bool(d_, *v)) s_.traces.sync = *b;
}

// ---------------------------------------------------------------- entry points

std::optional<YAML::Node> parse_yaml(const std::string& text, diagnostics& d) {
    // Size, text and shape first: the tree is only built for input within the limits.
    if (!detail::check_text(text, d) || !detail::check_shape(text, d)) return std::nullopt;
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        const source_pos pos = e.mark.line >= 0 ? source_pos{e.mark.line + 1, e.mark.column + 1} : source_pos{};
        d.error(pos, "", "invalid YAML: " + e.msg);
    } catch (const std::exception& e) {
        d.error(source_pos{}, "", std::string("invalid YAML: ") + e.what());
    }
    return std::nullopt;
}

} // namespace

load_result load_scenario_text(const std::string& yaml, const std::string& file, const load_options& options) {
    diagnostics d(file);
    load_result result;
    try {
        auto root = parse_yaml(yaml, d);
        if (root) {
            detail::apply_overrides(*root, options.overrides, d);
            scenario_reader reader(d, file);
            reader.read(*root);
            if (d.count() == 0) result.value = reader.take();
        }
    } catch (const std::exception& e) {
        // Not expected: every reader checks node types first. Still, never throw at the caller.
        d.error(source_pos{}, "", std::string("internal error while reading the scenario: ") + e.what());
    } catch (...) {
        d.error(source_pos{}, "", "internal error while reading the scenario");
    }
    result.errors = d.take();
    // In file order; problems without a position (--set, unreadable file) first.
    std::stable_sort(result.errors.begin(), result.errors.end(), [](const diagnostic& x, const diagnostic& y) {
        return std::tie(x.line, x.column) < std::tie(y.line, y.column);
    });
    return result;
}

load_result load_scenario_file(const std::string& path, const load_options& options) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        load_result r;
        r.errors.push_back(diagnostic{path, 0, 0, "", "cannot open the file"});
        return r;
    }
    // At most one byte more than the limit: enough for load_scenario_text to report it
    // without reading (or holding) all of a huge file.
    std::string text(scenario_limits::file_bytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    return load_scenario_text(text, path, options);
}

} // namespace tte::cosim
