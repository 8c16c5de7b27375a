#pragma once
// The scale series of `ttesim bench`: a cascaded star of N end systems, generated as scenario
// text so that it goes through the same loader (and its schedule and routing checks) as every
// hand-written file.
//
//                                core                   no sync role, static forwarding
//                 1 Gbit/s /      |       \ 1 Gbit/s
//                    leaf0      leaf1 ... leaf(N/16-1)  one switch per 16 end systems, CM each
//       100 Mbit/s /  ...  | (16 links)
//              es0 ... es15                             SM: the first end system of a leaf, SC: the rest
//
// Traffic of end system i (leaf l = i / 16, position p = i % 16, "local +k" = the end
// system at position (p + k) % 16 of the same leaf, "remote" = position p of leaf l + 1,
// or local +8 when there is a single leaf):
//  - 4 TT VLs, periods 1, 2, 5, 10 ms, 64/128/256/64 B, to local +1, +2, +8, +9;
//  - 2 RC VLs: BAG 1 ms 128 B to local +1, BAG 4 ms 512 B to remote (over the core);
//  - 1 BE flow of 1518 B frames at 30 % of its link: odd i to remote, even i to local +1.
// Every route is written out. TT offsets are chosen greedily so that on every egress port
// the TT transmissions (frame + IFG) are disjoint modulo 1 ms — every period is a multiple
// of 1 ms, so they are then disjoint over the whole cluster cycle — and stay in
// [250 us, 950 us) of each millisecond, clear of the PCF traffic at the start of every
// integration cycle.
//
// Synchronisation (AS6802, 1 ms integration cycle, precision 1 us, drifts 5..50 ppm): the
// model synchronises clusters whose SMs and SCs are linked directly to their CM, so every
// leaf is a cluster of its own and TT traffic stays inside its leaf (its windows need the
// leaf's time base); RC and BE, which need no global time, cross the core. AS6802 has 32
// membership bits: SM k (on leaf k, k < 32) is also linked to leaves k + 32, k + 64, k + 96
// when they exist (an end system has at most 4 ports), so at most 2048 end systems. Each
// CM sees one SM, so every threshold that asks for a synchronised membership is 1. The core
// has no role and relays no CM's PCFs to another CM (tte_switch.h): the clusters stay apart.
#include <string>

#include "ttethernet/core/time.h"

namespace tte::cosim {

struct scale_network_options {
    int end_systems = 16;        // a multiple of 16, 16 .. 2048
    ps_t duration = ps_per_s;
    std::uint64_t seed = 1;
};

// The scenario text (YAML). Throws std::invalid_argument for an unsupported size.
std::string scale_network_yaml(const scale_network_options& o);

} // namespace tte::cosim
