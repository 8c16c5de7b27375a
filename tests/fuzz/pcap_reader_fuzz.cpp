// libFuzzer target: tte::fuzz::check_pcap_reader (pcap_reader_entry.h). Built with -DTTESIM_FUZZ=ON; run
// with tests/fuzz/run.sh pcap_reader SECONDS.
#include "tests/fuzz/fuzz_target.h"
#include "tests/fuzz/pcap_reader_entry.h"

TTESIM_FUZZ_TARGET(tte::fuzz::check_pcap_reader)
