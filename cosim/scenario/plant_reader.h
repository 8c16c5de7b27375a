#pragma once
// Internal to the scenario loader: the `plant:` section (issue 5) and what the loader needs
// to know about a plant model's variables to check sensors and actuators against it.
#include <string>
#include <vector>

#include "cosim/scenario/physical_units.h"
#include "cosim/scenario/yaml_reader.h"

namespace tte::cosim::detail {

void read_plant(diagnostics& d, const located& at, plant_config& out);

// The variables of the configured model: outputs (what sensors may read) and inputs (what
// actuators may write).
struct plant_signature {
    std::vector<std::string> outputs, inputs;
};
plant_signature signature_of(const plant_config& p);

// The host-vehicle parameters accepted under plant.host (besides speed and position), with
// their physical kind; `torque_map` is a list of [speed, torque] pairs.
struct vehicle_param_key {
    const char* name;
    physical kind;
    bool positive;   // must be > 0 (else >= 0)
};
const std::vector<vehicle_param_key>& vehicle_param_keys();

} // namespace tte::cosim::detail
