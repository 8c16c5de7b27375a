#pragma once
// A validated scenario: what topologies/*.yaml describes, in typed form with every unit
// resolved (times in ps, rates in bit/s, sizes in bytes) and every default filled in.
// The loader (loader.h) is the only producer; elaboration is the consumer.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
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

// faults[]: scripted faults (issue "Robustness"), each at a simulation instant `at`:
//  fail_silent  { at, device, fail: silent }            the device stops for good
//  restart      { at, until, device, fail: restart }     off at `at`, powered on at `until`
//  link_down    { at, until?, link: [a, b], down: true } the link is cut (until: back)
//  babble       { at, until?, device: es, babble: { vl, interval } }  a babbling idiot
//  sync_fault   { at, until?, device: sm, sync_fault: { membership?, offset? } }  a faulty SM
//  drift        { at, device, drift: 500 ppm }          the oscillator runs at that drift
//  corrupt      { at, until?, link: [a, b], corrupt: { every: N } }   every N-th frame in
//               each direction arrives with a bad FCS; or { probability: 1 % }: each frame,
//               drawn from the stream (seed, "fault/<n>/<a>-><b>")
// until = 0: to the end of the run.
struct fault_config {
    enum class kind { fail_silent, link_down, restart, babble, sync_fault, drift, corrupt };
    kind what = kind::fail_silent;
    ps_t at = 0;
    ps_t until = 0;
    std::string device;                   // device faults
    std::string a, b;                     // link faults: the link's ends
    std::uint16_t vl = 0;                 // babble: the VL (TT or RC, sent by `device`)
    ps_t interval = 0;                    // babble: time between frames
    bool replace_membership = false;      // sync_fault: PCFs carry `membership`
    std::uint32_t membership = 0;
    ps_t offset = 0;                      // sync_fault: IN PCFs late (> 0) / early (< 0)
    std::int64_t drift_ppb = 0;           // drift
    std::uint32_t every = 0;              // corrupt: every N-th frame, or
    std::uint32_t probability_ppm = 0;    //   each frame with this probability (ppm of 1)
    source_pos pos;
    // One line naming the fault, e.g. "babble sw1 VL 20 every 10 us" (traces, drops.csv).
    std::string describe() const;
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
    // State message carried (issue 4): the payload is these signals of the sender's shared
    // memory, 8-byte doubles in this order; receivers unpack them into theirs.
    std::vector<std::string> signals;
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
    // Signals recorded at every plant step into signals.csv: "plant.<variable>" or
    // "<node>.<shared variable>" (issue 5). Empty: the plant's outputs and inputs.
    std::vector<std::string> signals;
    bool tasks = true;                    // tasks.csv / tasks.vcd / timing.svg when there are nodes
    ps_t timing_from = 0, timing_to = 0;  // window of timing.svg (0, 0: the first two longest periods)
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
    std::string component;                // "" (a pure load), "counter" or a catalogue kind (cosim/components)
    ps_t period = 0;
    ps_t offset = 0;
    ps_t wcet = 0;
    ps_t bcet = 0;                        // 0: always the WCET; else uniform in [bcet, wcet]
    int priority = 0;
    ps_t deadline = 0;                    // relative; default the period
    std::vector<std::uint16_t> sends;     // VL ids
    std::vector<std::uint16_t> reads;     // VL ids
    // Devices on the node bus: sensor registers read when the job starts (into the shared
    // variable of the sensor's signal) and actuators written when it finishes.
    std::vector<std::string> samples;     // sensor names
    std::vector<std::string> actuates;    // actuator names
    std::map<std::string, double> params; // component parameters, SI, defaults filled in
    // Component signal -> shared variable of this PE (unlisted signals use their own name).
    std::map<std::string, std::string> bind;
    source_pos pos;
};

// nodes.<es>.sensors[]: an active sensor on the node bus (paper §3.1.4): samples a plant
// variable every period of its clock, latches it and raises its IRQ.
struct sensor_config {
    std::string name;
    std::string variable;                 // plant output variable
    std::string signal;                   // shared variable filled when the PE fetches it (default: name)
    ps_t period = 0, offset = 0;
    std::uint32_t irq = 0;                // 0: raises no IRQ (polled by tasks' `samples`)
    double noise = 0;                     // standard deviation of Gaussian measurement noise, SI (0: exact)
    bool own_clock = false;               // `clock: independent` (own drifting clock) or `pe` (default)
    double drift_ppm = 0;
    source_pos pos;
};

// nodes.<es>.actuators[]: a passive actuator (paper §3.1.4): a plant input variable written by tasks.
struct actuator_config {
    std::string name;
    std::string variable;                 // plant input variable
    std::string signal;                   // shared variable written to it (default: name)
    source_pos pos;
};

// nodes.<es>.isrs[]: an interrupt service routine released by a sensor's IRQ; it fetches the
// sensors it `samples` over the bus into shared memory.
struct isr_config {
    std::string name;
    std::uint32_t irq = 0;
    ps_t wcet = 0;
    int priority = 0;
    std::vector<std::string> samples;
    source_pos pos;
};

struct node_config {
    std::string device;                   // the end system's name
    node_scheduler scheduler = node_scheduler::fixed_priority;
    ps_t context_switch = 0;
    ps_t scheduling_overhead = 0;
    node_clock clock = node_clock::synchronised;
    double drift_ppm = 0;                 // independent clock only
    ps_t phase = 0;                       // independent clock only: its local time at simulation time 0
    ps_t bus_latency = 0;                 // per node-bus transaction
    std::vector<node_task_config> tasks;
    std::vector<isr_config> isrs;
    std::vector<sensor_config> sensors;
    std::vector<actuator_config> actuators;
    source_pos pos;
};

// plant: the physical layer (issue 5). One model, stepped every `step`; its variables are
// what sensors read and actuators write.
struct speed_point {
    double t = 0;                          // s
    double v = 0;                          // m/s
};
struct plant_config {
    bool present = false;
    std::string model = "vehicle_pair";
    std::string vehicle = "ode";           // host dynamics: ode (multibody) | longitudinal (Eigen)
    ps_t step = 1'000'000'000;             // 1 ms
    std::map<std::string, double> vehicle_params;   // host vehicle parameters given (SI), by key
    std::vector<std::pair<double, double>> torque_map;   // given: (engine rad/s, Nm); empty = default
    double host_speed = 0, host_position = 0;        // m/s, m
    double lead_position = 100;                      // m
    std::vector<speed_point> lead_profile{{0, 0}};
    double radar_range = 100;                        // m
    double set_speed = 80 / 3.6, time_gap = 1.5;     // the driver's settings (plant outputs)
    // Summary metrics: window of the oscillation amplitude and the spacing policy of the gap error.
    double metric_from = 25, metric_to = 45;         // s
    double standstill = 5;                           // m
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
    plant_config plant;
    trace_config traces;

    const device_config* find_device(const std::string& n) const;
    int device_index(const std::string& n) const;   // -1 if unknown

  private:
    // Name -> index of network.devices, rebuilt when a look-up finds it stale (the loader
    // and the bench edit the list): elaborating 1000 devices asks for names ~10^4 times.
    mutable std::unordered_map<std::string, int> device_names_;
};

} // namespace tte::cosim
