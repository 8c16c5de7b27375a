#pragma once
// The TT schedule plan: for every TT virtual link, when each hop sends, when the frame
// arrives and which receive window the next device opens for it; and the check that no two
// TT transmissions overlap on one egress port. Pure logic on a `scenario` (no kernel), used
// by the loader's validation and by elaboration to configure schedules.
//
// Times are offsets from the start of the source's period, on the synchronised clock
// (as6802.md §6.2); a path that crosses a period boundary simply has offsets > period.
#include <cstdint>
#include <string>
#include <vector>

#include "cosim/scenario/scenario.h"

namespace tte::cosim {

struct tt_hop_plan {
    std::string device, next;       // transmitting device, receiving device
    ps_t send = 0;                  // first bit leaves `device`
    ps_t arrival = 0;               // last bit at `next` with perfect clocks
    ps_t window_start = 0, window_end = 0;   // receive window at `next`
    std::uint64_t rate_bps = 0;
    ps_t propagation = 0;
};

struct tt_vl_plan {
    std::uint16_t id = 0;
    ps_t period = 0;
    std::uint32_t size = 0;
    // Breadth-first from the source; each (device, next) pair once even for multicast.
    std::vector<tt_hop_plan> hops;
};

// Late-arrival allowance in a receive window for frames sent by a device with `policy`
// (as6802.md §6.4): timely block 0; shuffling one maximum frame plus IFG (a BE frame may be
// in progress when the TT send time comes); preemption one IFG (the aborted frame's gap).
ps_t egress_allowance(egress_policy policy, std::uint64_t rate_bps);

// Plans every TT VL of `s` along s.network.virtual_links[].routes:
//  - the source sends at vl.offset, plus its host's software latency for the frame size
//    when that applies to TT (device_config::host_latency);
//  - hop u->v: arrival = send(u) + frame_wire_time(size, rate) + propagation;
//  - window at v = vl.schedule[v].window if given, else
//    [arrival - precision, arrival + precision + egress_allowance(policy(u), rate)];
//  - a switch v sends on all its outgoing hops at vl.schedule[v].send if given, else at
//    window_end(v) + technology_latency(v).
// Expects routes that are paths of links (as the loader validates); a hop without a link
// is skipped.
std::vector<tt_vl_plan> plan_tt(const scenario& s);

// Two TT transmissions of different VLs overlapping on one egress port.
struct tt_conflict {
    std::uint16_t vl_a = 0, vl_b = 0;   // vl_b's transmission starts inside vl_a's, at `at`
    std::string device, next;           // the egress port: device towards next
    ps_t at = 0;                        // start of the overlap, in [0, cluster cycle)
};

// On each (device, next) egress every TT VL occupies
// [send + k*period, send + k*period + frame_slot_time(size, rate)) modulo the cluster cycle,
// k = 0 .. cluster/period - 1. Reports each pair of VLs that intersect on the circle, once per
// port (at the earliest overlap), ordered by port as first met in `plan` then by time.
// vl_a is the VL whose transmission starts first (or the lower id when they start together).
// Cost is proportional to the number of transmissions per cluster cycle.
std::vector<tt_conflict> find_tt_conflicts(const scenario& s, const std::vector<tt_vl_plan>& plan);

// Transmissions per cluster cycle over all hops of `plan` (the cost of find_tt_conflicts);
// saturates at UINT64_MAX.
std::uint64_t tt_transmissions_per_cluster(const scenario& s, const std::vector<tt_vl_plan>& plan);

} // namespace tte::cosim
