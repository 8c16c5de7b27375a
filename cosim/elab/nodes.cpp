#include "cosim/elab/nodes.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>

#include "cosim/components/component.h"
#include "rtos/hal/bus.h"
#include "rtos/hal/bus_message_port.h"
#include "rtos/hal/hal.h"
#include "rtos/hal/network_extension.h"
#include "rtos/io/actuator.h"
#include "rtos/io/sensor.h"
#include "rtos/kernel/job_context.h"
#include "ttethernet/endsystem/end_system.h"

namespace tte::cosim {

// ---------------------------------------------------------------- node_message_port

void node_message_port::send_at(rtos::message_id id, const std::uint8_t* data, std::size_t size, ps_t when) {
    value& v = out_[id];
    if (when <= now_ps()) {
        v.bytes.assign(data, data + size);
        v.time = when;
        v.pending_at = -1;
    } else {
        v.pending.assign(data, data + size);
        v.pending_at = when;
    }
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
    value& v = it->second;
    if (v.pending_at >= 0 && v.pending_at <= now_ps()) {   // the write's transaction has ended
        v.bytes.swap(v.pending);
        v.time = v.pending_at;
        v.pending_at = -1;
    }
    if (v.time < 0) return 0;
    const std::size_t n = std::min(capacity, v.bytes.size());
    if (n > 0) std::memcpy(data, v.bytes.data(), n);
    return n;
}

void node_message_port::delivered(std::uint16_t vl, const std::uint8_t* data, std::size_t len, ps_t time) {
    value& v = in_[vl];
    v.bytes.assign(data, data + len);
    v.time = time;
    ++v.count;
}

// ---------------------------------------------------------------- end_system_nic

end_system_nic::end_system_nic(sc_core::sc_module_name name, node_message_port& port)
    : sc_core::sc_module(name), socket("socket"), port_(port) {
    socket.register_b_transport(this, &end_system_nic::b_transport);
}

void end_system_nic::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    auto* ext = gp.get_extension<rtos::network_extension>();
    if (!ext) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    if (gp.is_write()) {
        // The payload is in the controller's buffer when the transaction ends.
        port_.send_at(ext->vl, gp.get_data_ptr(), gp.get_data_length(), now_ps() + static_cast<ps_t>(delay.value()));
    } else {
        const rtos::message_view m = port_.latest(ext->vl);
        ext->count = m.count;
        ext->received = m.received;
        ext->length = static_cast<std::uint32_t>(m.size);
        // memcpy with a null pointer is undefined even for 0 bytes (an empty message, no buffer).
        const std::size_t n = std::min<std::size_t>(m.size, gp.get_data_length());
        if (m.valid() && n > 0) std::memcpy(gp.get_data_ptr(), m.data, n);
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

// ---------------------------------------------------------------- task plumbing

// What one task (or ISR) does around its component, resolved to shared-memory ids and bus
// addresses once (bind), so that a job allocates nothing:
//   job start:  local copy of the PE's committed signals the job touches; received VLs
//               unpacked into it; sensors read over the bus into it; the component steps;
//   job finish: (job_context publishes, in this order) written signals committed, VL
//               payloads packed from the local copy, actuators written over the bus.
struct task_io {
    struct message {
        std::uint16_t vl = 0;
        std::vector<std::string> signals;
        std::vector<rtos::var_id> vars;
    };
    struct device {
        std::uint64_t address = 0;
        std::string signal;
        rtos::var_id var = 0;
    };
    std::vector<message> reads, sends;
    std::vector<device> samples, actuates;
    std::unique_ptr<components::component> comp;
    std::vector<std::string> in_signals, out_signals;
    std::vector<rtos::var_id> in_vars, out_vars;
    std::vector<double> in, out;
    std::vector<rtos::var_id> touched, written;   // sorted, unique
    std::vector<double> local;                    // indexed by var_id
    std::vector<std::uint8_t> payload;

    void bind(rtos::shared_memory& mem) {
        auto declare = [&mem](const std::string& s) { return mem.declare(s); };
        for (message& m : reads) {
            m.vars.clear();
            for (const auto& s : m.signals) m.vars.push_back(declare(s));
        }
        for (message& m : sends) {
            m.vars.clear();
            for (const auto& s : m.signals) m.vars.push_back(declare(s));
        }
        for (device& d : samples) d.var = declare(d.signal);
        for (device& d : actuates) d.var = declare(d.signal);
        in_vars.clear();
        out_vars.clear();
        for (const auto& s : in_signals) in_vars.push_back(declare(s));
        for (const auto& s : out_signals) out_vars.push_back(declare(s));
        in.assign(in_vars.size(), 0);
        out.assign(out_vars.size(), 0);
        written.clear();
        for (const message& m : reads) written.insert(written.end(), m.vars.begin(), m.vars.end());
        for (const device& d : samples) written.push_back(d.var);
        written.insert(written.end(), out_vars.begin(), out_vars.end());
        touched = written;
        for (const message& m : sends) touched.insert(touched.end(), m.vars.begin(), m.vars.end());
        for (const device& d : actuates) touched.push_back(d.var);
        touched.insert(touched.end(), in_vars.begin(), in_vars.end());
        for (auto* v : {&written, &touched}) {
            std::sort(v->begin(), v->end());
            v->erase(std::unique(v->begin(), v->end()), v->end());
        }
        std::size_t bytes = 0;
        for (const message& m : sends) bytes = std::max(bytes, m.vars.size() * sizeof(double));
        payload.assign(bytes, 0);
    }

    // `local` is sized when the PE's shared memory is complete (all tasks bound).
    void size_local(std::size_t n) { local.assign(n, 0); }

    void run(rtos::job_context& c) {
        for (const rtos::var_id v : touched) local[v] = c.read(v);
        for (const message& m : reads) {
            const rtos::message_view mv = c.latest(m.vl);
            if (!mv.valid()) continue;   // nothing received yet: keep the last values
            for (std::size_t i = 0; i < m.vars.size() && (i + 1) * sizeof(double) <= mv.size; ++i)
                std::memcpy(&local[m.vars[i]], mv.data + i * sizeof(double), sizeof(double));
        }
        for (const device& d : samples)
            if (auto x = c.device_read_value(d.address + rtos::sensor::value_register)) local[d.var] = *x;
        if (comp) {
            for (std::size_t i = 0; i < in_vars.size(); ++i) in[i] = local[in_vars[i]];
            comp->step(in.data(), out.data());
            for (std::size_t i = 0; i < out_vars.size(); ++i) local[out_vars[i]] = out[i];
        }
        for (const rtos::var_id v : written) c.write(v, local[v]);
        for (const message& m : sends) {
            for (std::size_t i = 0; i < m.vars.size(); ++i)
                std::memcpy(payload.data() + i * sizeof(double), &local[m.vars[i]], sizeof(double));
            c.send(m.vl, payload.data(), m.vars.size() * sizeof(double));
        }
        for (const device& d : actuates) c.device_write_value(d.address + rtos::actuator::value_register, local[d.var]);
    }
};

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

local_clock drifting_clock(double ppm, ps_t tick, ps_t phase) {
    local_clock c(static_cast<std::int64_t>(std::llround(ppm * 1000.0)), tick);
    if (phase != 0) c.correct(0, phase);
    return c;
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

node_set::node_set(const scenario& s, const std::vector<tte_device*>& devices, rtos::plant_variables* plant) {
    nodes_.reserve(s.nodes.size());
    const ps_t tick = s.network.clock.tick > 0 ? s.network.clock.tick : 1;
    auto vl_config = [&s](std::uint16_t id) -> const virtual_link_config& {
        for (const virtual_link_config& vl : s.network.virtual_links)
            if (vl.id == id) return vl;
        throw std::logic_error("unknown VL " + std::to_string(id));   // the loader checked every reference
    };
    for (const node_config& n : s.nodes) {
        tte_device& dev = *devices[static_cast<std::size_t>(s.device_index(n.device))];
        auto* es = dynamic_cast<end_system*>(&dev);
        if (!plant && (!n.sensors.empty() || !n.actuators.empty()))
            throw std::invalid_argument("node '" + n.device + "' has sensors or actuators but no plant was built");
        const std::string base = module_name(n.device);
        nodes_.emplace_back();
        node& nd = nodes_.back();
        nd.device = n.device;

        // --- the software layer: one task_io per task with signals, devices or a component
        auto sensor_index = [&n](const std::string& name) {
            for (std::size_t i = 0; i < n.sensors.size(); ++i)
                if (n.sensors[i].name == name) return i;
            return std::size_t{0};
        };
        auto actuator_index = [&n](const std::string& name) {
            for (std::size_t i = 0; i < n.actuators.size(); ++i)
                if (n.actuators[i].name == name) return i;
            return std::size_t{0};
        };
        auto make_io = [&](const std::vector<std::uint16_t>& reads, const std::vector<std::uint16_t>& sends,
                           const std::vector<std::string>& samples, const std::vector<std::string>& actuates,
                           const node_task_config* t) -> task_io* {
            auto io = std::make_unique<task_io>();
            for (const std::uint16_t vl : reads)
                if (!vl_config(vl).signals.empty()) io->reads.push_back({vl, vl_config(vl).signals, {}});
            for (const std::uint16_t vl : sends)
                if (!vl_config(vl).signals.empty()) io->sends.push_back({vl, vl_config(vl).signals, {}});
            for (const std::string& sn : samples) {
                const std::size_t i = sensor_index(sn);
                io->samples.push_back({sensor_base + i * device_stride, n.sensors[i].signal, 0});
            }
            for (const std::string& an : actuates) {
                const std::size_t i = actuator_index(an);
                io->actuates.push_back({actuator_base + i * device_stride, n.actuators[i].signal, 0});
            }
            if (t)
                if (const auto* spec = components::find_component(t->component)) {
                    io->comp = spec->make(t->params);
                    auto bound = [t](const std::string& sig) {
                        const auto it = t->bind.find(sig);
                        return it == t->bind.end() ? sig : it->second;
                    };
                    for (const auto& i : spec->inputs) io->in_signals.push_back(bound(i));
                    for (const auto& o : spec->outputs) io->out_signals.push_back(bound(o));
                }
            if (io->reads.empty() && io->sends.empty() && io->samples.empty() && io->actuates.empty() && !io->comp)
                return nullptr;
            nd.io.push_back(std::move(io));
            return nd.io.back().get();
        };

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
            else if (task_io* io = make_io(t.reads, t.sends, t.samples, t.actuates, &t))
                tp.body = [io](rtos::job_context& c) { io->run(c); };
            p.tasks.push_back(std::move(tp));
        }
        for (const isr_config& i : n.isrs) {
            rtos::isr_params ip;
            ip.name = i.name;
            ip.irq = i.irq;
            ip.wcet = i.wcet;
            ip.priority = i.priority;
            if (task_io* io = make_io({}, {}, i.samples, {}, nullptr)) ip.body = [io](rtos::job_context& c) { io->run(c); };
            p.isrs.push_back(std::move(ip));
        }

        const rtos::pe_clock clock = n.clock == node_clock::synchronised
                                         ? rtos::pe_clock::synchronised(dev.clock())
                                         : rtos::pe_clock::independent(drifting_clock(n.drift_ppm, tick, n.phase));
        nd.pe = std::make_unique<rtos::rtos>((base + "_pe").c_str(), p, clock);
        nd.pe->set_observer(&hub_);
        for (auto& io : nd.io) io->bind(nd.pe->memory());
        for (auto& io : nd.io) io->size_local(nd.pe->memory().size());

        // --- the node hardware: HAL, bus, NIC, sensors, actuators
        nd.port = std::make_unique<node_message_port>();
        if (es) es->set_host(nd.port.get());
        nd.hal = std::make_unique<rtos::hal>((base + "_hal").c_str());
        nd.bus = std::make_unique<rtos::bus>((base + "_bus").c_str(), rtos::bus_params{n.bus_latency});
        nd.nic = std::make_unique<end_system_nic>((base + "_nic").c_str(), *nd.port);
        nd.pe->hal_port.bind(*nd.hal);
        nd.hal->cpu.bind(nd.pe->irq_in);
        nd.hal->bus_socket.bind(nd.bus->in);
        nd.bus->connect(nd.nic->socket, nic_base, nic_size, "nic");
        std::vector<rtos::nic_route> routes;
        for (const node_task_config& t : n.tasks) {
            for (const std::uint16_t vl : t.sends) routes.push_back({vl, vl_config(vl).cls, vl, 64});
            for (const std::uint16_t vl : t.reads) routes.push_back({vl, vl_config(vl).cls, vl, 64});
        }
        std::sort(routes.begin(), routes.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
        routes.erase(std::unique(routes.begin(), routes.end(), [](const auto& a, const auto& b) { return a.id == b.id; }),
                     routes.end());
        nd.messages = std::make_unique<rtos::bus_message_port>(*nd.hal, nic_base, std::move(routes));
        nd.pe->set_message_port(nd.messages.get());
        for (std::size_t i = 0; i < n.sensors.size(); ++i) {
            const sensor_config& c = n.sensors[i];
            const rtos::pe_clock sc = c.own_clock ? rtos::pe_clock::independent(drifting_clock(c.drift_ppm, tick, 0))
                                                  : rtos::pe_clock::synchronised(nd.pe->clock().base());
            nd.sensors.push_back(std::make_unique<rtos::sensor>(
                (base + "_" + module_name(c.name)).c_str(), rtos::sensor_params{c.variable, c.period, c.offset, c.irq, c.noise, s.seed},
                *plant, sc));
            rtos::sensor& sen = *nd.sensors.back();
            if (c.irq != 0) sen.irq.bind(nd.hal->irq_in);
            nd.bus->connect(sen.socket, sensor_base + i * device_stride, rtos::sensor::register_bytes, c.name);
        }
        for (std::size_t i = 0; i < n.actuators.size(); ++i) {
            const actuator_config& c = n.actuators[i];
            nd.actuators.push_back(std::make_unique<rtos::actuator>((base + "_" + module_name(c.name)).c_str(),
                                                                    rtos::actuator_params{c.variable}, *plant));
            nd.bus->connect(nd.actuators.back()->socket, actuator_base + i * device_stride, 8, c.name);
        }
        if (n.clock == node_clock::synchronised) {
            // The synchronisation service stepped the end system's clock: re-arm everything on it.
            rtos::rtos* pe = nd.pe.get();
            std::vector<rtos::sensor*> on_pe;
            for (std::size_t i = 0; i < n.sensors.size(); ++i)
                if (!n.sensors[i].own_clock) on_pe.push_back(nd.sensors[i].get());
            dev.add_clock_listener({[pe, on_pe] {
                                        bool in_time = pe->follow_clock();
                                        for (const rtos::sensor* s : on_pe) in_time = s->follow_clock() && in_time;
                                        return in_time;
                                    },
                                    [pe, on_pe] {
                                        pe->clock_changed();
                                        for (rtos::sensor* s : on_pe) s->clock_changed();
                                    }});
        }
    }
}

node_set::~node_set() = default;

rtos::rtos* node_set::find(const std::string& node) {
    for (auto& n : nodes_)
        if (n.device == node) return n.pe.get();
    return nullptr;
}

std::uint64_t node_set::bus_transactions(std::size_t i) const { return nodes_[i].bus->transactions(); }

} // namespace tte::cosim
