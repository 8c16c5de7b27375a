#pragma once
// Hooks through which the network model reports what happens (design.md: models never
// write files). traces/ implements observers; with none attached a device pays one
// pointer test per hook.
#include <cstdint>
#include <string>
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

// Fans every hook out to several observers.
class observer_hub final : public network_observer {
  public:
    void add(network_observer* o) { list_.push_back(o); }
    bool empty() const { return list_.empty(); }
    void on_transmit(port_id at, const frame& f, ps_t a, ps_t b) override { for (auto* o : list_) o->on_transmit(at, f, a, b); }
    void on_abort(port_id at, const frame& f, ps_t a, ps_t b) override { for (auto* o : list_) o->on_abort(at, f, a, b); }
    void on_receive(port_id at, const frame& f, ps_t a, ps_t b) override { for (auto* o : list_) o->on_receive(at, f, a, b); }
    void on_drop(port_id at, const frame& f, drop_reason r, ps_t t) override { for (auto* o : list_) o->on_drop(at, f, r, t); }
    void on_corrupt(port_id at, const frame& f, ps_t a, ps_t b) override { for (auto* o : list_) o->on_corrupt(at, f, a, b); }
    void on_deliver(std::uint16_t d, const frame& f, ps_t t) override { for (auto* o : list_) o->on_deliver(d, f, t); }
    void on_sync_state(std::uint16_t d, sync_state a, sync_state b, const char* why, ps_t t) override {
        for (auto* o : list_) o->on_sync_state(d, a, b, why, t);
    }
    void on_clock_step(std::uint16_t d, ps_t delta, const char* why, ps_t t) override {
        for (auto* o : list_) o->on_clock_step(d, delta, why, t);
    }

  private:
    std::vector<network_observer*> list_;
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
