#pragma once
// The processing elements of the scenario's nodes (issue 4), built by network_top. Each
// `nodes:` entry becomes the node of paper Fig. 2:
//
//   rtos (PE) ──hal_port──► hal ──bus_socket──► bus ──┬──► end_system_nic ──► end system (host_if)
//      ▲                     ▲                        ├──► sensor*  (active: IRQ, latched registers)
//      └────── IRQs ─────────┴──────── irq ───────────┤
//                                                     └──► actuator* (passive) ──► plant
//
// The PE runs on its end system's clock (synchronised: the RTOS and its PE-clocked sensors are
// re-armed whenever the synchronisation service steps that clock) or on its own drifting
// clock. State messages go over the bus to the end system (network_extension protocol);
// message id = VL CT-ID. Task bodies are software-layer components (cosim/components) whose
// signals live in the PE's shared memory; a VL's `signals:` are its payload.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "cosim/scenario/scenario.h"
#include "rtos/io/plant_variables.h"
#include "rtos/kernel/message_port.h"
#include "rtos/kernel/rtos.h"
#include "rtos/kernel/task_observer.h"
#include "ttethernet/device/tte_device.h"
#include "ttethernet/endsystem/host_if.h"

namespace tte::rtos {
class hal;
class bus;
class bus_message_port;
class sensor;
class actuator;
} // namespace tte::rtos

namespace tte::cosim {

// The state-message buffers between a node and its end system (host_if), with state-message
// semantics: a write replaces the VL's current payload from the time it takes effect (the end
// of its bus transaction), which the end system takes at each dispatch; a delivery replaces
// the last received value, which latest() returns. Also an rtos::message_port, for PEs wired
// to it directly (tests).
class node_message_port final : public rtos::message_port, public host_if {
  public:
    void send(rtos::message_id id, const std::uint8_t* data, std::size_t size) override {
        send_at(id, data, size, now_ps());
    }
    // The payload takes effect at simulation time `when` (>= now).
    void send_at(rtos::message_id id, const std::uint8_t* data, std::size_t size, ps_t when);
    rtos::message_view latest(rtos::message_id id) override;
    std::size_t payload_for(std::uint16_t vl, std::uint8_t* data, std::size_t capacity) override;
    void delivered(std::uint16_t vl, const std::uint8_t* data, std::size_t len, ps_t time) override;

  private:
    struct value {
        std::vector<std::uint8_t> bytes;
        ps_t time = -1;
        std::uint64_t count = 0;
        // A write whose bus transaction has not ended yet (at most one per VL per job).
        std::vector<std::uint8_t> pending;
        ps_t pending_at = -1;
    };
    std::map<std::uint16_t, value> out_, in_;
};

// The end system as a TLM-2.0 target on the node bus (paper §3.1.3), implementing the
// network-interface protocol of rtos/hal/network_extension.h over a node_message_port.
class end_system_nic : public sc_core::sc_module {
  public:
    tlm_utils::simple_target_socket<end_system_nic> socket;
    end_system_nic(sc_core::sc_module_name name, node_message_port& port);

  private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    node_message_port& port_;
};

// The built-in `component: counter`: at each job it reads every `reads` VL and sends on every
// `sends` VL a 16-byte payload { u64 counter = job number (from 1), i64 time = simulation
// time the job's body ran (its start) }, native byte order. What it read can be recorded.
constexpr std::size_t counter_payload_bytes = 16;
struct counter_read {
    std::string node, task;
    std::uint32_t job = 0;
    ps_t at = 0;               // simulation time of the read (job start)
    std::uint16_t vl = 0;
    bool valid = false;        // a value had been received
    std::uint64_t counter = 0; // the sender's counter
    ps_t sent = -1;            // the sender's time
    ps_t received = -1;        // when the value became readable here
};

struct task_io;   // the signal plumbing of one task or ISR (nodes.cpp)

class node_set {
  public:
    // Builds the nodes (call during elaboration, inside the owning module's constructor);
    // `devices` are the scenario's devices by index; `plant` the physical layer's variables
    // (required when a node has sensors or actuators).
    node_set(const scenario& s, const std::vector<tte_device*>& devices, rtos::plant_variables* plant = nullptr);
    ~node_set();

    std::size_t size() const { return nodes_.size(); }
    const std::string& name(std::size_t i) const { return nodes_[i].device; }
    rtos::rtos& pe(std::size_t i) { return *nodes_[i].pe; }
    rtos::rtos* find(const std::string& node);
    // Task traces of every PE (before the simulation starts).
    void attach(rtos::task_observer* o) { hub_.add(o); }
    // Record every read of the counter components (off by default: it grows with the run).
    void record_reads(bool on) { record_ = on; }
    const std::vector<counter_read>& reads() const { return reads_; }
    // Bus transactions and IRQs of node i (for the summary).
    std::uint64_t bus_transactions(std::size_t i) const;

  private:
    struct node {
        std::string device;
        std::unique_ptr<node_message_port> port;
        std::unique_ptr<end_system_nic> nic;
        std::unique_ptr<rtos::hal> hal;
        std::unique_ptr<rtos::bus> bus;
        std::unique_ptr<rtos::bus_message_port> messages;
        std::vector<std::unique_ptr<rtos::sensor>> sensors;
        std::vector<std::unique_ptr<rtos::actuator>> actuators;
        std::vector<std::unique_ptr<task_io>> io;
        std::unique_ptr<rtos::rtos> pe;
    };
    rtos::task_body counter_body(const std::string& node, const node_task_config& t);

    rtos::task_observer_hub hub_;
    std::vector<node> nodes_;
    bool record_ = false;
    std::vector<counter_read> reads_;
};

// Bus address map of every node: the NIC, then sensors, then actuators.
constexpr std::uint64_t nic_base = 0x0000;
constexpr std::uint64_t nic_size = 0x1000;
constexpr std::uint64_t sensor_base = 0x1000;
constexpr std::uint64_t actuator_base = 0x8000;
constexpr std::uint64_t device_stride = 0x100;

} // namespace tte::cosim
