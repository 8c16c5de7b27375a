#pragma once
// The virtual prototype's network, built from a validated scenario (the "top" of
// style.md: tests build exactly what the command line runs). It instantiates the devices,
// their ports and the links, and configures every schedule, window, policer and shaper
// from the scenario and its TT plan. Models never read the scenario themselves.
#include <memory>
#include <optional>
#include <vector>

#include <systemc>

#include "cosim/elab/nodes.h"
#include "cosim/elab/physical_layer.h"
#include "cosim/elab/sync_monitor.h"
#include "cosim/scenario/scenario.h"
#include "ttethernet/core/observer.h"
#include "ttethernet/device/tte_device.h"
#include "ttethernet/link/link.h"

namespace tte::cosim {

class network_top : public sc_core::sc_module {
  public:
    network_top(sc_core::sc_module_name name, const scenario& s);
    ~network_top() override;

    // Observers must be attached before the simulation starts. attach(o) reports everything
    // to o; attach(o, device) only what happens at that device (its ports and the drops of
    // its outgoing links), so that one capture per device costs each frame a look at the
    // captures of the devices it passes, not at all of them.
    // A device's hub calls each observer only for the hooks its class implements
    // (hooks_of<T>(): every hook unless T is final).
    template <class T>
    void attach(T* o) {
        attach_hooks(o, hooks_of<T>());
    }
    template <class T>
    void attach(T* o, std::uint16_t device) {
        attach_hooks(o, hooks_of<T>(), device);
    }
    void attach_hooks(network_observer* o, std::uint32_t hooks);
    void attach_hooks(network_observer* o, std::uint32_t hooks, std::uint16_t device);
    const network_names& names() const { return names_; }
    tte_device& device(std::size_t i) { return *devices_[i]; }
    std::size_t device_count() const { return devices_.size(); }
    // Sum of process activations of all devices, ports and links.
    std::uint64_t activations() const;
    // Frame-hops so far: frames started on any port (one frame crossing one link).
    std::uint64_t frame_hops() const;
    // The longest frame's wire time on the slowest port of one device, or on one of its
    // ports: the reorder horizon of a capture there (a reception is reported at its last bit,
    // at most this long after its first). A capture of a switch with only fast links holds a
    // tenth of the records that the network's slowest link as the horizon kept pending.
    ps_t longest_frame_time(std::uint16_t device, std::optional<std::uint16_t> port) const;
    const frame_pool& pool() const { return pool_; }
    // The derived synchronisation parameters (valid when the scenario has network.sync).
    const sync_params& sync() const { return sync_; }
    std::vector<tte_device*> devices() const;
    // The processing elements of the scenario's `nodes:` (empty set without them).
    node_set& nodes() { return *nodes_; }
    // The physical layer of the scenario's `plant:` (null without one).
    physical_layer* plant() { return plant_.get(); }
    // Scripted faults: where their start and end markers go (before the simulation starts),
    // and which fault caused a drop (drops.csv): a frame it made (babbling), a drop for the
    // fault's reason at its device or link while it lasts; nullptr for none.
    void on_fault_marker(fault_injector::marker_sink sink);
    const char* fault_of(port_id at, const frame& f, drop_reason why, ps_t when) const;

  private:
    frame_pool pool_;   // declared first: destroyed after every frame holder
    std::vector<std::unique_ptr<tte_device>> devices_;
    std::vector<std::unique_ptr<tte::link>> links_;
    std::unique_ptr<physical_layer> plant_;   // before nodes_: sensors and actuators use it
    std::unique_ptr<node_set> nodes_;   // after devices_: its PEs run on device clocks
    std::vector<std::pair<port_id, port_id>> link_ends_;   // sender port of a_to_b, of b_to_a
    std::unique_ptr<fault_injector> faults_;
    struct fault_span {
        fault_config config;
        std::string text;                     // describe()
        int device = -1;                      // device faults
        std::pair<port_id, port_id> ends{};   // link faults: the ports at both ends
    };
    std::vector<fault_span> fault_spans_;
    std::vector<std::unique_ptr<random_stream>> fault_rngs_;   // seeded corruption, per link direction
    void build_faults(const scenario& s);
    void connect_observers();
    struct attached {
        network_observer* observer;
        std::uint32_t hooks;   // hook:: bits
    };
    std::vector<attached> global_observers_;
    std::vector<std::vector<attached>> device_observers_;   // attach(o, device), per device
    std::vector<observer_hub> hubs_;                                 // per device: global + its own
    network_names names_;
    sync_params sync_;
};

} // namespace tte::cosim
