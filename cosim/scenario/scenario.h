#pragma once
// A validated scenario: what topologies/*.yaml describes, in typed form with every unit
// resolved (times in ps, rates in bit/s, sizes in bytes) and every default filled in.
// The loader (loader.h) is the only producer; elaboration is the consumer.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ttethernet/core/frame.h"
#include "ttethernet/core/mac.h"
#include "ttethernet/core/software_latency.h"
#include "ttethernet/core/time.h"
#include "ttethernet/sync/sync_types.h"

namespace tte::cosim {

// 1-based position of a key or value in the scenario file (0 = unknown / derived).
struct source_pos {
    int line = 0;
    int column = 0;
};

enum class device_kind { end_system, switch_device };
enum class egress_policy { timely_block, shuffling, preemption };
enum class be_forwarding { learning, static_tables };

struct device_config {
    std::string name;
    device_kind kind = device_kind::end_system;
    mac_address mac;                      // default 0A-00-00-00-00-<index+1>
    ps_t technology_latency = 0;          // switches: store-and-forward latency (default network.switch_latency)
    egress_policy policy = egress_policy::timely_block;   // default network.policy
    ps_t timely_block_margin = 0;         // default network.timely_block_margin
    be_forwarding forwarding = be_forwarding::learning;   // switches
    std::uint32_t be_queue_frames = 0;    // BE queue capacity per port, frames (default network.be_queue)
    std::uint32_t rc_queue_frames = 0;    // RC buffer per VL per port (default network.rc_queue)
    // Synchronisation role (`sync: SM | CM | SC`, default none). SM and SC are end systems,
    // CM a switch. SM bit index = order of the SMs in the device list.
    sync_role_kind sync = sync_role_kind::none;
    std::uint32_t sm_bit = 0;             // filled by the loader for SMs
    // Clock: a fixed drift (`drift: 40 ppm`, may exceed the bound: a faulty clock) instead of
    // one drawn from network.clock.
    std::optional<double> drift_ppm;
    ps_t power_on = 0;                    // `power_on: 20 ms`: the device starts late
    // End systems: the host stack's software latency (`software_latency: { base: 40 us,
    // per_byte: 0 ns, steps: [{ above: 123 B, add: 90 us }], classes: [RC, BE] }`), none by
    // default; see ttethernet/core/software_latency.h.
    software_latency host_latency;
    source_pos pos;
};

// network.clock: drifts drawn once per device from [-max,-min] U [min,max] ppm with the
// scenario seed, optionally walking: every `walk_every` the drift moves by a uniform step in
// [-walk_step, +walk_step] ppm, capped at +-walk_max (CoRE4INET's oscillator model).
struct clock_config {
    double min_ppm = 0, max_ppm = 0;      // both 0: perfect clocks
    ps_t tick = 0;                        // local time granularity (0 = 1 ps)
    ps_t walk_every = 0;                  // 0: constant drift
    double walk_step_ppm = 0, walk_max_ppm = 0;
};

// network.sync: present = AS6802 synchronisation runs. Every sync_params field that is left
// out is derived (derive_sync_params) from the others and the topology.
struct sync_config {
    bool enabled = false;
    sync_params params;                   // as configured; 0 = derive
    std::uint16_t pcf_ct_id = 0xfffe;     // CT-ID in the destination MAC of every PCF
    // States in which end systems dispatch TT frames (as6802.md §10 leaves it open).
    std::vector<sync_state> tt_dispatch_states{sync_state::sync, sync_state::stable};
    source_pos pos;
};

// faults[]: scripted faults (issue "Robustness" extends the list).
struct fault_config {
    enum class kind { fail_silent, link_down };
    kind what = kind::fail_silent;
    ps_t at = 0;
    ps_t until = 0;                       // link_down: link back up (0 = never)
    std::string device;                   // fail_silent
    std::string a, b;                     // link_down: the link's ends
    source_pos pos;
};

struct link_config {
    std::string a, b;                     // device names; order as written in `ends`
    std::uint64_t rate_bps = 0;           // default network.rate; 10/100/1000 Mbit/s
    ps_t propagation = 0;                 // `delay:` or `length:` × 5 ns/m
    source_pos pos;
};

// Per-hop TT timing, as offsets from the start of the sender's period (may exceed the
// period when a path crosses a period boundary). Absent values are derived (schedule/).
struct tt_hop_override {
    std::optional<ps_t> window_start, window_end;  // receive window at this device
    std::optional<ps_t> send;                      // scheduled send at this switch
    source_pos pos;
};

struct virtual_link_config {
    std::uint16_t id = 0;                 // CT-ID
    traffic_class cls = traffic_class::tt;
    std::string from;
    std::vector<std::string> to;
    // One device path per destination, from `from` to that destination; given (`route:`)
    // or derived as the shortest path over the links.
    std::vector<std::vector<std::string>> routes;
    std::uint32_t size = 0;               // frame bytes incl. FCS, 64..1518
    // TT
    ps_t period = 0;
    ps_t offset = 0;                      // send offset in the period at the source
    std::map<std::string, tt_hop_override> schedule;   // keyed by device name
    // RC
    ps_t bag = 0;
    ps_t jitter = 0;                      // policing accepts gaps >= bag - jitter
    ps_t interval = 0;                    // application production interval (default bag)
    ps_t start = 0;                       // first production (default 0)
    std::uint8_t priority = 0;            // among RC VLs on a port, 0 = highest
    source_pos pos;
};

struct interval_spec {
    ps_t min = 0, max = 0;                // fixed when min == max; uniform in [min, max] otherwise
};

struct be_flow_config {
    std::string name;                     // default "<from>-><to>"
    std::string from, to;
    std::uint32_t size = 0;
    interval_spec interval;               // from `interval:` or from `load:` at the source link rate
    ps_t start = 0;
    source_pos pos;
};

struct trace_config {
    std::vector<std::string> pcap;        // capture points: "device" or "device.peer" (one port)
    std::uint32_t snaplen = 0;            // bytes kept per pcap record; 0 = the whole frame
    bool stats = true;                    // per-VL latency statistics (CSV/JSON)
    bool sync = true;                     // sync trace CSV (state changes, clock corrections), when sync runs
};

struct network_config {
    std::uint64_t rate_bps = 100'000'000;
    ct_filter ct{0x03040506, 0xffffffff};
    ps_t integration_cycle = 0;           // default = cluster_cycle
    ps_t cluster_cycle = 0;               // default: lcm of TT periods (required if there are TT VLs and no periods)
    ps_t precision = 0;                   // widens derived receive windows (perfect clocks: 0)
    ps_t switch_latency = 8 * ps_per_us;
    egress_policy policy = egress_policy::timely_block;
    ps_t timely_block_margin = 0;
    std::uint32_t be_queue_frames = 256;
    std::uint32_t rc_queue_frames = 16;
    std::vector<device_config> devices;
    std::vector<link_config> links;
    std::vector<virtual_link_config> virtual_links;
    std::vector<be_flow_config> best_effort;
    clock_config clock;
    sync_config sync;
};

// nodes.<end system>: the processing element of that end system's node (issue 4): an
// abstract RTOS and its time-triggered tasks. Messages are mapped 1:1 to VLs (message id =
// CT-ID): a task `sends` VLs that start at this node and `reads` VLs delivered to it.
enum class node_scheduler { fixed_priority, rate_monotonic, edf };
enum class node_clock { synchronised, independent };

struct node_task_config {
    std::string name;
    std::string component;                // "" (a pure load) or "counter"
    ps_t period = 0;
    ps_t offset = 0;
    ps_t wcet = 0;
    ps_t bcet = 0;                        // 0: always the WCET; else uniform in [bcet, wcet]
    int priority = 0;
    ps_t deadline = 0;                    // relative; default the period
    std::vector<std::uint16_t> sends;     // VL ids
    std::vector<std::uint16_t> reads;     // VL ids
    source_pos pos;
};

struct node_config {
    std::string device;                   // the end system's name
    node_scheduler scheduler = node_scheduler::fixed_priority;
    ps_t context_switch = 0;
    ps_t scheduling_overhead = 0;
    node_clock clock = node_clock::synchronised;
    double drift_ppm = 0;                 // independent clock only
    std::vector<node_task_config> tasks;
    source_pos pos;
};

struct scenario {
    std::string file;                     // path as given to the loader
    std::string name;
    ps_t duration = 0;
    std::uint64_t seed = 1;
    network_config network;
    std::vector<fault_config> faults;
    std::vector<node_config> nodes;       // in file order
    trace_config traces;

    const device_config* find_device(const std::string& n) const;
    int device_index(const std::string& n) const;   // -1 if unknown
};

} // namespace tte::cosim
