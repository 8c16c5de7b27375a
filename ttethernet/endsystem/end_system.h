#pragma once
// The TTEthernet controller of a node (an end system), with one port per channel (PCFs go
// out on every port; each VL and flow leaves on the port of its route's first hop).
//
// Sending: TT VLs are dispatched at their offset in every period of the local clock
// (execSched of paper Table 1); RC VLs are produced by the application every `interval`
// and shaped by the port to one frame per BAG; BE flows are generated with fixed or
// uniformly drawn gaps. Receiving: TT frames are checked against their receive window
// (one frame per period), RC frames against the policing gap BAG - jitter, BE frames
// against the own MAC address; accepted frames are delivered to the host (observer).
//
// Host software latency (software_latency.h): frames of the classes the profile names reach
// the port latency(size) after the host handed them over (frame.created); the TT dispatch
// and the RC/BE production times stay where the configuration puts them.
//
// Application data: with a host (set_host), TT and RC frames carry the host's current
// payload of their VL (host_if::payload_for, at most the room of the frame and 64 B), and
// accepted TT/RC frames are handed to the host (host_if::delivered). Without a host, frames
// carry no data. The timing of the traffic always comes from the VL configuration.
#include <cstdint>
#include <vector>

#include "ttethernet/core/random.h"
#include "ttethernet/core/software_latency.h"
#include "ttethernet/device/tte_device.h"
#include "ttethernet/schedule/acceptance.h"
#include "ttethernet/endsystem/host_if.h"

namespace tte {

struct es_tt_send {
    std::uint16_t id = 0;
    std::uint16_t port = 0;   // the port of the route's first hop
    ps_t period = 0;
    ps_t offset = 0;
    std::uint32_t size = 0;
};
struct es_rc_send {
    std::uint16_t id = 0;
    std::uint16_t port = 0;
    ps_t bag = 0;
    ps_t interval = 0;   // application production interval
    ps_t start = 0;
    std::uint32_t size = 0;
    std::uint8_t priority = 0;
    std::uint32_t capacity = 16;
};
struct es_be_flow {
    std::uint16_t flow = 0;
    std::uint16_t port = 0;
    mac_address dst;
    std::uint32_t size = 0;
    ps_t interval_min = 0, interval_max = 0;   // fixed when equal
    ps_t start = 0;
};
struct es_tt_receive {
    std::uint16_t id = 0;
    ps_t period = 0;
    ps_t window_start = 0, window_end = 0;
};
struct es_rc_receive {
    std::uint16_t id = 0;
    ps_t min_gap = 0;   // BAG - jitter
};

struct end_system_params {
    mac_address mac;
    ct_filter ct;
    std::uint64_t seed = 1;   // BE gap draws: stream (seed, device name / flow)
    std::vector<es_tt_send> tt_send;
    std::vector<es_rc_send> rc_send;
    std::vector<es_be_flow> be_flows;
    std::vector<es_tt_receive> tt_receive;
    std::vector<es_rc_receive> rc_receive;
    // With a synchronisation role, TT frames are dispatched only in these states (as6802.md
    // §10 leaves it open; default SYNC and STABLE). Without a role, always.
    std::vector<sync_state> tt_dispatch_states{sync_state::sync, sync_state::stable};
    software_latency host_latency;   // none by default
};

class end_system : public tte_device {
  public:
    end_system(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
               const std::vector<port_spec>& ports, const end_system_params& p);

    void receive(std::uint16_t port, frame_ref f, ps_t first_bit, ps_t last_bit) override;
    // The node's application (null: none). Set before the simulation starts.
    void set_host(host_if* h) { host_ = h; }

    // Babbling-idiot fault: from now on, frames of TT or RC VL `vl` (one this end system
    // sends) go out every `interval` of local time, straight to the port as a faulty
    // controller would send them: no shaping, no schedule (the VL's own traffic goes on as
    // configured). Each carries frame.fault = `fault`, sequence numbers from babble_seq_base.
    // Returns false if the end system sends no such VL.
    bool start_babble(std::uint16_t vl, ps_t interval, std::uint8_t fault);
    void stop_babble();
    static constexpr std::uint32_t babble_seq_base = 0x80000000u;

  private:
    enum kind : std::uint32_t { tt_dispatch, rc_produce, be_produce, tt_handover, rc_handover, be_handover, babble_send };
    void on_powered_on() override;
    void on_sync_state(sync_state from, sync_state to) override;
    void on_action(ps_t local_time, action& a) override;
    bool tt_allowed(sync_state s) const;
    // (Re)start the TT schedule from the current local time: each VL at its next offset.
    void plan_tt();
    frame_ref make_frame(traffic_class cls, std::uint16_t vl, std::uint32_t seq, std::uint32_t size);
    ps_t draw_gap(std::size_t flow);
    void fill_payload(frame& f);
    void deliver(const frame& f, ps_t last_bit);
    // The controller takes the frame from the host: now, or after the host's software latency.
    void hand_over(kind k, std::uint32_t index, frame_ref f, ps_t local_time);
    void send_tt(std::uint32_t index, frame_ref f);
    void queue_rc(std::uint32_t index, frame_ref f);
    void queue_be(std::uint32_t index, frame_ref f);

    // What a reception reads (besides the VL's entry): the host, the CT-ID indexes and the
    // receive rules, then the MAC and CT marker at the start of params_, from a line's start
    // (they were five lines apart in a large network's cold objects, each a miss per frame).
    alignas(64) host_if* host_ = nullptr;
    // Receive state per received VL, in CT-ID order; the index finds a CT-ID's entry.
    ct_id_index tt_rx_ids_, rc_rx_ids_;
    std::vector<tt_acceptance> tt_rx_;
    std::vector<rc_policer> rc_rx_;
    end_system_params params_;
    // Per sent VL and flow (in the order of end_system_params' tt_send, rc_send, be_flows,
    // which params_ no longer holds): its parameters and its running state in one entry, so
    // that producing and handing over a frame reads one place (in a large network each of the separate vectors of sequence numbers, queue
    // indices and random streams was another cache miss per frame).
    struct tt_source {
        es_tt_send vl;
        std::uint32_t seq = 0;
    };
    struct rc_source {
        es_rc_send vl;
        std::uint32_t seq = 0;
        int queue = -1;                          // the port's queue of this VL
    };
    struct be_source {
        es_be_flow flow;
        std::uint32_t seq = 0;
        random_stream rng;                       // the gaps between frames
    };
    std::vector<tt_source> tt_src_;
    std::vector<rc_source> rc_src_;
    std::vector<be_source> be_src_;
    std::int64_t tt_epoch_ = 0;                  // TT dispatch actions of an older plan are void
    struct babble_state {
        traffic_class cls = traffic_class::tt;
        std::uint16_t vl = 0, port = 0;
        std::uint32_t size = 0;
        ps_t interval = 0;
        std::uint8_t fault = 0;
        std::uint32_t seq = babble_seq_base;
        std::int64_t epoch = 0;   // babble actions of an earlier fault are void
    } babble_;
};

} // namespace tte
