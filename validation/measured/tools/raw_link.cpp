#include "validation/measured/tools/raw_link.h"

#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <iostream>
#include <stdexcept>

#include "cosim/scenario/units.h"
#include "ttethernet/core/frame_codec.h"

namespace tte::measured {

raw_link open_raw_link(const std::string& iface, int sndbuf) {
    auto fail = [&](const std::string& what) {
        throw std::runtime_error("interface " + iface + ": " + what + ": " + std::strerror(errno));
    };
    raw_link l;
    // Protocol 0: send only, the socket receives nothing (no per-frame cost for the flood).
    l.fd = socket(AF_PACKET, SOCK_RAW, 0);
    if (l.fd < 0) fail("cannot open an AF_PACKET socket (needs CAP_NET_RAW)");
    l.ifindex = static_cast<int>(if_nametoindex(iface.c_str()));
    if (l.ifindex == 0) fail("no such interface");
    ifreq ifr{};
    std::strncpy(ifr.ifr_name, iface.c_str(), IFNAMSIZ - 1);
    if (ioctl(l.fd, SIOCGIFHWADDR, &ifr) < 0) fail("cannot read the MAC address");
    std::memcpy(l.mac.bytes.data(), ifr.ifr_hwaddr.sa_data, 6);
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_ifindex = l.ifindex;
    addr.sll_protocol = 0;
    if (bind(l.fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) < 0) fail("cannot bind");
    if (sndbuf > 0 && setsockopt(l.fd, SOL_SOCKET, SO_SNDBUF, &sndbuf, sizeof sndbuf) < 0) fail("SO_SNDBUF");
    return l;
}

std::uint64_t realtime_ps() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    // Unsigned arithmetic: wraps modulo 2^64 by definition.
    return static_cast<std::uint64_t>(ts.tv_sec) * 1'000'000'000'000ULL + static_cast<std::uint64_t>(ts.tv_nsec) * 1000ULL;
}

std::int64_t realtime_ns() {
    timespec ts{};
    clock_gettime(CLOCK_REALTIME, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}

void sleep_until_ns(std::int64_t t) {
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(t / 1'000'000'000LL);
    ts.tv_nsec = static_cast<long>(t % 1'000'000'000LL);
    while (clock_nanosleep(CLOCK_REALTIME, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
}

std::vector<std::uint8_t> wire_bytes(const frame& f) {
    std::vector<std::uint8_t> buf(max_frame_bytes);
    const std::size_t n = encode_frame(f, buf.data());
    buf.resize(n - fcs_bytes);
    return buf;
}

bool make_realtime(int priority) {
    sched_param p{};
    p.sched_priority = priority;
    if (sched_setscheduler(0, SCHED_FIFO, &p) != 0) return false;
    mlockall(MCL_CURRENT | MCL_FUTURE);
    return true;
}

std::int64_t parse_time_option(const std::string& name, const std::string& text) {
    const auto v = cosim::parse_time(text);
    if (!v) throw std::invalid_argument("--" + name + " '" + text + "': " + v.error);
    return *v;
}

std::optional<boost::program_options::variables_map> parse_tool_options(
    int argc, char** argv, const boost::program_options::options_description& opts) {
    namespace po = boost::program_options;
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, opts), vm);
    if (vm.count("help")) {
        std::cout << opts << "\n";
        return std::nullopt;
    }
    po::notify(vm);
    return vm;
}

std::uint32_t parse_size_option(const std::string& name, const std::string& text) {
    const auto v = cosim::parse_size(text);
    if (!v) throw std::invalid_argument("--" + name + " '" + text + "': " + v.error);
    if (*v < min_frame_bytes || *v > max_frame_bytes)
        throw std::invalid_argument("--" + name + " '" + text + "': a frame is 64..1518 B (incl. FCS)");
    return static_cast<std::uint32_t>(*v);
}

} // namespace tte::measured

// The frame codec comes with SystemC (ttethernet_core), whose library main() refers to
// sc_main. The tools have their own main(), which the linker takes; this only satisfies the
// reference and never runs.
int sc_main(int, char**) { return 1; }
