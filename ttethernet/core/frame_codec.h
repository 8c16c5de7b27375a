#pragma once
// Frame <-> bytes as on the wire (without preamble/SFD; with FCS), for pcap traces and tests.
//
// Layout after the 14-byte Ethernet header:
//  - PCF (EtherType 0x891d): the 28-byte AS6802 body of as6802.md §2.1, zero padding.
//  - TT/RC/BE: the 18-byte ttesim header — "TS", version 1, class, vl/flow (u16), seq (u32),
//    created (u64, ps) — then application data, then zero padding.
// All multi-byte fields big-endian. The last 4 bytes are the IEEE 802.3 CRC-32.
#include <cstddef>
#include <cstdint>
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
// The whole frame as encode_frame writes it, but with the four FCS bytes left zero (for a
// caller that has the FCS already, e.g. a capture's cache).
std::size_t encode_frame_without_fcs(const frame& f, std::uint8_t* out);

std::uint32_t crc32_ieee(const std::uint8_t* data, std::size_t n);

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
