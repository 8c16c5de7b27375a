#pragma once
// The processing elements of the scenario's nodes (issue 4), built by network_top: one
// abstract RTOS per `nodes:` entry, running on its end system's clock (synchronised: the
// RTOS is re-armed whenever the end system's clock is stepped) or on its own drifting
// clock, and exchanging state messages through the end system's host interface
// (node_message_port: message id = VL CT-ID).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cosim/scenario/scenario.h"
#include "rtos/kernel/message_port.h"
#include "rtos/kernel/rtos.h"
#include "rtos/kernel/task_observer.h"
#include "ttethernet/device/tte_device.h"
#include "ttethernet/endsystem/host_if.h"

namespace tte::cosim {

// rtos::message_port over an end system's host interface, with state-message semantics:
// send() replaces the VL's current payload, which the end system takes at each dispatch;
// delivered() replaces the last received value, which latest() returns.
class node_message_port final : public rtos::message_port, public host_if {
  public:
    void send(rtos::message_id id, const std::uint8_t* data, std::size_t size) override;
    rtos::message_view latest(rtos::message_id id) override;
    std::size_t payload_for(std::uint16_t vl, std::uint8_t* data, std::size_t capacity) override;
    void delivered(std::uint16_t vl, const std::uint8_t* data, std::size_t len, ps_t time) override;

  private:
    struct value {
        std::vector<std::uint8_t> bytes;
        ps_t time = -1;
        std::uint64_t count = 0;
    };
    std::map<std::uint16_t, value> out_, in_;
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

class node_set {
  public:
    // Builds the RTOS modules (call during elaboration, inside the owning module's constructor);
    // `devices` are the scenario's devices by index.
    node_set(const scenario& s, const std::vector<tte_device*>& devices);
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

  private:
    struct node {
        std::string device;
        std::unique_ptr<node_message_port> port;
        std::unique_ptr<rtos::rtos> pe;
    };
    rtos::task_body counter_body(const std::string& node, const node_task_config& t);

    rtos::task_observer_hub hub_;
    std::vector<node> nodes_;
    bool record_ = false;
    std::vector<counter_read> reads_;
};

} // namespace tte::cosim
