#pragma once
// The common base of the TTEthernet controller (end system) and switch (paper §3.1.3):
// ports, local clock, frame pool, observer, the device's synchronisation role, and the
// device's list of pending local-time actions ("clock events", paper §3.1.2) served by a
// single SC_METHOD. When the clock is stepped or its drift changes, the head of that list is
// re-armed at its new simulation time; an action whose local time a step has jumped over
// fires at once.
//
// Synchronisation (as6802.md §3): the device hosts at most one role (SM, CM or SC) and is
// its sync_context — timers in local time, PCF dispatch on every port, clock steps. Received
// PCFs become permanent at receive_pit + max_transmission_delay - transparent_clock and are
// then handed to the role (processPCF of paper Table 1).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "ttethernet/clock/local_clock.h"
#include "ttethernet/core/calendar.h"
#include "ttethernet/core/inline_vector.h"
#include "ttethernet/core/observer.h"
#include "ttethernet/core/random.h"
#include "ttethernet/port/egress_port.h"
#include "ttethernet/sync/sync_types.h"

namespace tte {

// How a device's PCFs look and are judged (shared by all devices of a sync domain).
struct pcf_config {
    ct_filter ct;
    std::uint16_t ct_id = 0xfffe;
    ps_t max_transmission_delay = 0;
    std::uint8_t sync_domain = 0, sync_priority = 0;
};

// A drifting oscillator: every `every` of local time the drift moves by a uniform step in
// [-step, +step] ppb, capped at +-max (0 = constant drift).
struct drift_walk {
    ps_t every = 0;
    std::int64_t step_ppb = 0, max_ppb = 0;
};

class tte_device : public sc_core::sc_module, public frame_receiver, private sync_context {
  public:
    SC_HAS_PROCESS(tte_device);
    // One port per entry, named after the device at the other end of its link.
    struct port_spec {
        std::string peer;
        port_params params;
    };
    // `end_system`: its ports stamp frame.source_tx when they send. The ports are created
    // here, inside the device, so that they are its children in the module hierarchy.
    tte_device(sc_core::sc_module_name name, std::uint16_t index, frame_pool& pool, local_clock clock,
               const std::vector<port_spec>& ports, bool end_system);
    ~tte_device() override;
    std::size_t port_count() const { return ports_.size(); }
    egress_port& port(std::size_t i) { return *ports_[i]; }
    void set_observer(network_observer* o);

    // --- elaboration ---
    // The device's synchronisation role (built by the caller around this device's context).
    using role_factory = std::unique_ptr<sync_role> (*)(const sync_params&, sync_context&, std::uint32_t sm_bit);
    void set_sync(const sync_params& p, const pcf_config& pcf, role_factory make_role, std::uint32_t sm_bit);
    void set_drift_walk(const drift_walk& w, std::uint64_t seed);
    void set_power_on(ps_t sim_time) { power_on_at_ = sim_time; }
    void set_mac(const mac_address& m) { mac_ = m; }
    // Told of every change of this device's clock (a synchronisation step, a drift-walk
    // step), e.g. a PE that runs on it (rtos::rtos), at the instant of the change.
    //  - follow: at once, perhaps ahead of the kernel (in a calendar callback): bring the
    //    listener's own instants up to date without touching a SystemC process, and answer
    //    whether that is all (its armed events still fire in time);
    //  - rearm: when some follow answered false, or the change is not made by a calendar
    //    callback: re-arm its SystemC events. A change made by a calendar callback is then
    //    announced by an external calendar entry at the same instant (so at the kernel's
    //    time, calendar.h), right after the callbacks already due then.
    // In synchronised operation the corrections are small, the armed events stay, and the
    // calendar runs on ahead of the kernel: no stop per correction and per PE.
    struct clock_listener {
        std::function<bool()> follow;
        std::function<void()> rearm;
    };
    void add_clock_listener(clock_listener l) { clock_listeners_.push_back(std::move(l)); }

