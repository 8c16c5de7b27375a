#include "rtos/hal/hal.h"

#include <string>

namespace tte::rtos {

hal::hal(sc_core::sc_module_name name)
    : sc_core::sc_module(name), bus_socket("bus_socket"), irq_in("irq_in"), cpu("cpu") {
    irq_in.bind(*this);
}

bus_result hal::read(std::uint64_t address, std::uint8_t* data, std::uint32_t size, network_extension* ext) {
    return transport(tlm::TLM_READ_COMMAND, address, data, size, ext);
}

bus_result hal::write(std::uint64_t address, const std::uint8_t* data, std::uint32_t size, network_extension* ext) {
    // The generic payload has one data pointer for both directions; a write target only reads it.
    return transport(tlm::TLM_WRITE_COMMAND, address, const_cast<std::uint8_t*>(data), size, ext);
}

bus_result hal::transport(tlm::tlm_command cmd, std::uint64_t address, std::uint8_t* data, std::uint32_t size,
                          network_extension* ext) {
    if (bus_socket.size() == 0) {
        SC_REPORT_ERROR("ttesim/rtos/hal", (std::string(name()) + ": no bus bound").c_str());
        return {tlm::TLM_ADDRESS_ERROR_RESPONSE, 0};
    }
    ++transactions_;
    gp_.set_command(cmd);
    gp_.set_address(address);
    gp_.set_data_ptr(data);
    gp_.set_data_length(size);
    gp_.set_streaming_width(size);
    gp_.set_byte_enable_ptr(nullptr);
    gp_.set_byte_enable_length(0);
    gp_.set_dmi_allowed(false);
    gp_.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    if (ext) gp_.set_extension(ext);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    bus_socket->b_transport(gp_, delay);
    if (ext) gp_.clear_extension(ext);   // the caller owns it; the payload must not free it
    return {gp_.get_response_status(), static_cast<ps_t>(delay.value())};
}

void hal::raise(std::uint32_t line) {
    ++irqs_[line];
    if (cpu.size() > 0) cpu->raise(line);
}

std::uint64_t hal::irqs(std::uint32_t line) const {
    const auto it = irqs_.find(line);
    return it == irqs_.end() ? 0 : it->second;
}

} // namespace tte::rtos
