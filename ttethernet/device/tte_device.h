#pragma once
// The common base of the TTEthernet controller (end system) and switch (paper §3.1.3):
// ports, local clock, frame pool, observer, and the device's list of pending local-time
// actions ("clock events", paper §3.1.2) served by a single SC_METHOD.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "ttethernet/clock/local_clock.h"
#include "ttethernet/core/observer.h"
#include "ttethernet/port/egress_port.h"

namespace tte {

class tte_device : public sc_core::sc_module, public frame_receiver {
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
    std::size_t port_count() const { return ports_.size(); }
    egress_port& port(std::size_t i) { return *ports_[i]; }
    void set_observer(network_observer* o);

    std::uint16_t index() const { return index_; }
    const local_clock& clock() const { return clock_; }
    // Process activations of this device and its ports (kernel cost accounting).
    std::uint64_t activations() const;

  protected:
    // One pending action at a local time. `kind` and `index` are the derived class's.
    struct action {
        std::uint32_t kind = 0;
        std::uint32_t index = 0;
        frame_ref frame;
        std::int64_t arg = 0;
    };
    void at_local(ps_t local_time, action a);
    virtual void on_action(ps_t local_time, action& a) = 0;

    void drop(std::uint16_t port, const frame& f, drop_reason why);
    frame_ref new_frame() { return pool_.acquire(); }

    local_clock clock_;
    network_observer* observer_ = nullptr;

  private:
    struct entry {
        ps_t local = 0;
        std::uint64_t seq = 0;
        action act;
    };
    struct later {
        bool operator()(const entry& a, const entry& b) const {
            return a.local != b.local ? a.local > b.local : a.seq > b.seq;
        }
    };
    void serve_actions();
    void arm_actions();

    std::uint16_t index_;
    bool end_system_;
    frame_pool& pool_;
    std::vector<std::unique_ptr<egress_port>> ports_;
    std::vector<entry> heap_;
    std::uint64_t seq_ = 0;
    sc_core::sc_event action_due_;
    ps_t armed_local_ = -1;
    std::uint64_t activations_ = 0;
};

} // namespace tte
