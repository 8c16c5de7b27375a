// ttesim-capture: a libpcap capture of one interface into a nanosecond pcap file, for the
// measured suite. Timestamps are the kernel's (CLOCK_REALTIME, taken when the frame passes the
// packet tap: on transmit after the qdisc, on receive when the frame enters the stack).
//
// Runs until SIGTERM/SIGINT or --duration; touches --ready once the capture is live, so the
// driver starts the traffic only then. Prints the kernel's drop count at the end and exits 1
// when the kernel dropped frames (the capture would be incomplete).
#include <pcap/pcap.h>

#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include <boost/program_options.hpp>

#include "validation/measured/tools/raw_link.h"

namespace po = boost::program_options;

namespace {
pcap_t* handle = nullptr;
void on_signal(int) {
    if (handle) pcap_breakloop(handle);
}
} // namespace

int main(int argc, char** argv) try {
    po::options_description opts("ttesim-capture: capture one interface to a nanosecond pcap file");
    opts.add_options()("help,h", "show this help")
        ("iface", po::value<std::string>()->required(), "interface")
        ("out", po::value<std::string>()->required(), "pcap file to write")
        ("filter", po::value<std::string>()->default_value(""), "BPF filter (e.g. 'ether[0:4] = 0x03040506')")
        ("snaplen", po::value<int>()->default_value(96), "bytes kept per frame")
        ("duration", po::value<std::string>()->default_value("60 s"), "stop after this long at the latest")
        ("ready", po::value<std::string>()->default_value(""), "file to create once the capture is live");
    const auto parsed = tte::measured::parse_tool_options(argc, argv, opts);
    if (!parsed) return 0;
    const po::variables_map& vm = *parsed;
    const std::string iface = vm["iface"].as<std::string>(), out = vm["out"].as<std::string>();
    const std::int64_t end = tte::measured::realtime_ns() +
                             tte::measured::parse_time_option("duration", vm["duration"].as<std::string>()) / 1000;
    char err[PCAP_ERRBUF_SIZE] = {};
    handle = pcap_create(iface.c_str(), err);
    if (!handle) throw std::runtime_error(iface + ": " + err);
    pcap_set_snaplen(handle, vm["snaplen"].as<int>());
    pcap_set_promisc(handle, 1);
    pcap_set_immediate_mode(handle, 1);
    pcap_set_buffer_size(handle, 32 << 20);
    pcap_set_timeout(handle, 50);
    if (pcap_set_tstamp_precision(handle, PCAP_TSTAMP_PRECISION_NANO) != 0)
        throw std::runtime_error(iface + ": nanosecond timestamps not supported");
    if (int rc = pcap_activate(handle); rc < 0) throw std::runtime_error(iface + ": " + pcap_geterr(handle));
    if (const std::string f = vm["filter"].as<std::string>(); !f.empty()) {
        bpf_program prog{};
        if (pcap_compile(handle, &prog, f.c_str(), 1, PCAP_NETMASK_UNKNOWN) != 0 || pcap_setfilter(handle, &prog) != 0)
            throw std::runtime_error("filter '" + f + "': " + pcap_geterr(handle));
        pcap_freecode(&prog);
    }
    pcap_dumper_t* dump = pcap_dump_open(handle, out.c_str());
    if (!dump) throw std::runtime_error(out + ": " + pcap_geterr(handle));
    std::signal(SIGTERM, on_signal);
    std::signal(SIGINT, on_signal);
    if (const std::string r = vm["ready"].as<std::string>(); !r.empty()) std::ofstream(r) << "ready\n";
    long long frames = 0;
    for (;;) {
        const int n = pcap_dispatch(handle, -1, pcap_dump, reinterpret_cast<u_char*>(dump));
        if (n < 0) break;   // breakloop (-2) or error (-1)
        frames += n;
        if (tte::measured::realtime_ns() >= end) break;
    }
    pcap_stat st{};
    pcap_stats(handle, &st);
    pcap_dump_close(dump);
    pcap_close(handle);
    std::fprintf(stderr, "ttesim-capture %s: %lld frames, %u dropped by the kernel\n", iface.c_str(), frames,
                 st.ps_drop);
    return st.ps_drop ? 1 : 0;
} catch (const std::exception& e) {
    std::cerr << "ttesim-capture: " << e.what() << "\n";
    return 2;
}
