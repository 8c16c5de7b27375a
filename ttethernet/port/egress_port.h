#pragma once
// One port of a TTEthernet device: the transmitter with its queues and the receiver.
//
// Egress arbitration is TT > PCF > RC > BE (as6802.md §6.1). TT frames are handed over at
// their scheduled instant (send_tt) and go out at once when the port is free. How TT meets
// the event-triggered classes is the port's integration policy (as6802.md §6.4):
//  - timely block: a PCF/RC/BE frame starts only if it ends, IFG and margin included,
//    before the next TT reservation of this port; TT latency is therefore constant;
//  - shuffling: a TT frame waits for the frame in progress (at most one maximum frame);
//  - preemption: a TT frame aborts a lower-class frame in progress; after an IFG the TT
//    frame goes out and the aborted frame is later sent again whole.
// RC frames are shaped per VL: one frame per BAG at most (bag 0 = no shaping).
// The port has no process of its own for idle time: it arms its wake-up (a calendar entry)
// only when something is queued, so an idle port costs nothing.
#include <cstdint>
#include <limits>
#include <vector>

#include <systemc>

#include "ttethernet/clock/local_clock.h"
#include "ttethernet/core/calendar.h"
#include "ttethernet/core/inline_vector.h"
#include "ttethernet/core/observer.h"
#include "ttethernet/core/ring.h"
#include "ttethernet/link/eth_protocol.h"

namespace tte {

enum class integration_policy : std::uint8_t { timely_block, shuffling, preemption };
const char* to_string(integration_policy p);

// A TT transmission window of this port, in local time within the cluster cycle.
struct tt_reservation {
    ps_t start = 0;
    ps_t length = 0;   // frame slot time incl. IFG
};

// The index of the first of `slots` (sorted, non-overlapping) that has not ended at `phase`,
// slots.size() if every one has.
std::size_t first_unended_reservation(const std::vector<tt_reservation>& slots, ps_t phase);

struct port_params {
    std::uint64_t rate_bps = 100'000'000;
    integration_policy policy = integration_policy::timely_block;
    ps_t timely_block_margin = 0;
    std::uint32_t be_capacity = 256;     // frames
    std::uint32_t pcf_capacity = 16;     // frames
    ps_t link_delay = 0;                 // propagation of the outgoing link (PCF transparent clock)
    ps_t cluster_cycle = 0;              // 0: no TT on this port
    std::vector<tt_reservation> tt_slots;   // sorted, non-overlapping, within [0, cluster_cycle)
};

// What a port hands received frames to (its device).
class frame_receiver {
  public:
    virtual ~frame_receiver() = default;
    virtual void receive(std::uint16_t port, frame_ref f, ps_t first_bit, ps_t last_bit) = 0;
};

class egress_port : public sc_core::sc_module, private eth_receiver_if, private eth_sender_if {
  public:
    eth_initiator_socket tx;
    eth_target_socket rx;

    // `source_port`: the port of an end system, which stamps frame.source_tx when it sends.
    egress_port(sc_core::sc_module_name name, const port_params& p, port_id id, frame_receiver& owner,
                const local_clock& clock, bool source_port);

    void set_observer(network_observer* o) { observer_ = o; }

    // Hand a TT frame over at its scheduled send instant.
    void send_tt(frame_ref f);
    // Queue a PCF; false (frame not taken) when the queue is full.
    bool enqueue_pcf(frame_ref f);
    // Declare an RC VL on this port; returns its queue index.
    int add_rc_queue(ps_t bag, std::uint8_t priority, std::uint32_t capacity);
    bool enqueue_rc(int queue, frame_ref f);
    bool enqueue_be(frame_ref f);
    // The device failed or powered off: every queued frame is dropped (device_down) and the
    // port takes no new ones until restart(). A frame already on the wire completes.
    void shutdown();
    void restart() { down_ = false; }

    const port_params& params() const { return params_; }
    port_id id() const { return id_; }
    std::uint64_t activations() const { return activations_; }
    // Frames this port started to send (frame-hops), aborted ones included; counted with or
    // without an observer, so a run without traces still reports its work.
    std::uint64_t transmissions() const { return transmissions_; }

  private:
    static constexpr ps_t never = std::numeric_limits<ps_t>::max();
    using rc_entry = std::pair<std::uint64_t, frame_ref>;   // (arrival order, frame)
    struct rc_queue {
        ps_t bag = 0;
        std::uint8_t priority = 0;
        std::uint32_t capacity = 0;
        ps_t last_start = -never;
        ps_t last_start_before = -never;   // restored when a preempted frame is requeued
        ring<rc_entry> fifo;
    };
    enum class source : std::uint8_t { none, tt, pcf, rc, be };

