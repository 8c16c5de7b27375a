#pragma once
// Reads an Ethernet capture (pcap or pcapng, any timestamp precision) back into memory, for
// tests and validation: timestamps become integer picoseconds (exact for ns and µs files).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ttethernet/core/time.h"

namespace tte::traces {

struct pcap_record {
    ps_t timestamp = 0;                 // ps since the time base (read_pcap's base_seconds)
    std::uint32_t original_length = 0;  // length on the wire (== bytes.size() unless snapped)
    std::vector<std::uint8_t> bytes;    // the captured bytes
};

// Bounds on what the reader accepts: the records are held in memory (about 40 B each plus
// their bytes), so without them a hostile or mistaken input — a sparse file that claims 10^9
// records, a multi-gigabyte capture — would exhaust memory before an error could be given.
// The file size is checked before the first record is read (regular files and memory only).
struct pcap_limits {
    std::uint64_t max_file_bytes = std::uint64_t{1} << 30;   // 1 GiB
    std::uint64_t max_records = 10'000'000;
};

// Timestamps are ps since `base_seconds` (seconds of the file's clock), within ±53 days of it
// so that the difference of any two (a delay) fits in 64-bit ps too: a wall-clock capture
// (tcpdump, dumpcap: seconds since 1970) needs a base near its first record —
// first_record_second() — while simulator captures start at 0.
// Throws std::runtime_error naming the file when it is missing or unreadable, is not a
// capture file, is truncated (also in the middle of a record), its link type is not
// Ethernet (DLT_EN10MB), a timestamp lies more than 53 days from the base, it exceeds a
// limit, or a record is inconsistent: more captured bytes than the frame's length, or (classic
// pcap) more than the file's snap length, which libpcap would silently cut. A record longer
// than 262144 B is an error of libpcap. Errors inside a record name it ("record 3: ...").
std::vector<pcap_record> read_pcap(const std::string& path, std::int64_t base_seconds = 0,
                                   const pcap_limits& limits = {});
// The same for a capture in memory; `name` is only used in messages.
std::vector<pcap_record> read_pcap_bytes(const std::uint8_t* data, std::size_t size, const std::string& name,
                                         std::int64_t base_seconds = 0, const pcap_limits& limits = {});
// The seconds field of the first record (nullopt for an empty capture); same errors as read_pcap.
std::optional<std::int64_t> first_record_second(const std::string& path);

} // namespace tte::traces
