#include "rtos/io/sensor.h"

#include <cmath>

#include <algorithm>
#include <cstring>

namespace tte::rtos {

namespace {
constexpr const char* msg_type = "ttesim/rtos/sensor";
}

sensor::sensor(sc_core::sc_module_name name, const sensor_params& p, plant_variables& plant, pe_clock clock)
    : sc_core::sc_module(name), socket("socket"), irq("irq"), params_(p), plant_(plant), clock_(clock),
      noise_(p.seed, this->name()) {
    const auto h = plant_.find(params_.variable);
    if (!h) SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": no plant variable " + params_.variable).c_str());
    else variable_ = *h;
    if (params_.period <= 0) SC_REPORT_ERROR(msg_type, (std::string(this->name()) + ": period must be > 0").c_str());
    socket.register_b_transport(this, &sensor::b_transport);
    socket.register_transport_dbg(this, &sensor::transport_dbg);
    SC_METHOD(sample);
    sensitive << due_;
    dont_initialize();
}

void sensor::start_of_simulation() {
    const ps_t from = clock_.local_at(now_ps());
    const ps_t k = from <= params_.offset ? 0 : (from - params_.offset + params_.period - 1) / params_.period;
    next_local_ = params_.offset + k * params_.period;
    arm();
}

void sensor::arm() {
    // Armed early for a far sample (early_arm_instant); a wake-up before the sample's local
    // time arms again (sample()).
    const ps_t now = now_ps();
    const ps_t at = sample_due(now);
    if (armed_in_time(armed_, at, now)) return;
    due_.cancel();
    armed_ = early_arm_instant(at, now, clock_);
    due_.notify(to_sc(armed_ - now));
}

ps_t sensor::sample_due(ps_t now) const { return std::max(clock_.sim_at(next_local_), now); }

void sensor::clock_changed() { arm(); }

bool sensor::follow_clock() const {
    const ps_t now = now_ps();
    return armed_in_time(armed_, sample_due(now), now);
}

void sensor::sample() {
    if (clock_.local_at(now_ps()) < next_local_) {   // woken early: the clock was stepped back
        arm();
        return;
    }
    value_ = plant_.get(variable_);
    if (params_.noise_stddev > 0) {
        // Box-Muller on two uniform draws (1 - unit() is in (0, 1], so the log is finite).
        const double u1 = 1.0 - noise_.unit(), u2 = noise_.unit();
        value_ += params_.noise_stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
    }
    sampled_at_ = now_ps();
    ++samples_;
    next_local_ += params_.period;
    arm();
    if (irq.size() > 0) irq->raise(params_.irq);
}

unsigned int sensor::copy_registers(tlm::tlm_generic_payload& gp) {
    std::uint8_t regs[register_bytes];
    std::memcpy(regs + value_register, &value_, 8);
    std::memcpy(regs + time_register, &sampled_at_, 8);
    std::memcpy(regs + count_register, &samples_, 8);
    const std::uint64_t a = gp.get_address();
    const std::uint32_t n = gp.get_data_length();
    if (gp.get_byte_enable_ptr() || a + n > register_bytes) return 0;
    std::memcpy(gp.get_data_ptr(), regs + a, n);
    return n;
}

void sensor::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& /*delay*/) {
    if (!gp.is_read()) {
        gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
        return;
    }
    gp.set_response_status(copy_registers(gp) == gp.get_data_length() ? tlm::TLM_OK_RESPONSE
                                                                      : tlm::TLM_ADDRESS_ERROR_RESPONSE);
}

unsigned int sensor::transport_dbg(tlm::tlm_generic_payload& gp) { return gp.is_read() ? copy_registers(gp) : 0; }

} // namespace tte::rtos
