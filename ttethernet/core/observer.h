#pragma once
// Hooks through which the network model reports what happens (design.md: models never
// write files). traces/ implements observers; with none attached a device pays one
// pointer test per hook.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "ttethernet/core/frame.h"
#include "ttethernet/sync/sync_types.h"

namespace tte {

enum class drop_reason : std::uint8_t {
    unknown_ct_id,      // CT frame whose CT-ID has no configuration at this device
    tt_outside_window,  // TT frame arrived outside its receive window
    tt_duplicate,       // second TT frame of a VL within one period
    rc_policing,        // RC gap since the last accepted frame < BAG - jitter
    queue_full,         // egress queue at capacity
    no_route,           // BE destination unknown and nowhere to flood
    not_addressed,      // BE frame reached an end system it is not addressed to
    pcf_rejected,       // PCF of a foreign sync domain/priority, or transparent clock > mtd
    not_synchronised,   // TT frame not dispatched: the end system is not in a TT dispatch state
    device_down,        // the device is powered off or failed silent
    link_down,          // the link was cut while the frame was on it or being sent
    bad_fcs,            // the frame arrived corrupted (FCS check failed) and the receiver discarded it
    count
};
const char* to_string(drop_reason r);

// A port of a device, by index (device indices follow the scenario's device list).
struct port_id {
    std::uint16_t device = 0;
    std::uint16_t port = 0;
};

class network_observer {
  public:
    virtual ~network_observer() = default;
    // First bit leaves port `at` at first_bit; the last bit of the FCS at last_bit.
    virtual void on_transmit(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) {}
    // A transmission cut short at `when` (preemption); the peer never receives it.
    virtual void on_abort(port_id at, const frame& f, ps_t first_bit, ps_t when) {}
    // Last bit arrived at port `at`; the first bit arrived at first_bit.
    virtual void on_receive(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) {}
    virtual void on_drop(port_id at, const frame& f, drop_reason why, ps_t when) {}
    // Last bit of a corrupted frame (bad FCS) arrived at port `at`; on_drop(bad_fcs) follows.
    virtual void on_corrupt(port_id at, const frame& f, ps_t first_bit, ps_t last_bit) {}
    // Frame handed to the host of end system `device` (after any receive window).
    virtual void on_deliver(std::uint16_t device, const frame& f, ps_t when) {}
    // Synchronisation: a role changed state; a device stepped its local clock by `delta`.
    virtual void on_sync_state(std::uint16_t device, sync_state from, sync_state to, const char* reason, ps_t when) {}
    virtual void on_clock_step(std::uint16_t device, ps_t delta, const char* why, ps_t when) {}
};

// The hooks of network_observer as bits, for observer_hub::add.
namespace hook {
constexpr std::uint32_t transmit = 1u << 0, abort = 1u << 1, receive = 1u << 2, drop = 1u << 3, corrupt = 1u << 4,
                        deliver = 1u << 5, sync_state = 1u << 6, clock_step = 1u << 7;
constexpr std::uint32_t all = (1u << 8) - 1;
} // namespace hook

namespace detail {
// True when a pointer to member names network_observer's own function, i.e. the class it was
// taken from inherits that hook without overriding it.
template <class C, class R, class... A>
constexpr bool inherited_hook(R (C::*)(A...)) {
    return std::is_same_v<C, network_observer>;
}
} // namespace detail

// The hooks that observer class T implements, found at compile time: `&T::on_receive` names
// network_observer::on_receive where T (and every class between) does not override it. Every
// hook for a class that is not final: an object of a class derived from it could override more.
template <class T>
constexpr std::uint32_t hooks_of() {
    static_assert(std::is_base_of_v<network_observer, T>);
    if constexpr (!std::is_final_v<T>) {
        return hook::all;
    } else {
        std::uint32_t h = 0;
        if (!detail::inherited_hook(&T::on_transmit)) h |= hook::transmit;
        if (!detail::inherited_hook(&T::on_abort)) h |= hook::abort;
        if (!detail::inherited_hook(&T::on_receive)) h |= hook::receive;
        if (!detail::inherited_hook(&T::on_drop)) h |= hook::drop;
        if (!detail::inherited_hook(&T::on_corrupt)) h |= hook::corrupt;
        if (!detail::inherited_hook(&T::on_deliver)) h |= hook::deliver;
        if (!detail::inherited_hook(&T::on_sync_state)) h |= hook::sync_state;
        if (!detail::inherited_hook(&T::on_clock_step)) h |= hook::clock_step;
        return h;
    }
}

// Fans every hook out to the observers that implement it, in the order they were added. Why
// per hook: a run's reports (latency statistics, drop log, sync trace) implement a few hooks
// each, and calling the others' empty defaults cost every frame-hop several indirect calls
// (a reception, which none of them records, three). One list with each observer's hooks
// beside it, and their union in the hub: a hub is two cache lines whatever the hook (a list
// per hook, tried first, spread each device's hub over more lines than the calls it saved).
class observer_hub final : public network_observer {
  public:
    // `hooks`: which of o's hooks to call (hooks_of<T>() for its class; default every one).
    void add(network_observer* o, std::uint32_t hooks = hook::all) {
        list_.push_back({o, hooks});
        hooks_ |= hooks;
    }
    void on_transmit(port_id at, const frame& f, ps_t a, ps_t b) override {
        each(hook::transmit, [&](network_observer* o) { o->on_transmit(at, f, a, b); });
    }
    void on_abort(port_id at, const frame& f, ps_t a, ps_t b) override {
        each(hook::abort, [&](network_observer* o) { o->on_abort(at, f, a, b); });
    }
    void on_receive(port_id at, const frame& f, ps_t a, ps_t b) override {
        each(hook::receive, [&](network_observer* o) { o->on_receive(at, f, a, b); });
    }
    void on_drop(port_id at, const frame& f, drop_reason r, ps_t t) override {
        each(hook::drop, [&](network_observer* o) { o->on_drop(at, f, r, t); });
    }
    void on_corrupt(port_id at, const frame& f, ps_t a, ps_t b) override {
        each(hook::corrupt, [&](network_observer* o) { o->on_corrupt(at, f, a, b); });
    }
    void on_deliver(std::uint16_t d, const frame& f, ps_t t) override {
        each(hook::deliver, [&](network_observer* o) { o->on_deliver(d, f, t); });
    }
    void on_sync_state(std::uint16_t d, sync_state a, sync_state b, const char* why, ps_t t) override {
        each(hook::sync_state, [&](network_observer* o) { o->on_sync_state(d, a, b, why, t); });
    }
    void on_clock_step(std::uint16_t d, ps_t delta, const char* why, ps_t t) override {
        each(hook::clock_step, [&](network_observer* o) { o->on_clock_step(d, delta, why, t); });
    }

  private:
    struct entry {
        network_observer* observer;
        std::uint32_t hooks;
    };
    // `call` for every observer that implements hook `h`, in the order they were added.
    template <class F>
    void each(std::uint32_t h, F&& call) const {
        if (hooks_ & h)
            for (const entry& e : list_)
                if (e.hooks & h) call(e.observer);
    }
    std::vector<entry> list_;
    std::uint32_t hooks_ = 0;   // the union of the entries' hooks
};

// Names of devices and ports, so observers can label what they record.
struct network_names {
    struct port_info {
        std::string peer;              // device at the other end of the link
        std::uint64_t rate_bps = 0;
    };
    struct device_info {
        std::string name;
        bool is_switch = false;
        std::vector<port_info> ports;
    };
    std::vector<device_info> devices;
    std::string port_name(port_id p) const {
        return devices[p.device].name + "." + devices[p.device].ports[p.port].peer;
    }
};

} // namespace tte
