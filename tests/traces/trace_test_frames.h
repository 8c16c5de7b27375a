#pragma once
// Frames and a small network description shared by the traces tests.
//
//   node1 ──(0)── sw0 ──(1)── node2        100 Mbit/s links
#include <cstdint>

#include "ttethernet/core/frame.h"
#include "ttethernet/core/frame_codec.h"
#include "ttethernet/core/observer.h"

namespace tte::test {

constexpr std::uint32_t test_ct_marker = 0x03040506;   // the marker the tshark runs configure
constexpr std::uint64_t test_rate = 100'000'000;
constexpr std::uint16_t node1 = 0, sw0 = 1, node2 = 2;

inline network_names test_network() {
    network_names n;
    n.devices.push_back({"node1", false, {{"sw0", test_rate}}});
    n.devices.push_back({"sw0", true, {{"node1", test_rate}, {"node2", test_rate}}});
    n.devices.push_back({"node2", false, {{"sw0", test_rate}}});
    return n;
}

inline mac_address station_mac(std::uint16_t device) {
    return mac_address::from_u64(0x020000000000ULL | (device + 1u));   // locally administered unicast
}

// 802.3 length field of a frame of `size` bytes incl. FCS: the bytes after the header.
inline std::uint16_t length_field(std::uint16_t size) {
    return static_cast<std::uint16_t>(size - eth_header_bytes - fcs_bytes);
}

inline frame_ref critical_frame(frame_pool& pool, traffic_class cls, std::uint16_t vl, std::uint16_t size,
                                std::uint32_t seq = 0) {
    frame_ref f = pool.acquire();
    f->cls = cls;
    f->vl = vl;
    f->seq = seq;
    f->size = size;
    f->dst = mac_address::critical(test_ct_marker, vl);
    f->src = station_mac(node1);
    f->ethertype = length_field(size);
    f->created = 1'000'000 + seq;
    f->source_device = node1;
    return f;
}

inline frame_ref be_frame(frame_pool& pool, std::uint16_t flow, std::uint16_t size, std::uint32_t seq = 0) {
    frame_ref f = pool.acquire();
    f->cls = traffic_class::be;
    f->vl = flow;
    f->seq = seq;
    f->size = size;
    f->dst = station_mac(node2);
    f->src = station_mac(node1);
    f->ethertype = ethertype_be_default;
    f->source_device = node1;
    return f;
}

inline frame_ref pcf_frame(frame_pool& pool, std::uint16_t ct_id, const pcf_fields& fields) {
    frame_ref f = pool.acquire();
    f->cls = traffic_class::pcf;
    f->vl = ct_id;
    f->size = min_frame_bytes;
    f->dst = mac_address::critical(test_ct_marker, ct_id);
    f->src = station_mac(node1);
    f->ethertype = ethertype_pcf;
    f->pcf = fields;
    f->source_device = node1;
    return f;
}

} // namespace tte::test
