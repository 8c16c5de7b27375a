#pragma once
// The system-call interface a task body sees for one job (paper §3.2: tasks "acquire RTOS
// services, such as inter-node communication, via system calls").
//
// Reads happen now (when the job starts) and never block: shared variables hold their last
// committed value, messages their last received value, devices their latched registers.
// Writes are recorded and published when the job finishes, in the order they were issued:
// shared variables are committed, messages handed to the message port, device writes sent
// over the bus. A job_context lives on the stack for the duration of the body call.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rtos/kernel/message_port.h"
#include "rtos/kernel/output_buffer.h"
#include "rtos/kernel/pe_clock.h"
#include "rtos/kernel/shared_memory.h"

namespace tte::rtos {

class hal_if;

// What the RTOS lends a job (null members: the service is not configured).
struct job_services {
    shared_memory* memory = nullptr;
    message_port* messages = nullptr;
    hal_if* hal = nullptr;
    const pe_clock* clock = nullptr;
    const char* pe = "";
};

class job_context {
  public:
    job_context(const job_services& s, const std::string& task, std::uint32_t job, ps_t release, ps_t deadline,
                output_buffer& out)
        : s_(s), task_(task), job_(job), release_(release), deadline_(deadline), out_(out) {}

    // --- this job ---
    const std::string& task() const { return task_; }
    std::uint32_t job() const { return job_; }           // activation number, from 1
    ps_t release() const { return release_; }            // simulation time
    ps_t deadline() const { return deadline_; }          // absolute simulation time (-1: none)
    ps_t now() const { return now_ps(); }
    ps_t local_now() const;                              // on the PE's clock

    // --- shared memory (tasks on this PE); a name is declared on first use ---
    double read(var_id v) const;
    double read(std::string_view name) const;
    void write(var_id v, double value) { out_.variable(v, value); }
    void write(std::string_view name, double value);

    // --- state messages (tasks on other nodes) ---
    message_view latest(message_id id) const;
    // The first 8 bytes of the last value as a double; nullopt before the first one.
    std::optional<double> latest_value(message_id id) const;
    void send(message_id id, const void* data, std::size_t size) { out_.message(id, data, size); }
    void send_value(message_id id, double v) { send(id, &v, sizeof v); }

    // --- devices, through the HAL and the node bus ---
    bool device_read(std::uint64_t address, void* data, std::uint32_t size) const;
    std::optional<double> device_read_value(std::uint64_t address) const;
    void device_write(std::uint64_t address, const void* data, std::uint32_t size) {
        out_.device(address, data, size);
    }
    void device_write_value(std::uint64_t address, double v) { device_write(address, &v, sizeof v); }

  private:
    shared_memory& memory() const;
    const job_services& s_;
    const std::string& task_;
    std::uint32_t job_;
    ps_t release_, deadline_;
    output_buffer& out_;
};

} // namespace tte::rtos
