#include "traces/pcap_reader.h"

#include <pcap/pcap.h>

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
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

// An open capture; `classic` when it is a standard pcap file (16-byte record headers), whose
// records the reader can check against the file position.
struct capture {
    pcap_handle handle;
    bool classic = false;
};

bool is_classic_magic(const unsigned char* m) {
    std::uint32_t le = 0, be = 0;
    for (int i = 0; i < 4; ++i) {
        le |= std::uint32_t(m[i]) << (8 * i);
        be = (be << 8) | m[i];
    }
    for (const std::uint32_t v : {le, be})
        if (v == 0xa1b2c3d4u || v == 0xa1b23c4du) return true;   // µs, ns
    return false;
}

// Takes ownership of `f`. `size` is the file's size if known (regular file, memory).
capture open_capture(std::FILE* f, const std::string& path, std::optional<std::uint64_t> size,
                     const pcap_limits& limits) {
    if (size && *size > limits.max_file_bytes) {
        std::fclose(f);
        fail(path, "the file has " + std::to_string(*size) + " bytes, more than the limit of " +
                       std::to_string(limits.max_file_bytes) + " bytes for a capture read into memory");
    }
    unsigned char magic[4] = {};
    const bool classic = std::fread(magic, 1, 4, f) == 4 && is_classic_magic(magic);
    std::rewind(f);
    char errbuf[PCAP_ERRBUF_SIZE] = {};
    // NANO: libpcap scales µs files up, so every file yields nanoseconds.
    pcap_handle p(pcap_fopen_offline_with_tstamp_precision(f, PCAP_TSTAMP_PRECISION_NANO, errbuf));
    if (!p) {
        std::fclose(f);   // on failure libpcap leaves the stream to the caller
        fail(path, errbuf);
    }
    const int link = pcap_datalink(p.get());
    if (link != DLT_EN10MB) {
        const char* name = pcap_datalink_val_to_name(link);
        fail(path, "link type " + std::to_string(link) + " (" + (name ? name : "unknown") +
                       ") is not Ethernet (DLT_EN10MB)");
    }
    return capture{std::move(p), classic};
}

capture open_file(const std::string& path, const pcap_limits& limits) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) fail(path, std::strerror(errno));
    struct stat st {};
    std::optional<std::uint64_t> size;
    if (fstat(fileno(f), &st) == 0 && S_ISREG(st.st_mode)) size = static_cast<std::uint64_t>(st.st_size);
    return open_capture(f, path, size, limits);
}

capture open_memory(const std::uint8_t* data, std::size_t n, const std::string& name, const pcap_limits& limits) {
    // fmemopen cannot open an empty buffer; libpcap's own words for an empty file.
    if (n == 0) fail(name, "truncated dump file; tried to read 4 file header bytes, only got 0");
    std::FILE* f = fmemopen(const_cast<std::uint8_t*>(data), n, "rb");   // read-only: never written
    if (!f) fail(name, std::strerror(errno));
    return open_capture(f, name, n, limits);
}

// Whole seconds such that a timestamp, and also the difference of two (a delay), fits in a
// ps_t with room for the sub-second part (~53 days).
constexpr std::int64_t max_offset_seconds = std::numeric_limits<ps_t>::max() / ps_per_s / 2 - 1;

ps_t to_ps(const timeval& ts, std::int64_t base_seconds, const std::string& path) {
    const std::int64_t sec = static_cast<std::int64_t>(ts.tv_sec) - base_seconds;
    if (sec > max_offset_seconds || sec < -max_offset_seconds)
        fail(path, "timestamp " + std::to_string(ts.tv_sec) + " s is more than 53 days from the time base " +
                       std::to_string(base_seconds) + " s (picoseconds of a delay would overflow)");
    // With nanosecond precision tv_usec holds nanoseconds.
    return sec * ps_per_s + static_cast<ps_t>(ts.tv_usec) * ps_per_ns;
}

std::vector<pcap_record> read_records(const capture& c, const std::string& path, std::int64_t base_seconds,
                                      const pcap_limits& limits) {
    pcap_t* p = c.handle.get();
    std::FILE* f = pcap_file(p);
    std::vector<pcap_record> out;
    for (;;) {
        const long before = c.classic ? std::ftell(f) : -1;
        pcap_pkthdr* h = nullptr;
        const u_char* data = nullptr;
        const int rc = pcap_next_ex(p, &h, &data);
        if (rc == PCAP_ERROR_BREAK) break;   // end of file
        const std::string record = "record " + std::to_string(out.size() + 1) + ": ";
        // A record cut short at the end of the file is an error, e.g. "truncated dump file;
        // tried to read 64 captured bytes, only got 10".
        if (rc != 1) fail(path, record + pcap_geterr(p));
        if (out.size() == limits.max_records)
            fail(path, "more than " + std::to_string(limits.max_records) + " records, the limit for a capture read into memory");
        if (h->caplen > h->len)
            fail(path, record + "it holds " + std::to_string(h->caplen) + " captured bytes of a frame of only " +
                           std::to_string(h->len) + " bytes");
        // libpcap cuts a record longer than the header's snap length to it without a word;
        // the bytes it skipped show in the file position (16-byte header + captured bytes).
        const long after = before >= 0 ? std::ftell(f) : -1;
        if (after >= 0 && static_cast<unsigned long>(after - before) != 16 + static_cast<unsigned long>(h->caplen))
            fail(path, record + "it claims " + std::to_string(after - before - 16) +
                           " captured bytes, more than the snap length of the file (" +
                           std::to_string(pcap_snapshot(p)) + " B)");
        pcap_record r;
        r.timestamp = to_ps(h->ts, base_seconds, path);
        r.original_length = h->len;
        r.bytes.assign(data, data + h->caplen);
        out.push_back(std::move(r));
    }
    return out;
}

} // namespace

std::optional<std::int64_t> first_record_second(const std::string& path) {
    const capture c = open_file(path, pcap_limits{});
    pcap_pkthdr* h = nullptr;
    const u_char* data = nullptr;
    const int rc = pcap_next_ex(c.handle.get(), &h, &data);
    if (rc == PCAP_ERROR_BREAK) return std::nullopt;
    if (rc != 1) fail(path, "record 1: " + std::string(pcap_geterr(c.handle.get())));
    return static_cast<std::int64_t>(h->ts.tv_sec);
}

std::vector<pcap_record> read_pcap(const std::string& path, std::int64_t base_seconds, const pcap_limits& limits) {
    return read_records(open_file(path, limits), path, base_seconds, limits);
}

std::vector<pcap_record> read_pcap_bytes(const std::uint8_t* data, std::size_t size, const std::string& name,
                                         std::int64_t base_seconds, const pcap_limits& limits) {
    return read_records(open_memory(data, size, name, limits), name, base_seconds, limits);
}

} // namespace tte::traces
