#pragma once
// 48-bit MAC addresses, and the critical-traffic split of the destination address
// (as6802.md §1.1): bytes 0..3 = CT marker, bytes 4..5 = CT-ID, big-endian.
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace tte {

struct mac_address {
    std::array<std::uint8_t, 6> bytes{};

    // Inline: every critical frame and every PCF is addressed so when it is made.
    static mac_address from_u64(std::uint64_t v) {
        mac_address m;
        for (int i = 5; i >= 0; --i) {
            m.bytes[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v & 0xff);
            v >>= 8;
        }
        return m;
    }
    // Inline: every frame is classified (CT marker, CT-ID) and compared at every hop.
    std::uint64_t to_u64() const {
        return (std::uint64_t{bytes[0]} << 40) | (std::uint64_t{bytes[1]} << 32) | (std::uint64_t{bytes[2]} << 24) |
               (std::uint64_t{bytes[3]} << 16) | (std::uint64_t{bytes[4]} << 8) | std::uint64_t{bytes[5]};
    }
    static mac_address critical(std::uint32_t ct_marker, std::uint16_t ct_id) {
        return from_u64((static_cast<std::uint64_t>(ct_marker) << 16) | ct_id);
    }
    static mac_address broadcast() { return from_u64(0xffffffffffffULL); }

    std::uint32_t marker_field() const { return static_cast<std::uint32_t>(to_u64() >> 16); }
    std::uint16_t ct_id_field() const { return static_cast<std::uint16_t>(to_u64() & 0xffff); }
    bool is_multicast() const { return (bytes[0] & 1) != 0; }

    // "0A-00-00-00-00-01" (also accepts ':' separators when parsing).
    std::string to_string() const;
    static std::optional<mac_address> parse(std::string_view text);

    // Two loads a side (four bytes and two; no memcmp call, no byte-wise packing); the
    // ordering below packs big-endian to keep the byte-wise order.
    friend bool operator==(const mac_address& a, const mac_address& b) {
        std::uint32_t a4, b4;
        std::uint16_t a2, b2;
        std::memcpy(&a4, a.bytes.data(), 4);
        std::memcpy(&b4, b.bytes.data(), 4);
        std::memcpy(&a2, a.bytes.data() + 4, 2);
        std::memcpy(&b2, b.bytes.data() + 4, 2);
        return ((a4 ^ b4) | std::uint32_t(a2 ^ b2)) == 0;
    }
    friend bool operator!=(const mac_address& a, const mac_address& b) { return !(a == b); }
    friend bool operator<(const mac_address& a, const mac_address& b) { return a.to_u64() < b.to_u64(); }
};

// CT classification rule of as6802.md §1.1.
struct ct_filter {
    std::uint32_t marker = 0;
    std::uint32_t mask = 0xffffffff;
    bool is_critical(const mac_address& dst) const {
        return (dst.marker_field() & mask) == (marker & mask);
    }
};

} // namespace tte
