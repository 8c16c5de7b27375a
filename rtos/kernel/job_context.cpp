#include "rtos/kernel/job_context.h"

#include <cstring>

#include "rtos/hal/hal_if.h"

namespace tte::rtos {

namespace {
constexpr const char* msg_type = "ttesim/rtos/job";
}

ps_t job_context::local_now() const { return s_.clock ? s_.clock->local_now() : now_ps(); }

shared_memory& job_context::memory() const {
    if (!s_.memory) SC_REPORT_ERROR(msg_type, "no shared memory");
    return *s_.memory;
}

double job_context::read(var_id v) const { return memory().get(v); }
double job_context::read(std::string_view name) const { return memory().get(memory().declare(name)); }
void job_context::write(std::string_view name, double value) { out_.variable(memory().declare(name), value); }

message_view job_context::latest(message_id id) const {
    if (!s_.messages) {
        SC_REPORT_ERROR(msg_type, (std::string(s_.pe) + "." + task_ + ": no message port").c_str());
        return {};
    }
    return s_.messages->latest(id);
}

std::optional<double> job_context::latest_value(message_id id) const {
    const message_view m = latest(id);
    if (!m.valid() || m.size < sizeof(double)) return std::nullopt;
    double v = 0;
    std::memcpy(&v, m.data, sizeof v);
    return v;
}

bool job_context::device_read(std::uint64_t address, void* data, std::uint32_t size) const {
    if (!s_.hal) {
        SC_REPORT_ERROR(msg_type, (std::string(s_.pe) + "." + task_ + ": no HAL bound").c_str());
        return false;
    }
    return s_.hal->read(address, static_cast<std::uint8_t*>(data), size).ok();
}

std::optional<double> job_context::device_read_value(std::uint64_t address) const {
    double v = 0;
    if (!device_read(address, &v, sizeof v)) return std::nullopt;
    return v;
}

} // namespace tte::rtos
