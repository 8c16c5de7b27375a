#pragma once
// Frame <-> bytes as on the wire (without preamble/SFD; with FCS), for pcap traces and tests.
//
// Layout after the 14-byte Ethernet header:
//  - PCF (EtherType 0x891d): the 28-byte AS6802 body of as6802.md §2.1, zero padding.
//  - TT/RC/BE: the 18-byte ttesim header — "TS", version 1, class, vl/flow (u16), seq (u32),
//    created (u64, ps) — then application data, then zero padding.
// All multi-byte fields big-endian. The last 4 bytes are the IEEE 802.3 CRC-32.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>

#include "ttethernet/core/frame.h"

namespace tte {

constexpr std::uint16_t ethertype_pcf = 0x891d;
constexpr std::uint16_t ethertype_be_default = 0x88b5;
constexpr std::uint32_t pcf_body_bytes = 28;

// Writes frame.size bytes (>= 64) into out (capacity >= max_frame_bytes). Returns the count.
std::size_t encode_frame(const frame& f, std::uint8_t* out);
// The same frame, but only its first `limit` bytes need to be right (a pcap snap length):
// padding beyond the limit is not filled, and the FCS is computed only when the limit reaches
// into it. Returns the frame's full length; out needs max_frame_bytes of capacity.
std::size_t encode_frame_prefix(const frame& f, std::uint8_t* out, std::size_t limit);
// True when a and b have the same bytes on the wire: it compares what the encoder reads
// (addresses, EtherType, size, class; a PCF's body fields; else VL, sequence, creation time
// and the application data), nothing else. (encode_frame(a) == encode_frame(b) follows;
// the converse too, unless application data longer than the frame holds differs beyond it.)
// A capture's cache of encoded frames relies on it.
inline bool same_wire_bytes(const frame& a, const frame& b) {
    // The fields encode() reads, in the same cases; each group compared without a branch
    // per field (a capture calls this for most records).
    if (((a.ethertype ^ b.ethertype) | (a.size ^ b.size) | int(a.cls != b.cls)) != 0 || a.dst != b.dst || a.src != b.src)
        return false;
    if (a.cls == traffic_class::pcf)
        return ((a.pcf.integration_cycle ^ b.pcf.integration_cycle) | (a.pcf.membership_new ^ b.pcf.membership_new) |
                std::uint32_t(a.pcf.sync_priority ^ b.pcf.sync_priority) | std::uint32_t(a.pcf.sync_domain ^ b.pcf.sync_domain) |
                std::uint32_t((a.pcf.type ^ b.pcf.type) & 0x0f)) == 0 &&
               a.pcf.transparent_clock == b.pcf.transparent_clock;
    return ((a.vl ^ b.vl) | (a.seq ^ b.seq) | std::uint32_t(a.data_len ^ b.data_len)) == 0 && a.created == b.created &&
           (a.data_len == 0 ||
            std::memcmp(a.data.data(), b.data.data(), std::min<std::size_t>(a.data_len, a.data.size())) == 0);
}

std::uint32_t crc32_ieee(const std::uint8_t* data, std::size_t n);
// The same by the tables alone: what a processor without PCLMULQDQ computes (for tests).
std::uint32_t crc32_ieee_by_tables(const std::uint8_t* data, std::size_t n);
// crc32_ieee(data, n) for data whose bytes from `content` on are all zero: a long run of
// them costs one product instead of a step per eight bytes.
std::uint32_t crc32_ieee_zero_padded(const std::uint8_t* data, std::size_t content, std::size_t n);

// What a capture tells about a frame written by encode_frame (or by another tool).
struct decoded_frame {
    mac_address dst, src;
    std::uint16_t ethertype = 0;
    std::size_t size = 0;           // bytes incl. FCS
    bool fcs_ok = false;
    bool has_ttesim_header = false;
    traffic_class cls = traffic_class::be;
    std::uint16_t vl = 0;
    std::uint32_t seq = 0;
    ps_t created = 0;
    std::optional<pcf_fields> pcf;
};
// `bytes` includes the FCS. Returns nullopt for fewer than 18 bytes.
std::optional<decoded_frame> decode_frame(const std::uint8_t* bytes, std::size_t n);

} // namespace tte
