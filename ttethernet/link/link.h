#pragma once
// A full-duplex Ethernet link: two independent one-way halves (gem5 EtherLink, ns-3
// channel). Each half owns the propagation delay and the in-flight frames and has one
// calendar entry armed for the head frame: one event per frame per hop.
#include <cstdint>
#include <string>

#include <systemc>

#include "ttethernet/core/calendar.h"
#include "ttethernet/core/observer.h"
#include "ttethernet/core/random.h"
#include "ttethernet/core/ring.h"
#include "ttethernet/link/eth_protocol.h"

namespace tte {

struct link_params {
    std::uint64_t rate_bps = 100'000'000;
    ps_t propagation = 0;
};

class link_half : public sc_core::sc_module, private eth_receiver_if, private eth_sender_if {
  public:
    eth_target_socket in;       // bound by the transmitting port
    eth_initiator_socket out;   // bound to the receiving port

    link_half(sc_core::sc_module_name name, const link_params& p);
    std::uint64_t activations() const { return activations_; }
    // Drops are reported as seen by the transmitting port `sender`.
    void set_observer(network_observer* o, port_id sender) {
        observer_ = o;
        sender_ = sender;
    }
    // A cut link (fault): frames on the wire are lost, and so is every frame sent while it
    // is down; each is reported as a drop with reason link_down.
    void set_down(bool down);
    bool down() const { return down_; }
    // The receiving end, for faults seen there (corruption).
    void set_receiver(network_observer* o, port_id receiver) {
        rx_observer_ = o;
        receiver_ = receiver;
    }
    // Corruption fault: from now on every `every`-th frame that arrives has a bad FCS, or,
    // with a stream, each frame with probability ppm / 10^6 drawn from `rng` (owned by the
    // caller); the receiver discards it (reported at the receiving port: on_corrupt, drop
    // bad_fcs). every = 0 and no stream end the fault.
    void set_corruption(std::uint32_t every, random_stream* rng = nullptr, std::uint32_t ppm = 0) {
        corrupt_every_ = every;
        corrupt_count_ = 0;
        corrupt_rng_ = rng;
        corrupt_ppm_ = ppm;
    }

  private:
    struct in_flight {
        ps_t last_bit_arrival = 0;
        eth_transaction txn;
    };
    void b_transport(eth_transaction& txn, sc_core::sc_time& delay) override;
    void accept(eth_transaction& txn);   // b_transport's work, also the direct entry point
    eth_direct direct() override {
        return {[](void* self, eth_transaction& txn) { static_cast<link_half*>(self)->accept(txn); }, this};
    }
    void end_of_elaboration() override { out_direct_ = direct_peer(out.operator->()); }
    void deliver();
    void arm_head();

    bool corrupts();

    // What every frame reads, in three cache lines from a line's start (a large network
    // misses each line at each visit), the frames in flight among them.
    alignas(64) ring<in_flight, 2> flight_;   // rarely more than two frames on the wire
    timer head_arrives_;
    eth_direct out_direct_;   // the receiving port's entry point (see eth_direct)
    wire_timing timing_;
    link_params params_;
    std::uint64_t activations_ = 0;
    bool down_ = false;
    std::uint32_t corrupt_every_ = 0, corrupt_count_ = 0;
    random_stream* corrupt_rng_ = nullptr;

    std::uint32_t corrupt_ppm_ = 0;
    network_observer* observer_ = nullptr;
    port_id sender_;
    network_observer* rx_observer_ = nullptr;
    port_id receiver_;
};

class link : public sc_core::sc_module {
  public:
    link_half a_to_b;
    link_half b_to_a;
    link(sc_core::sc_module_name name, const link_params& p);
    void set_down(bool down) {
        a_to_b.set_down(down);
        b_to_a.set_down(down);
    }
};

} // namespace tte
