#include "rtos/io/actuator.h"

#include <algorithm>
#include <cstring>

namespace tte::rtos {

namespace {
constexpr const char* msg_type = "ttesim/rtos/actuator";
}

actuator::actuator(sc_core::sc_module_name name, const actuator_params& p, plant_variables& plant)
    : sc_core::sc_module(name), socket("socket"), params_(p), plant_(plant) {
    const auto h = plant_.find(params_.variable);
    if (!h) SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": no plant variable " + params_.variable).c_str());
    else variable_ = *h;
    socket.register_b_transport(this, &actuator::b_transport);
    SC_METHOD(apply);
    sensitive << due_;
    dont_initialize();
}

void actuator::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    if (gp.get_address() != value_register || gp.get_data_length() != sizeof(double) || gp.get_byte_enable_ptr()) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    if (gp.is_read()) {
        std::memcpy(gp.get_data_ptr(), &value_, sizeof value_);
    } else {
        double v = 0;
        std::memcpy(&v, gp.get_data_ptr(), sizeof v);
        const ps_t now = now_ps();
        const ps_t at = now + static_cast<ps_t>(delay.value());
        const auto pos = std::upper_bound(pending_.begin(), pending_.end(), at,
                                          [](ps_t t, const pending& p) { return t < p.at; });
        pending_.insert(pos, {at, v});
        due_.cancel();
        due_.notify(to_sc(pending_.front().at - now));
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void actuator::apply() {
    const ps_t now = now_ps();
    std::size_t n = 0;
    while (n < pending_.size() && pending_[n].at <= now) {
        value_ = pending_[n].value;
        plant_.set(variable_, value_);
        last_write_ = now;
        ++writes_;
        ++n;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
    if (!pending_.empty()) due_.notify(to_sc(pending_.front().at - now));
}

} // namespace tte::rtos
