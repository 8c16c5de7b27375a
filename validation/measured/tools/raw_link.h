#pragma once
// Shared by the measured suite's tools: an AF_PACKET socket bound to one interface, the
// wall clock in picoseconds, and frames laid out exactly as tte::encode_frame writes them.
//
// Wall-clock stamps: the ttesim header's `created` field (u64 ps) cannot hold picoseconds
// since 1970 (that needs 71 bits), so the tools write CLOCK_REALTIME in ps modulo 2^64;
// the delay extractor takes capture time minus `created` modulo 2^64 (traces/delay_extractor.h,
// extract_send_delays), which is exact for any delay below 2^63 ps (106 days).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "ttethernet/core/frame.h"

namespace tte::measured {

struct raw_link {
    int fd = -1;
    int ifindex = 0;
    mac_address mac;            // the interface's own address
};

// Opens and binds the socket; throws std::runtime_error naming the interface. sndbuf > 0 sets
// SO_SNDBUF (bytes): frames waiting in the qdisc count against it, so a small value makes
// send() block while the queue is full instead of spinning or dropping.
raw_link open_raw_link(const std::string& iface, int sndbuf = 0);

// CLOCK_REALTIME in ps, modulo 2^64 (the clock of the kernel's capture timestamps).
std::uint64_t realtime_ps();
// CLOCK_REALTIME in ns (signed, for sleeping).
std::int64_t realtime_ns();
// Sleeps until the absolute CLOCK_REALTIME instant (TIMER_ABSTIME; restarts on EINTR).
void sleep_until_ns(std::int64_t t);

// The bytes of `f` as the NIC is handed them: encode_frame without the 4-byte FCS, which the
// hardware (or nobody, on a veth) appends. Returns f.size - 4 bytes.
std::vector<std::uint8_t> wire_bytes(const frame& f);

// Best effort: SCHED_FIFO at `priority` and locked memory, to cut wake-up jitter. Returns false
// (and changes nothing) where that is not permitted.
bool make_realtime(int priority);

// "100 us" -> ps; "64 B" -> bytes; throw std::invalid_argument naming the option.
std::int64_t parse_time_option(const std::string& name, const std::string& text);
std::uint32_t parse_size_option(const std::string& name, const std::string& text);

// The tool's command line against `opts`: nothing (after printing the options) for --help,
// else the checked values (boost::program_options errors propagate, naming the option).
std::optional<boost::program_options::variables_map> parse_tool_options(
    int argc, char** argv, const boost::program_options::options_description& opts);

} // namespace tte::measured