    // --- faults and power (called at their simulation instants) ---
    // A power-on after a failure (a restart) starts the role again from its power-on state.
    void power_on();
    void fail_silent();
    bool powered() const { return powered_; }
    // Clock fault: the oscillator runs at `ppb` from now on (a drift walk stops).
    void set_drift_fault(std::int64_t ppb);
    // Faulty SM (scenario sync_fault): while active, every PCF this device sends carries
    // `membership` instead of its own (when replace_membership), and IN PCFs leave `offset`
    // late (> 0) or early (< 0: the IN of the next round goes out |offset| before its
    // dispatch instant and the on-time one is withheld). |offset| < int_cycle_duration.
    void set_pcf_fault(bool active, bool replace_membership, std::uint32_t membership, ps_t offset);

    std::uint16_t index() const { return index_; }
    const local_clock& clock() const { return clock_; }
    const sync_role* role() const { return role_.get(); }
    // The role is in SYNC or STABLE (kept at every state change: a precision monitor asks
    // every device several times per integration cycle, and this flag shares the clock's
    // cache line, where the role's state is a line of its own).
    bool synchronised() const { return synchronised_; }
    ps_t power_on_time() const { return power_on_at_; }
    // Process activations of this device and its ports (kernel cost accounting).
    std::uint64_t activations() const;
    // Frames sent by all ports of this device (frame-hops).
    std::uint64_t transmissions() const;
    // Slots for pending actions this device has made: the most that were pending at once
    // (a served action's slot is reused).
    std::size_t action_slots() const { return slots_.size(); }

  protected:
    // One pending action at a local time. Kinds below `first_base_kind` are the derived class's.
    struct action {
        std::uint32_t kind = 0;
        std::uint32_t index = 0;
        frame_ref frame;
        std::int64_t arg = 0;
    };
    static constexpr std::uint32_t first_base_kind = 0x1000;
    void at_local(ps_t local_time, std::uint32_t kind, std::uint32_t index, frame_ref frame = {}, std::int64_t arg = 0);
    virtual void on_action(ps_t local_time, action& a) = 0;
    // Hooks for the derived device.
    virtual void on_powered_on() {}
    virtual void on_sync_state(sync_state from, sync_state to) {}

    // A received PCF: handed to the role at its permanence pit (true), or not a PCF for the
    // role (false: a switch without a role forwards it, an end system drops it).
    bool take_pcf(std::uint16_t port, frame_ref& f, ps_t last_bit);
    // Forward a PCF unchanged but for its transparent clock, on every port but `in_port` —
    // and, when it came from a CM (cm_peer[in_port]), on no port towards another CM.
    // `cm_peer` (one flag per port: the device at the other end is a CM) may be empty.
    void relay_pcf(std::uint16_t in_port, const frame& f, ps_t last_bit, const std::vector<bool>& cm_peer = {});

    void drop(std::uint16_t port, const frame& f, drop_reason why);
    frame_ref new_frame() { return pool_.acquire(); }
    const mac_address& mac() const { return mac_; }

    // From a line's start: with index_ and powered_ below, the one line a frame's reception
    // reads of the device's own fields besides role_ (a large network misses each line).
    alignas(64) local_clock clock_;
    network_observer* observer_ = nullptr;

  private:
    enum base_kind : std::uint32_t { sync_timer = first_base_kind, pcf_permanent, drift_step, pcf_shifted };
    void send_pcf(const pcf_fields& f);
    // The heap orders small plain keys; the actions (with their frame handles) stay in
    // slots and move once in and once out, not at every sift. (local, seq) is a total
    // order, so the actions come out in the same order whatever the heap's layout.
    struct entry {
        ps_t local = 0;
        std::uint64_t seq = 0;
        std::uint32_t slot = 0;    // index into slots_
        std::uint32_t kind = 0;    // the action's kind (a step of the clock looks for PCFs: step_clock)
    };
    struct pending {
        std::uint64_t epoch = 0;   // actions of an earlier life (before a failure) are void
        action act;
    };
    // at_local with the entry's place among actions due at the same local time (`seq`).
    void at_local_in_order(ps_t local_time, std::uint64_t seq, std::uint32_t kind, std::uint32_t index,
                           frame_ref frame, std::int64_t arg);
    void serve_actions();
    void push_entry(ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind);
    void place_entry(std::size_t i, ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind);
    // Put an entry in at the root (whose entry has gone) and sift it down to its place.
    void sink_entry(ps_t local, std::uint64_t seq, std::uint32_t slot, std::uint32_t kind);
    // The root's action has been served and no new action took its place: remove the root.
    void settle_root();
    void arm_actions();
    void on_base_action(ps_t local_time, action& a);
    void start_of_simulation() override;

