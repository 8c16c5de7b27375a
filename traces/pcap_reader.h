#pragma once
// Reads an Ethernet capture (pcap or pcapng, any timestamp precision) back into memory, for
// tests and validation: timestamps become integer picoseconds (exact for ns and µs files).
#include <cstdint>
#include <string>
#include <vector>

#include "ttethernet/core/time.h"

namespace tte::traces {

struct pcap_record {
    ps_t timestamp = 0;                 // ps since the epoch of the file
    std::uint32_t original_length = 0;  // length on the wire (== bytes.size() unless snapped)
    std::vector<std::uint8_t> bytes;    // the captured bytes
};

// Throws std::runtime_error naming the file when it is missing or unreadable, is not a
// capture file, is truncated (also in the middle of a record), or its link type is not
// Ethernet (DLT_EN10MB).
std::vector<pcap_record> read_pcap(const std::string& path);

} // namespace tte::traces
