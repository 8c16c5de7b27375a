#pragma once
// The TLM-2.0 protocol of an Ethernet wire (style.md §5.4): our own payload type, so an
// Ethernet socket cannot be bound to a memory-mapped one by mistake.
//
// A transmitting port calls b_transport(start) at the instant the first bit leaves and,
// for preemption, b_transport(abort) when it cuts the frame short. The link calls the
// receiving port's b_transport(start) at the instant the last bit arrives. b_transport
// never waits, so SC_METHODs may call it; `delay` is always zero.
#include <cstdint>

#include <tlm>

#include "ttethernet/core/frame.h"

namespace tte {

// byte_time / frame_wire_time / frame_slot_time of one rate. Every frame needs several of
// them; when the rate divides 8e12 (every standard rate) a byte takes a whole number of ps
// and they are one multiplication instead of a 64-bit division each. Same values.
class wire_timing {
  public:
    explicit wire_timing(std::uint64_t rate_bps)
        : rate_bps_(rate_bps),
          ps_per_byte_(rate_bps > 0 && ps_bits_per_byte % rate_bps == 0 ? static_cast<ps_t>(ps_bits_per_byte / rate_bps) : 0) {}
    ps_t bytes(std::uint64_t n) const { return ps_per_byte_ ? static_cast<ps_t>(n) * ps_per_byte_ : byte_time(n, rate_bps_); }
    ps_t wire(std::uint32_t frame_bytes) const {
        const std::uint32_t padded = frame_bytes < min_frame_bytes ? min_frame_bytes : frame_bytes;
        return bytes(preamble_sfd_bytes + padded);
    }
    ps_t slot(std::uint32_t frame_bytes) const { return wire(frame_bytes) + bytes(ifg_bytes); }

  private:
    static constexpr std::uint64_t ps_bits_per_byte = 8ULL * 1000000000000ULL;   // 8 bits x 1e12 ps/s
    std::uint64_t rate_bps_;
    ps_t ps_per_byte_;   // 0: the rate does not divide 8e12, divide every time
};

enum class eth_command : std::uint8_t { start, abort };

struct eth_transaction {
    eth_command command = eth_command::start;
    frame_ref frame;
    ps_t first_bit = 0;   // when the first bit left the transmitter
};

struct eth_protocol {
    using tlm_payload_type = eth_transaction;
    using tlm_phase_type = tlm::tlm_phase;
};

using eth_initiator_socket = tlm::tlm_initiator_socket<32, eth_protocol>;
using eth_target_socket = tlm::tlm_target_socket<32, eth_protocol>;

// A receiver's own entry point for b_transport, for its sender to call without the socket.
// Why: a call through the socket is virtual through sc_interface's virtual base; it reads
// the receiver's object at two places (its vtable pointers) besides the fields the
// transport itself uses. In a large network each of those is a cache miss, twice per hop.
// The same function runs either way.
struct eth_direct {
    void (*fn)(void* self, eth_transaction& txn) = nullptr;
    void* self = nullptr;
};

// Receiving side of a wire: only b_transport is meaningful. (The TLM convenience sockets
// assume the generic payload's memory manager, so we bind the interfaces directly.)
class eth_receiver_if : public tlm::tlm_fw_transport_if<eth_protocol> {
  public:
    // The receiver's entry point for direct calls; none by default (b_transport only).
    virtual eth_direct direct() { return {}; }
    tlm::tlm_sync_enum nb_transport_fw(eth_transaction&, tlm::tlm_phase&, sc_core::sc_time&) override {
        return tlm::TLM_COMPLETED;
    }
    bool get_direct_mem_ptr(eth_transaction&, tlm::tlm_dmi&) override { return false; }
    unsigned int transport_dbg(eth_transaction&) override { return 0; }
};

// Sending side of a wire: a wire has no backward path.
class eth_sender_if : public tlm::tlm_bw_transport_if<eth_protocol> {
  public:
    tlm::tlm_sync_enum nb_transport_bw(eth_transaction&, tlm::tlm_phase&, sc_core::sc_time&) override {
        return tlm::TLM_COMPLETED;
    }
    void invalidate_direct_mem_ptr(sc_dt::uint64, sc_dt::uint64) override {}
};

// Hands `txn` to the receiver: by its direct entry point when it has one, else by the socket.
template <typename Socket>
inline void transport(const eth_direct& d, Socket& socket, eth_transaction& txn) {
    if (d.fn) {
        d.fn(d.self, txn);
        return;
    }
    sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
    socket->b_transport(txn, zero);
}

// The direct entry point of a bound initiator socket's peer (after binding, e.g. in
// end_of_elaboration); an empty one when the peer has none, and transport() uses the socket.
inline eth_direct direct_peer(tlm::tlm_fw_transport_if<eth_protocol>* peer) {
    auto* receiver = dynamic_cast<eth_receiver_if*>(peer);
    return receiver ? receiver->direct() : eth_direct{};
}

} // namespace tte
