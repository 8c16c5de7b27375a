#pragma once
// Turning a scenario's network.sync into what the devices run: the derived parameters and
// the role each device executes.
#include "cosim/scenario/scenario.h"
#include "ttethernet/device/tte_device.h"

namespace tte::cosim {

// network.sync completed with every derived value (derive_sync_params), plus the defaults
// that need the topology: max_transmission_delay, when not configured, is the longest path
// from an SM or SC to a CM, each hop counted as one maximum frame in progress (the PCF may
// wait behind it) + the PCF's own wire time + propagation, plus the technology latency of
// every switch in between.
sync_params derive_scenario_sync_params(const scenario& s);

tte_device::role_factory role_factory_for(sync_role_kind kind, integrity mode);

} // namespace tte::cosim
