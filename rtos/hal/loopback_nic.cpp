#include "rtos/hal/loopback_nic.h"

#include <algorithm>
#include <cstring>

#include "rtos/hal/network_extension.h"

namespace tte::rtos {

loopback_nic::loopback_nic(sc_core::sc_module_name name, loopback_message_port& network)
    : sc_core::sc_module(name), socket("socket"), network_(network) {
    socket.register_b_transport(this, &loopback_nic::b_transport);
}

void loopback_nic::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    network_extension* ext = gp.get_extension<network_extension>();
    if (!ext) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    if (gp.is_write()) {
        network_.send_at(ext->vl, gp.get_data_ptr(), gp.get_data_length(), now_ps() + static_cast<ps_t>(delay.value()));
    } else {
        const message_view m = network_.latest_at(ext->vl, now_ps());
        ext->count = m.count;
        ext->received = m.received;
        ext->length = static_cast<std::uint32_t>(m.size);
        if (m.valid()) std::memcpy(gp.get_data_ptr(), m.data, std::min<std::size_t>(m.size, gp.get_data_length()));
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

} // namespace tte::rtos
