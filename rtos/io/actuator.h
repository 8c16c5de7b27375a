#pragma once
// A passive actuator (paper §3.1.4): the PE writes it over the bus, periodically or
// sporadically, and it sets a plant variable. A write takes effect at the end of its bus
// transaction (now + annotated delay), not when it was issued.
//
// Register (bus target): 0  double  the actuation value (a read returns the value in effect).
#include <cstdint>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_target_socket.h>

#include "rtos/io/plant_variables.h"
#include "ttethernet/core/time.h"

namespace tte::rtos {

struct actuator_params {
    std::string variable;
};

class actuator : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(actuator);
    tlm_utils::simple_target_socket_optional<actuator> socket;

    static constexpr std::uint64_t value_register = 0;

    actuator(sc_core::sc_module_name name, const actuator_params& p, plant_variables& plant);

    double value() const { return value_; }
    ps_t last_write() const { return last_write_; }   // -1: never written
    std::uint64_t writes() const { return writes_; }

  private:
    void apply();
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);

    struct pending {
        ps_t at;
        double value;
    };
    actuator_params params_;
    plant_variables& plant_;
    plant_variables::handle variable_ = 0;
    std::vector<pending> pending_;   // sorted by time (normally one at most)
    double value_ = 0;
    ps_t last_write_ = -1;
    std::uint64_t writes_ = 0;
    sc_core::sc_event due_;
};

} // namespace tte::rtos
