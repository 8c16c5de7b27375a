#include "cosim/elab/nodes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "rtos/kernel/job_context.h"
#include "ttethernet/endsystem/end_system.h"

namespace tte::cosim {

void node_message_port::send(rtos::message_id id, const std::uint8_t* data, std::size_t size) {
    value& v = out_[id];
    v.bytes.assign(data, data + size);
    v.time = now_ps();
    ++v.count;
}

rtos::message_view node_message_port::latest(rtos::message_id id) {
    const auto it = in_.find(id);
    if (it == in_.end() || it->second.count == 0) return {};
    return {it->second.bytes.data(), it->second.bytes.size(), it->second.time, it->second.count};
}

std::size_t node_message_port::payload_for(std::uint16_t vl, std::uint8_t* data, std::size_t capacity) {
    const auto it = out_.find(vl);
    if (it == out_.end()) return 0;   // nothing written yet: an empty payload
    const std::size_t n = std::min(capacity, it->second.bytes.size());
    if (n > 0) std::memcpy(data, it->second.bytes.data(), n);
    return n;
}

void node_message_port::delivered(std::uint16_t vl, const std::uint8_t* data, std::size_t len, ps_t time) {
    value& v = in_[vl];
    v.bytes.assign(data, data + len);
    v.time = time;
    ++v.count;
}

namespace {

std::string module_name(const std::string& n) {
    std::string out = n;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
    return out;
}

rtos::scheduler_kind to_rtos(node_scheduler k) {
    switch (k) {
    case node_scheduler::fixed_priority: return rtos::scheduler_kind::fixed_priority;
    case node_scheduler::rate_monotonic: return rtos::scheduler_kind::rate_monotonic;
    case node_scheduler::edf: return rtos::scheduler_kind::edf;
    }
    return rtos::scheduler_kind::fixed_priority;
}

} // namespace

rtos::task_body node_set::counter_body(const std::string& node, const node_task_config& t) {
    return [this, node, name = t.name, sends = t.sends, reads = t.reads](rtos::job_context& c) {
        for (const std::uint16_t vl : reads) {
            const rtos::message_view m = c.latest(vl);
            if (!record_) continue;
            counter_read r{node, name, c.job(), c.now(), vl, m.valid(), 0, -1, m.received};
            if (m.valid() && m.size >= counter_payload_bytes) {
                std::memcpy(&r.counter, m.data, 8);
                std::memcpy(&r.sent, m.data + 8, 8);
            }
            reads_.push_back(r);
        }
        std::uint8_t payload[counter_payload_bytes];
        const std::uint64_t counter = c.job();
        const std::int64_t time = c.now();
        std::memcpy(payload, &counter, 8);
        std::memcpy(payload + 8, &time, 8);
        for (const std::uint16_t vl : sends) c.send(vl, payload, sizeof payload);
    };
}

node_set::node_set(const scenario& s, const std::vector<tte_device*>& devices) {
    for (const node_config& n : s.nodes) {
        tte_device& dev = *devices[static_cast<std::size_t>(s.device_index(n.device))];
        auto* es = dynamic_cast<end_system*>(&dev);
        rtos::rtos_params p;
        p.scheduler = to_rtos(n.scheduler);
        p.scheduling_overhead = n.scheduling_overhead;
        p.context_switch = n.context_switch;
        p.seed = s.seed;
        for (const node_task_config& t : n.tasks) {
            rtos::task_params tp;
            tp.name = t.name;
            tp.period = t.period;
            tp.offset = t.offset;
            tp.deadline = t.deadline;
            tp.wcet = t.wcet;
            tp.bcet = t.bcet;
            tp.execution = t.bcet > 0 ? rtos::execution_model::uniform : rtos::execution_model::wcet;
            tp.priority = t.priority;
            if (t.component == "counter") tp.body = counter_body(n.device, t);
            p.tasks.push_back(std::move(tp));
        }
        const ps_t tick = s.network.clock.tick > 0 ? s.network.clock.tick : 1;
        const rtos::pe_clock clock =
            n.clock == node_clock::synchronised
                ? rtos::pe_clock::synchronised(dev.clock())
                : rtos::pe_clock::independent(local_clock(static_cast<std::int64_t>(std::llround(n.drift_ppm * 1000.0)), tick));
        node nd;
        nd.device = n.device;
        nd.port = std::make_unique<node_message_port>();
        nd.pe = std::make_unique<rtos::rtos>((module_name(n.device) + "_pe").c_str(), p, clock);
        nd.pe->set_message_port(nd.port.get());
        nd.pe->set_observer(&hub_);
        if (es) es->set_host(nd.port.get());
        if (n.clock == node_clock::synchronised) {
            rtos::rtos* pe = nd.pe.get();
            dev.add_clock_listener([pe] { pe->clock_changed(); });
        }
        nodes_.push_back(std::move(nd));
    }
}

node_set::~node_set() = default;

rtos::rtos* node_set::find(const std::string& node) {
    for (auto& n : nodes_)
        if (n.device == node) return n.pe.get();
    return nullptr;
}

} // namespace tte::cosim
