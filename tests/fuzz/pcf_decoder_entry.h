#pragma once
// Fuzz entry point of the frame decoder (tte::decode_frame: PCF body and ttesim header),
// shared by the libFuzzer target (pcf_decoder_fuzz.cpp) and the regression test
// (tests/traces/fuzz_regression_test.cpp).
//
// One input is one frame as captured (destination MAC .. FCS). The decoded fields are
// checked against an independent reading of the bytes (big-endian fields at the offsets of
// as6802.md §2.1 and frame_codec.h, a bit-by-bit CRC-32), and a decoded PCF or ttesim frame
// is encoded again: the encoder must reproduce the fields it came from. Returns "" or what
// went wrong.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "ttethernet/core/frame_codec.h"

namespace tte::fuzz {

namespace pcf_detail {
inline std::uint64_t be(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
    return v;
}
// IEEE 802.3 CRC-32, one bit at a time (reflected polynomial 0xedb88320).
inline std::uint32_t crc32_bitwise(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return ~c;
}
} // namespace pcf_detail

inline std::string check_pcf_decoder(const std::uint8_t* b, std::size_t n) {
    using pcf_detail::be;
    const auto d = decode_frame(b, n);
    if (n < 18) return d ? "decoded a frame of " + std::to_string(n) + " bytes" : "";
    if (!d) return "no decode for " + std::to_string(n) + " bytes";
    if (d->size != n) return "size " + std::to_string(d->size) + " for " + std::to_string(n) + " bytes";
    if (d->ethertype != be(b + 12, 2)) return "wrong EtherType";
    for (int i = 0; i < 6; ++i)
        if (d->dst.bytes[i] != b[i] || d->src.bytes[i] != b[6 + i]) return "wrong MAC address";
    const std::uint32_t fcs = std::uint32_t(be(b + n - 4, 1)) | std::uint32_t(be(b + n - 3, 1)) << 8 |
                              std::uint32_t(be(b + n - 2, 1)) << 16 | std::uint32_t(be(b + n - 1, 1)) << 24;
    if (d->fcs_ok != (fcs == pcf_detail::crc32_bitwise(b, n - 4))) return "wrong FCS verdict";

    const std::uint8_t* body = b + 14;
    const std::size_t body_bytes = n - 18;
    const bool is_pcf = d->ethertype == ethertype_pcf;
    if (is_pcf != (d->cls == traffic_class::pcf)) return "class and EtherType disagree";
    if (is_pcf && d->pcf.has_value() != (body_bytes >= pcf_body_bytes)) return "PCF body decoded from the wrong length";
    if (!is_pcf && d->pcf) return "PCF fields in a frame that is not a PCF";
    const bool ttesim = !is_pcf && body_bytes >= ttesim_header_bytes && body[0] == 'T' && body[1] == 'S' &&
                        body[2] == 1 && body[3] <= 2;   // TT, RC, BE
    if (d->has_ttesim_header != ttesim) return "ttesim header recognised wrongly";

    frame f;
    f.dst = d->dst;
    f.src = d->src;
    f.ethertype = d->ethertype;
    f.cls = d->cls;
    if (d->pcf) {
        const pcf_fields& p = *d->pcf;
        if (p.integration_cycle != be(body, 4) || p.membership_new != be(body + 4, 4) || p.sync_priority != body[12] ||
            p.sync_domain != body[13] || p.type != (body[14] & 0x0f) || p.transparent_clock != be(body + 20, 8))
            return "PCF fields differ from the bytes";
        f.pcf = p;
    } else if (d->has_ttesim_header) {
        if (std::uint8_t(d->cls) != body[3] || d->vl != be(body + 4, 2) || d->seq != be(body + 6, 4) ||
            static_cast<std::uint64_t>(d->created) != be(body + 10, 8))
            return "ttesim header fields differ from the bytes";
        f.vl = d->vl;
        f.seq = d->seq;
        f.created = d->created;
    } else {
        return "";
    }
    // Encode what was decoded (a frame of the same size, within the Ethernet range) and decode
    // it again: the fields must survive, and the new FCS must be right.
    if (n < min_frame_bytes || n > max_frame_bytes) return "";
    f.size = static_cast<std::uint16_t>(n);
    std::vector<std::uint8_t> out(max_frame_bytes);
    if (encode_frame(f, out.data()) != n) return "the encoder changed the frame size";
    const auto again = decode_frame(out.data(), n);
    if (!again || !again->fcs_ok) return "the encoded frame has a bad FCS";
    if (again->ethertype != d->ethertype || again->dst.bytes != d->dst.bytes || again->src.bytes != d->src.bytes)
        return "the encoded frame has other addresses";
    if (d->pcf) {
        if (!again->pcf) return "the encoded PCF decodes without its fields";
        const pcf_fields &p = *d->pcf, &q = *again->pcf;
        if (p.integration_cycle != q.integration_cycle || p.membership_new != q.membership_new ||
            p.sync_priority != q.sync_priority || p.sync_domain != q.sync_domain || p.type != q.type ||
            p.transparent_clock != q.transparent_clock)
            return "PCF fields do not survive encode(decode(x))";
    } else if (!again->has_ttesim_header || again->cls != d->cls || again->vl != d->vl || again->seq != d->seq ||
               again->created != d->created) {
        return "ttesim header does not survive encode(decode(x))";
    }
    return "";
}

} // namespace tte::fuzz
