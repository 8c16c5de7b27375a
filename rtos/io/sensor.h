#pragma once
// An active sensor (paper §3.1.4): at offset + k * period of its clock it samples a plant
// variable into its register, then raises its IRQ so that the PE fetches the value with a
// bus read. Its clock is its own (independent, drifting) or the PE's (synchronised:
// pe_clock::synchronised(rtos.clock().base())).
//
// Registers (bus target, read only, any aligned or unaligned part of the 24 bytes):
//   0  double   value of the last sample
//   8  int64    simulation time of the last sample, ps (-1 before the first)
//   16 uint64   samples taken
#include <cstdint>
#include <string>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "rtos/hal/irq_if.h"
#include "rtos/io/plant_variables.h"
#include "rtos/kernel/pe_clock.h"
#include "ttethernet/core/random.h"

namespace tte::rtos {

struct sensor_params {
    std::string variable;
    ps_t period = 0;   // local-clock ps, > 0
    ps_t offset = 0;
    std::uint32_t irq = 0;
    // Measurement noise: a zero-mean Gaussian of this standard deviation (units of the
    // variable; 0: exact) added to every sample, drawn from the sensor's own stream
    // (seed, module name), so noise is reproducible and independent of other components.
    double noise_stddev = 0;
    std::uint64_t seed = 1;
};

class sensor : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(sensor);
    tlm_utils::simple_target_socket_optional<sensor> socket;   // optional: a sensor no PE reads
    sc_core::sc_port<irq_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> irq;

    static constexpr std::uint64_t value_register = 0;
    static constexpr std::uint64_t time_register = 8;
    static constexpr std::uint64_t count_register = 16;
    static constexpr std::uint32_t register_bytes = 24;

    sensor(sc_core::sc_module_name name, const sensor_params& p, plant_variables& plant, pe_clock clock = {});
    // The clock was corrected: re-arm the next sample on it.
    void clock_changed();
    // For a caller perhaps ahead of the kernel: true if the armed sample still fires in time
    // on the corrected clock; false: clock_changed() is needed, at the kernel's time.
    bool follow_clock() const;

    double value() const { return value_; }
    ps_t sampled_at() const { return sampled_at_; }
    std::uint64_t samples() const { return samples_; }

  private:
    void start_of_simulation() override;
    void sample();
    void arm();
    ps_t sample_due(ps_t now) const;   // simulation instant of the next sample, >= now
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned int transport_dbg(tlm::tlm_generic_payload& gp);
    unsigned int copy_registers(tlm::tlm_generic_payload& gp);

    sensor_params params_;
    plant_variables& plant_;
    plant_variables::handle variable_ = 0;
    pe_clock clock_;
    ps_t next_local_ = 0;
    ps_t armed_ = -1;   // the instant due_ is armed for (simulation time)
    double value_ = 0;
    ps_t sampled_at_ = -1;
    std::uint64_t samples_ = 0;
    sc_core::sc_event due_;
    random_stream noise_;
};

} // namespace tte::rtos
