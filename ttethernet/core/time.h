#pragma once
// Time and wire arithmetic in integer picoseconds.
//
// The kernel runs at 1 ps resolution (set once in main/test support). Model code keeps
// times as ps_t and converts to sc_time only at the kernel boundary, so that no sc_time
// exists before sc_set_time_resolution and every rate in use (10 Mbit/s .. 10 Gbit/s)
// gives exact bit times.
#include <cstdint>

#include <systemc>

namespace tte {

using ps_t = std::int64_t;

constexpr ps_t ps_per_ns = 1000;
constexpr ps_t ps_per_us = 1000 * ps_per_ns;
constexpr ps_t ps_per_ms = 1000 * ps_per_us;
constexpr ps_t ps_per_s = 1000 * ps_per_ms;

// Ethernet framing overheads (IEEE 802.3).
constexpr std::uint32_t preamble_sfd_bytes = 8;
constexpr std::uint32_t ifg_bytes = 12;
constexpr std::uint32_t min_frame_bytes = 64;   // incl. FCS
constexpr std::uint32_t max_frame_bytes = 1518; // incl. FCS, untagged
constexpr std::uint32_t eth_header_bytes = 14;
constexpr std::uint32_t fcs_bytes = 4;

// Time to put `bytes` on a wire of `rate_bps`, exact in ps for every rate that divides
// 8e12 (all standard Ethernet rates).
constexpr ps_t byte_time(std::uint64_t bytes, std::uint64_t rate_bps) {
    return static_cast<ps_t>(bytes * 8ULL * 1000000000000ULL / rate_bps);
}

// First bit of the preamble to last bit of the FCS, for a frame of `frame_bytes` (incl. FCS).
// Frames shorter than the minimum are padded.
constexpr ps_t frame_wire_time(std::uint32_t frame_bytes, std::uint64_t rate_bps) {
    const std::uint32_t padded = frame_bytes < min_frame_bytes ? min_frame_bytes : frame_bytes;
    return byte_time(preamble_sfd_bytes + padded, rate_bps);
}

// Frame plus the inter-frame gap: how long the transmitter is occupied.
constexpr ps_t frame_slot_time(std::uint32_t frame_bytes, std::uint64_t rate_bps) {
    return frame_wire_time(frame_bytes, rate_bps) + byte_time(ifg_bytes, rate_bps);
}

inline sc_core::sc_time to_sc(ps_t t) {
    return sc_core::sc_time::from_value(static_cast<sc_dt::uint64>(t));
}
// The kernel's time. sc_time_stamp() is a library call; the simcontext's time_stamp() is
// inline, and the model asks for the time several times per frame.
inline ps_t kernel_now_ps() { return static_cast<ps_t>(sc_core::sc_get_curr_simcontext()->time_stamp().value()); }

namespace detail {
// While the network calendar runs ahead of the kernel (calendar.h: through entries that no
// SystemC process can observe, up to the kernel's next activity), the instant of the entry
// being served; -1 otherwise.
inline ps_t network_now = -1;
} // namespace detail

// The current instant as the model sees it: the kernel's time, or the calendar's while it
// runs ahead.
inline ps_t now_ps() {
    const ps_t ahead = detail::network_now;
    return ahead >= 0 ? ahead : kernel_now_ps();
}

} // namespace tte
