// ttesim-be-flooder: saturates an interface with best-effort frames, for the measured suite.
//
// A frame the qdisc drops (queue full: ENOBUFS) is counted as refused; the flooder then
// pauses for about one frame time before it tries again.
// Frames carry the ttesim header (class BE, flow `--flow`, per-flow sequence number, created
// = wall clock in ps modulo 2^64), so their delays can be extracted like the TT ones. A small
// socket send buffer makes send() block while the shaper's queue holds that many frames: the
// queue never runs dry, and the flooder sleeps instead of spinning on a CPU.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <sys/socket.h>

#include <boost/program_options.hpp>

#include "ttethernet/core/frame_codec.h"
#include "validation/measured/tools/raw_link.h"

namespace po = boost::program_options;
using namespace tte;

namespace {
volatile std::sig_atomic_t stop = 0;
void on_signal(int) { stop = 1; }
} // namespace

int main(int argc, char** argv) try {
    po::options_description opts("ttesim-be-flooder: best-effort frames as fast as the shaper takes them");
    opts.add_options()("help,h", "show this help")
        ("iface", po::value<std::string>()->required(), "interface to send on")
        ("dst", po::value<std::string>()->required(), "destination MAC")
        ("size", po::value<std::string>()->default_value("1518"), "frame size in bytes incl. FCS")
        ("flow", po::value<unsigned>()->default_value(1), "BE flow number in the ttesim header")
        ("duration", po::value<std::string>()->default_value("5 s"), "how long to send (or until SIGTERM)")
        ("queue", po::value<int>()->default_value(8), "frames the socket may have queued (SO_SNDBUF)")
        ("priority", po::value<int>()->default_value(0), "SCHED_FIFO priority (0: the normal scheduler)");
    const auto parsed = tte::measured::parse_tool_options(argc, argv, opts);
    if (!parsed) return 0;
    const po::variables_map& vm = *parsed;
    const auto dst = mac_address::parse(vm["dst"].as<std::string>());
    if (!dst) throw std::invalid_argument("--dst '" + vm["dst"].as<std::string>() + "' is not a MAC address");
    const std::uint32_t size = measured::parse_size_option("size", vm["size"].as<std::string>() + " B");
    const std::int64_t duration_ns = measured::parse_time_option("duration", vm["duration"].as<std::string>()) / 1000;
    // The kernel doubles SO_SNDBUF and charges each frame its buffer's true size (~2x a
    // 1.5 kB frame), so `queue` frames of `size` bytes is about queue x size.
    const int sndbuf = vm["queue"].as<int>() * static_cast<int>(size);
    measured::raw_link link = measured::open_raw_link(vm["iface"].as<std::string>(), sndbuf);
    // Real-time priority keeps the queue full while the machine is busy with other work; the
    // flooder blocks in send() almost all the time, so it takes little CPU.
    if (vm["priority"].as<int>() > 0 && !measured::make_realtime(vm["priority"].as<int>()))
        std::cerr << "ttesim-be-flooder: SCHED_FIFO not permitted, running with the normal scheduler\n";

    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    frame f;
    f.cls = traffic_class::be;
    f.vl = static_cast<std::uint16_t>(vm["flow"].as<unsigned>());
    f.size = static_cast<std::uint16_t>(size);
    f.dst = *dst;
    f.src = link.mac;
    f.ethertype = ethertype_be_default;
    std::vector<std::uint8_t> b = measured::wire_bytes(f);
    auto put = [](std::uint8_t* p, std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * (n - 1 - i)));
    };
    const std::int64_t end = measured::realtime_ns() + duration_ns;
    std::uint64_t sent = 0, refused = 0;
    for (std::uint32_t seq = 0; !stop && measured::realtime_ns() < end;) {
        put(b.data() + 20, seq, 4);
        put(b.data() + 24, measured::realtime_ps(), 8);
        // Blocks while the socket's frames fill its send buffer; ENOBUFS = the qdisc dropped it.
        if (send(link.fd, b.data(), b.size(), 0) == static_cast<ssize_t>(b.size())) {
            ++sent;
            ++seq;
        } else {
            // The qdisc was full and dropped the frame: back off for about one frame time
            // at 100 Mbit/s instead of spinning on a CPU.
            ++refused;
            measured::sleep_until_ns(measured::realtime_ns() + 100'000);
        }
    }
    std::printf("sent %llu BE frames of %u B (%llu refused)\n", static_cast<unsigned long long>(sent), size,
                static_cast<unsigned long long>(refused));
    return 0;
} catch (const std::exception& e) {
    std::cerr << "ttesim-be-flooder: " << e.what() << "\n";
    return 2;
}