    // sync_context
    ps_t local_now() const override { return clock_.local_now(); }
    void set_timer(std::uint32_t id, ps_t at) override;
    void set_ranked_timer(std::uint32_t id, ps_t at, std::uint32_t rank) override;
    void cancel_timer(std::uint32_t id) override;
    void dispatch_pcf(const pcf_fields& f) override;
    void step_clock(ps_t delta, const char* why) override;
    void state_changed(sync_state from, sync_state to, const char* reason) override;

    void clock_changed();
    void tell_clock_listeners();

    // Read for every action and frame, after clock_ and observer_, up to the top of heap_
    // below: the range the calendar prefetches before serving the device's actions (in a
    // large network each line of a device is a cache miss at each visit: seven lines).
    std::uint16_t index_;
    bool end_system_;
    bool powered_ = false;
    bool synchronised_ = false;   // role_ in SYNC or STABLE (synchronised())
    frame_pool& pool_;
    std::vector<std::unique_ptr<egress_port>> ports_;
    std::vector<pending> slots_;
    // The free slots, last freed first, as a list through the slots themselves (a free
    // slot's act.index is the next one): taking or freeing one touches only the slot, where
    // a separate vector of free indices was one more cache line per action.
    static constexpr std::uint32_t no_slot = ~std::uint32_t{0};
    std::uint32_t free_slot_ = no_slot;
    bool root_served_ = false;   // the root's action runs: its entry is spent (serve_actions)
    std::uint64_t seq_ = timer_ranks;   // 0 .. timer_ranks - 1: ranked timers (set_ranked_timer)
    std::uint64_t epoch_ = 0;
    timer action_due_;
    ps_t armed_local_ = -1;
    // Where arm_actions() armed action_due_ for the head (its sim_at, before clamping to now)
    // and the clock's version then: serve_actions() at that instant knows a bound on the
    // local time without converting (serve_actions explains).
    ps_t armed_sim_ = -1;
    std::uint64_t armed_version_ = 0;
    std::uint64_t activations_ = 0;
    std::unique_ptr<sync_role> role_;
    // Per role timer id: its generation (an action of an older one is void, cancelled or
    // re-armed). The ids of SM and SC roles (0..7) here, among the prefetched fields, which a
    // timer's action reads; a CM's further ids in timer_generation_rest_.
    static constexpr std::uint32_t hot_timer_ids = 8, timer_ids = 32;
    std::array<std::uint32_t, hot_timer_ids> timer_generation_{};
    std::uint32_t& generation(std::uint32_t id) {
        return id < hot_timer_ids ? timer_generation_[id] : timer_generation_rest_[id - hot_timer_ids];
    }
    // The pending actions' heap, its first entries inside the device, right after the fields
    // above: an end system's dozen entries and the top of a switch's heap are prefetched with
    // them (a separate buffer was a cache miss or two per action in a large network).
    static constexpr std::uint32_t inline_entries = 16;
    static constexpr std::uint32_t prefetched_entries = 7;   // the root, its children and grandchildren
    inline_vector<entry, inline_entries> heap_;

    mac_address mac_;
    std::vector<clock_listener> clock_listeners_;
    timer clock_news_;   // external: tells the clock listeners
    bool lived_ = false;   // powered on before: the next power-on is a restart
    ps_t power_on_at_ = 0;
    role_factory make_role_ = nullptr;
    std::uint32_t sm_bit_ = 0;
    struct pcf_fault {
        bool active = false, replace_membership = false;
        std::uint32_t membership = 0;
        ps_t offset = 0;
    } pcf_fault_;
    sc_core::sc_event power_event_;
    sync_params sync_;
    pcf_config pcf_;
    std::array<std::uint32_t, timer_ids - hot_timer_ids> timer_generation_rest_{};
    drift_walk walk_;
    std::unique_ptr<random_stream> walk_rng_;
};

} // namespace tte
