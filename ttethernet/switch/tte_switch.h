#pragma once
// A TTEthernet switch: store-and-forward with a constant technology latency.
//
// TT: a frame is accepted if it arrives inside its VL's receive window (one per period);
// it is then sent on each egress port at that port's scheduled send offset of the same
// period. RC: a frame is accepted if its gap to the last accepted frame of its VL is at
// least BAG - jitter (policing), then queued after the technology latency on each egress
// port, where the port shapes it to the VL's BAG again. BE: learning (or static)
// forwarding after the technology latency, flooding unknown destinations.
// Every frame not forwarded is reported as a drop with its reason.
// PCFs: a switch with a synchronisation role hands them to the role; a switch without one
// relays them on every other port, except that a PCF from a CM is not relayed to another
// CM: a CM's compressed frames are for its SMs and SCs, and another CM would take them for
// the INs of a foreign cluster (as6802.md §3.4: CMs compress the SMs' frames). This keeps
// clusters joined by a plain switch (the leaves of a cascaded star) apart.
#include <cstdint>
#include <utility>
#include <vector>

#include "ttethernet/core/ring.h"
#include "ttethernet/device/tte_device.h"
#include "ttethernet/schedule/acceptance.h"
#include "ttethernet/switch/mac_table.h"

namespace tte {

struct sw_tt_vl {
    std::uint16_t id = 0;
    ps_t period = 0;
    ps_t window_start = 0, window_end = 0;
    std::vector<std::pair<std::uint16_t, ps_t>> egress;   // (port, send offset from the period start)
};
struct sw_rc_vl {
    std::uint16_t id = 0;
    ps_t min_gap = 0;              // policing: BAG - jitter
    ps_t egress_bag = 0;           // shaping on the egress ports
    std::uint8_t priority = 0;
    std::uint32_t capacity = 16;
    std::vector<std::uint16_t> egress;
};

struct switch_params {
    ct_filter ct;
    ps_t technology_latency = 8 * ps_per_us;
    bool learning = true;
    std::vector<std::pair<mac_address, std::uint16_t>> static_table;   // used when !learning
    std::vector<sw_tt_vl> tt;
    std::vector<sw_rc_vl> rc;
    std::vector<bool> cm_peer;   // per port: the device at the other end is a CM (PCF relay)
};

class tte_switch : public tte_device {
  public:
    tte_switch(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
               const std::vector<port_spec>& ports, const switch_params& p);
    void receive(std::uint16_t port, frame_ref f, ps_t first_bit, ps_t last_bit) override;

  private:
    enum kind : std::uint32_t { tt_send };
    void on_action(ps_t local_time, action& a) override;
    void receive_tt(std::size_t vl, std::uint16_t port, frame_ref f, ps_t local);
    void receive_rc(std::size_t vl, std::uint16_t port, frame_ref f, ps_t local);
    void forward_be(std::uint16_t in_port, frame_ref f);
    void release_delayed();

    switch_params params_;
    // What a frame of a VL needs at this switch, per VL (in CT-ID order, as tt_ids_ and
    // rc_ids_ index them): its acceptance rule (TT receive window, RC policer) and its run of one
    // array of egress ports for all VLs. A frame reads its VL's entry and its run (two lines;
    // the VL parameters with a vector of egress ports each, and a vector of queue indices for
    // RC, were four in a large switch).
    template <class Rule>
    struct vl_state {
        Rule rule;
        std::uint32_t first_out = 0, outs = 0;
    };
    struct tt_out {
        std::uint16_t port = 0;
        ps_t send = 0;             // send offset from the period start
    };
    struct rc_out {
        std::uint16_t port = 0;
        std::int32_t queue = 0;    // the port's queue of this VL
    };
    std::vector<vl_state<tt_acceptance>> tt_state_;
    std::vector<tt_out> tt_outs_;
    std::vector<vl_state<rc_policer>> rc_state_;
    std::vector<rc_out> rc_outs_;
    // Frames in the technology-latency pipeline (constant latency keeps it in time order).
    struct delayed {
        ps_t ready = 0;
        frame_ref frame;
        std::int32_t rc_vl = -1;   // index into rc_state_, or -1 for BE
        std::uint16_t in_port = 0;
    };
    ring<delayed, 2> pipeline_;   // inline slots: see ring
    timer pipeline_head_;
    ct_id_index tt_ids_, rc_ids_;   // the CT-IDs of tt_state_ and rc_state_
    mac_table macs_;   // learned (or static)
};

} // namespace tte