    void service();
    void try_start();
    void start(frame_ref f, source from, int rc_index);
    void preempt(ps_t now);
    void arm(ps_t at);
    bool has_pending() const;
    // While the transmitter is busy: the first instant at which try_start() can do more
    // than arm the port again. That is the end of the transmission, unless the port holds
    // only RC frames whose BAG has not run out by then: then the first of their eligibility
    // instants (woken at the end, the port would only arm that instant). After a start, such
    // an instant replaces a wake-up armed earlier, which would find the port busy and do
    // nothing but arm the end; a frame queued while the port sends arms it for next_look()
    // (an earlier wake-up stays: sc_event::notify semantics).
    ps_t next_look() const;
    // End (sim time) of the free gap before the next TT reservation at `now`; `resume` gets
    // the instant the port may reconsider when the gap is too short.
    ps_t free_until(ps_t now, ps_t& resume);
    // The link delivers a frame at its last bit.
    void b_transport(eth_transaction& txn, sc_core::sc_time& delay) override;
    void accept(eth_transaction& txn);   // b_transport's work, also the direct entry point
    eth_direct direct() override {
        return {[](void* self, eth_transaction& txn) { static_cast<egress_port*>(self)->accept(txn); }, this};
    }
    void end_of_elaboration() override { tx_direct_ = direct_peer(tx.operator->()); }
    // A PCF leaving: add its residence time in this device and the static delay of the
    // outgoing link (wire time + propagation) to its transparent clock (as6802.md §3.2).
    void stamp_transparent_clock(frame& f, ps_t now) const;
    template <typename Q> void drop_all(Q& q);
    // How long a frame occupies the transmitter: the frame, then the inter-frame gap.
    ps_t transmitter_busy(std::uint32_t frame_bytes) const;

    // The next TT reservation in simulation time, as free_until() found it: valid while the
    // clock is unchanged and until the reservation ends (every frame asks for it).
    struct next_reservation {
        std::uint64_t clock_version = ~std::uint64_t{0};
        ps_t start = 0, end = -1;   // sim time of its first instant and of its end
    };
    void rc_push(std::size_t queue, rc_entry e, bool front);
    rc_entry rc_pop(std::size_t queue);

    // What a frame's visit reads, together and from the start of a cache line: in a large
    // network every line of a port is a cache miss at each visit (5 lines; they were 8,
    // among the parameters and rarely used state).
    alignas(64) ps_t busy_until_ = 0;   // transmitter free again (after the IFG)
    ps_t current_first_ = 0;
    ps_t current_last_bit_ = 0;
    frame_ref current_;                 // frame in transmission (kept only where preemption may abort it)
    source current_from_ = source::none;
    bool down_ = false;
    bool source_port_;
    integration_policy policy_;         // params_.policy
    bool blocks_for_tt_;                // timely block with TT reservations: free_until has work
    std::uint32_t rc_waiting_count_ = 0;
    int current_rc_ = -1;
    eth_direct tx_direct_;              // the outgoing link's entry point (see eth_direct)
    timer wake_;
    ring<frame_ref, 1> tt_q_;   // inline slots: see ring (queues hold a frame or two)
    ring<frame_ref, 1> pcf_q_;
    ring<frame_ref, 2> be_q_;
    next_reservation next_tt_;
    ps_t margin_;                       // params_.timely_block_margin
    std::uint32_t pcf_capacity_, be_capacity_;
    const local_clock& clock_;
    // All that a reception (accept) reads, in one line: the receiving port is visited for
    // that alone (they were two lines).
    wire_timing timing_;
    network_observer* observer_ = nullptr;
    frame_receiver& owner_;
    port_id id_;
    std::uint64_t arrivals_ = 0;
    std::uint64_t activations_ = 0;
    std::uint64_t transmissions_ = 0;
    // Bit i set while rc_[i] holds a frame: arbitration visits only those queues, in index
    // order as before (a port of a large switch carries many RC VLs, mostly idle ones, and
    // each rc_queue is a cache line of its own). The first word (64 queues) inside the port.
    inline_vector<std::uint64_t, 1> rc_waiting_;
    std::vector<rc_queue> rc_;

    // Read rarely: the TT reservations (free_until, when next_tt_ has passed), the rest at
    // elaboration and for PCFs.
    port_params params_;
    std::uint64_t current_tc_before_ = 0;   // PCF transparent clock before this transmission
};

} // namespace tte
