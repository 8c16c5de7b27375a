// libFuzzer target: tte::fuzz::check_scenario_loader (scenario_loader_entry.h). Built with -DTTESIM_FUZZ=ON; run
// with tests/fuzz/run.sh scenario_loader SECONDS.
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/scenario_loader_entry.h"

TTESIM_FUZZ_TARGET(tte::fuzz::check_scenario_loader)
