#include "traces/pcap_reader.h"

#include <pcap/pcap.h>

#include <limits>
#include <memory>
#include <stdexcept>

namespace tte::traces {
namespace {

struct pcap_closer {
    void operator()(pcap_t* p) const { pcap_close(p); }
};
using pcap_handle = std::unique_ptr<pcap_t, pcap_closer>;

[[noreturn]] void fail(const std::string& path, const std::string& reason) {
    throw std::runtime_error("cannot read capture " + path + ": " + reason);
}

pcap_handle open_capture(const std::string& path) {
    char errbuf[PCAP_ERRBUF_SIZE] = {};
    // NANO: libpcap scales µs files up, so every file yields nanoseconds.
    pcap_handle p(pcap_open_offline_with_tstamp_precision(path.c_str(), PCAP_TSTAMP_PRECISION_NANO, errbuf));
    if (!p) fail(path, errbuf);
    const int link = pcap_datalink(p.get());
    if (link != DLT_EN10MB) {
        const char* name = pcap_datalink_val_to_name(link);
        fail(path, "link type " + std::to_string(link) + " (" + (name ? name : "unknown") +
                       ") is not Ethernet (DLT_EN10MB)");
    }
    return p;
}

// Whole seconds that still fit in a ps_t with room for the sub-second part (~106 days).
constexpr std::int64_t max_offset_seconds = std::numeric_limits<ps_t>::max() / ps_per_s - 1;

ps_t to_ps(const timeval& ts, std::int64_t base_seconds, const std::string& path) {
    const std::int64_t sec = static_cast<std::int64_t>(ts.tv_sec) - base_seconds;
    if (sec > max_offset_seconds || sec < -max_offset_seconds)
        fail(path, "timestamp " + std::to_string(ts.tv_sec) + " s is more than 106 days from the time base " +
                       std::to_string(base_seconds) + " s (picoseconds would overflow)");
    // With nanosecond precision tv_usec holds nanoseconds.
    return sec * ps_per_s + static_cast<ps_t>(ts.tv_usec) * ps_per_ns;
}

} // namespace

std::optional<std::int64_t> first_record_second(const std::string& path) {
    const pcap_handle p = open_capture(path);
    pcap_pkthdr* h = nullptr;
    const u_char* data = nullptr;
    const int rc = pcap_next_ex(p.get(), &h, &data);
    if (rc == PCAP_ERROR_BREAK) return std::nullopt;
    if (rc != 1) fail(path, pcap_geterr(p.get()));
    return static_cast<std::int64_t>(h->ts.tv_sec);
}

std::vector<pcap_record> read_pcap(const std::string& path, std::int64_t base_seconds) {
    const pcap_handle p = open_capture(path);
    std::vector<pcap_record> out;
    for (;;) {
        pcap_pkthdr* h = nullptr;
        const u_char* data = nullptr;
        const int rc = pcap_next_ex(p.get(), &h, &data);
        if (rc == PCAP_ERROR_BREAK) break;   // end of file
        // A record cut short at the end of the file is an error, e.g. "truncated dump file;
        // tried to read 64 captured bytes, only got 10".
        if (rc != 1) fail(path, pcap_geterr(p.get()));
        pcap_record r;
        r.timestamp = to_ps(h->ts, base_seconds, path);
        r.original_length = h->len;
        r.bytes.assign(data, data + h->caplen);
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace tte::traces
