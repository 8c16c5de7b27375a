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
#include "ttethernet/core/time.h"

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
};

struct scenario {
    std::string file;                     // path as given to the loader
    std::string name;
    ps_t duration = 0;
    std::uint64_t seed = 1;
    network_config network;
    trace_config traces;

    const device_config* find_device(const std::string& n) const;
    int device_index(const std::string& n) const;   // -1 if unknown
};

} // namespace tte::cosim
