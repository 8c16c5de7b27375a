#pragma once
// A classic nanosecond pcap file written byte by byte (little endian), so that every field can
// be made inconsistent: for the hostile-capture tests (traces and `ttesim delays`).
#include <cstddef>
#include <cstdint>
#include <string>

namespace tte::test {

struct capture_bytes {
    std::string bytes;
    void u32(std::uint32_t v) {
        for (int i = 0; i < 4; ++i) bytes += static_cast<char>((v >> (8 * i)) & 0xff);
    }
    void u16(std::uint16_t v) {
        for (int i = 0; i < 2; ++i) bytes += static_cast<char>((v >> (8 * i)) & 0xff);
    }
    explicit capture_bytes(std::uint32_t snaplen) {
        u32(0xa1b23c4d);   // nanosecond magic
        u16(2);
        u16(4);
        u32(0);            // thiszone
        u32(0);            // sigfigs
        u32(snaplen);
        u32(1);            // DLT_EN10MB
    }
    // A record header claiming caplen/len, followed by `data` bytes (maybe fewer than caplen).
    capture_bytes& record(std::uint32_t caplen, std::uint32_t len, std::size_t data, std::uint32_t seconds = 1) {
        u32(seconds);
        u32(0);            // nanoseconds
        u32(caplen);
        u32(len);
        bytes += std::string(data, '\x5a');
        return *this;
    }
    capture_bytes& frame(std::uint32_t n) { return record(n, n, n); }
};

} // namespace tte::test
