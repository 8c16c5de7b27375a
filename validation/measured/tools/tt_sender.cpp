// ttesim-tt-sender: time-triggered raw Ethernet frames on one interface, for the measured
// suite (validation/measured/README.md).
//
// Slot k (k = 0, 1, ...) starts at t0 + k x period on CLOCK_REALTIME; at its offset the
// sender sends one TT frame of size sizes[k mod n] — the sizes take turns, so slow drifts of
// the machine (other load, frequency changes) touch every size alike. The frame is laid out as
// tte::encode_frame writes it (without the FCS, which the NIC appends): destination = CT
// marker + CT-ID, CT-ID = the frame size in bytes (so each size is its own VL, "TT 124"),
// 802.3 length field, the ttesim header with a per-VL sequence number and `created` = the
// wall-clock instant just before send() in ps modulo 2^64 (raw_link.h).
//
// A slot whose send instant has already passed by more than --max-late when the sender wakes
// (the machine stalled it) is skipped, not sent late: a time-triggered sender sends in its
// slot or not at all, and a burst of late frames would queue behind each other.
//
// Prints one line: frames sent, slots skipped, the worst lateness of a send, and t0.
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include <sys/socket.h>

#include <boost/program_options.hpp>

#include "validation/measured/tools/raw_link.h"

namespace po = boost::program_options;
using namespace tte;

int main(int argc, char** argv) try {
    po::options_description opts("ttesim-tt-sender: time-triggered raw Ethernet frames");
    opts.add_options()("help,h", "show this help")
        ("iface", po::value<std::string>()->required(), "interface to send on")
        ("sizes", po::value<std::string>()->default_value("64"), "frame sizes in bytes incl. FCS, comma separated; they take turns")
        ("period", po::value<std::string>()->default_value("1 ms"), "slot length (one frame per slot)")
        ("offset", po::value<std::string>()->default_value("100 us"), "send offset in the slot")
        ("count", po::value<unsigned>()->default_value(1000), "frames to send")
        ("ct-marker", po::value<std::string>()->default_value("0x03040506"), "CT marker (destination MAC bytes 0..3)")
        ("start-delay", po::value<std::string>()->default_value("200 ms"), "t0 = the next whole slot after now + this")
        ("priority", po::value<int>()->default_value(50), "SCHED_FIFO priority (0: leave the scheduler alone)")
        ("max-late", po::value<std::string>()->default_value("200 us"), "skip a slot woken up later than this");
    const auto parsed = tte::measured::parse_tool_options(argc, argv, opts);
    if (!parsed) return 0;
    const po::variables_map& vm = *parsed;

    std::vector<std::uint32_t> sizes;
    {
        std::stringstream ss(vm["sizes"].as<std::string>());
        std::string item;
        while (std::getline(ss, item, ',')) sizes.push_back(measured::parse_size_option("sizes", item + " B"));
        if (sizes.empty()) throw std::invalid_argument("--sizes: no size given");
    }
    const std::int64_t period_ns = measured::parse_time_option("period", vm["period"].as<std::string>()) / 1000;
    const std::int64_t offset_ns = measured::parse_time_option("offset", vm["offset"].as<std::string>()) / 1000;
    const std::int64_t delay_ns = measured::parse_time_option("start-delay", vm["start-delay"].as<std::string>()) / 1000;
    if (period_ns <= 0 || offset_ns >= period_ns) throw std::invalid_argument("--offset must lie inside --period");
    const std::uint32_t marker = static_cast<std::uint32_t>(std::stoul(vm["ct-marker"].as<std::string>(), nullptr, 0));
    const unsigned count = vm["count"].as<unsigned>();
    const std::int64_t max_late_ns = measured::parse_time_option("max-late", vm["max-late"].as<std::string>()) / 1000;

    measured::raw_link link = measured::open_raw_link(vm["iface"].as<std::string>());
    if (vm["priority"].as<int>() > 0 && !measured::make_realtime(vm["priority"].as<int>()))
        std::cerr << "ttesim-tt-sender: SCHED_FIFO not permitted, running with the normal scheduler\n";

    // Frames are prepared before the loop: only `created` and the send remain per slot.
    std::vector<std::vector<std::uint8_t>> bytes;
    for (std::uint32_t s : sizes) {
        frame f;
        f.cls = traffic_class::tt;
        f.vl = static_cast<std::uint16_t>(s);
        f.size = static_cast<std::uint16_t>(s);
        f.dst = mac_address::critical(marker, f.vl);
        f.src = link.mac;
        f.ethertype = static_cast<std::uint16_t>(s - eth_header_bytes - fcs_bytes);
        bytes.push_back(measured::wire_bytes(f));
    }
    // ttesim header fields inside the bytes (frame_codec.h): seq at 14+6, created at 14+10.
    auto put = [](std::uint8_t* p, std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * (n - 1 - i)));
    };

    const std::int64_t now = measured::realtime_ns();
    const std::int64_t t0 = ((now + delay_ns) / period_ns + 1) * period_ns;
    std::int64_t worst_late = 0;
    unsigned sent = 0, errors = 0, skipped = 0;
    for (unsigned k = 0; k < count; ++k) {
        const std::int64_t at = t0 + static_cast<std::int64_t>(k) * period_ns + offset_ns;
        measured::sleep_until_ns(at);
        std::vector<std::uint8_t>& b = bytes[k % sizes.size()];
        put(b.data() + 20, k / sizes.size(), 4);
        const std::int64_t t = measured::realtime_ns();
        if (t - at > max_late_ns) {
            ++skipped;
            continue;
        }
        put(b.data() + 24, static_cast<std::uint64_t>(t) * 1000ULL, 8);   // ps modulo 2^64
        if (send(link.fd, b.data(), b.size(), 0) == static_cast<ssize_t>(b.size())) ++sent;
        else ++errors;
        worst_late = std::max(worst_late, t - at);
    }
    std::printf("sent %u frames (%u errors), %u late slots skipped, worst lateness %lld ns, t0 %lld ns\n", sent,
                errors, skipped, static_cast<long long>(worst_late), static_cast<long long>(t0));
    return errors ? 1 : 0;
} catch (const std::exception& e) {
    std::cerr << "ttesim-tt-sender: " << e.what() << "\n";
    return 2;
}
