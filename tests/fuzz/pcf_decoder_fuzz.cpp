// libFuzzer target: tte::fuzz::check_pcf_decoder (pcf_decoder_entry.h). Built with -DTTESIM_FUZZ=ON; run
// with tests/fuzz/run.sh pcf_decoder SECONDS.
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/pcf_decoder_entry.h"

TTESIM_FUZZ_TARGET(tte::fuzz::check_pcf_decoder)
