// read_pcap: good files in several flavours, and clear errors for bad ones.
#include <gtest/gtest.h>
#include <pcap/pcap.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "traces/pcap_reader.h"

namespace tte {
namespace {

using traces::read_pcap;

std::vector<std::uint8_t> packet(std::size_t n, std::uint8_t seed) {
    std::vector<std::uint8_t> b(n);
    for (std::size_t i = 0; i < n; ++i) b[i] = std::uint8_t(seed + i);
    return b;
}

// Writes a capture with libpcap itself, so the reader is tested against an independent writer.
void write_capture(const std::string& path, int linktype, int precision,
                   const std::vector<std::pair<timeval, std::vector<std::uint8_t>>>& records) {
    pcap_t* p = pcap_open_dead_with_tstamp_precision(linktype, 65535, static_cast<u_int>(precision));
    ASSERT_NE(p, nullptr);
    pcap_dumper_t* d = pcap_dump_open(p, path.c_str());
    ASSERT_NE(d, nullptr) << pcap_geterr(p);
    for (const auto& [ts, bytes] : records) {
        pcap_pkthdr h{};
        h.ts = ts;
        h.caplen = h.len = static_cast<bpf_u_int32>(bytes.size());
        pcap_dump(reinterpret_cast<u_char*>(d), &h, bytes.data());
    }
    pcap_dump_close(d);
    pcap_close(p);
}

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// The message of the runtime_error that read_pcap(path) throws ("" if it does not throw).
std::string error_of(const std::string& path) {
    try {
        read_pcap(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(read_pcap, nanosecond_file) {
    const std::string path = test::scratch_dir("pcap_reader_ns") + "/a.pcap";
    write_capture(path, DLT_EN10MB, PCAP_TSTAMP_PRECISION_NANO,
                  {{{1, 999999999}, packet(64, 1)}, {{5, 7}, packet(1518, 2)}});
    const auto r = read_pcap(path);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].timestamp, 1'999'999'999'000);
    EXPECT_EQ(r[0].bytes, packet(64, 1));
    EXPECT_EQ(r[0].original_length, 64u);
    EXPECT_EQ(r[1].timestamp, 5'000'000'007'000);
    EXPECT_EQ(r[1].bytes, packet(1518, 2));
}

TEST(read_pcap, microsecond_file_is_scaled_to_picoseconds) {
    const std::string path = test::scratch_dir("pcap_reader_us") + "/a.pcap";
    write_capture(path, DLT_EN10MB, PCAP_TSTAMP_PRECISION_MICRO, {{{2, 123456}, packet(80, 3)}});
    const auto r = read_pcap(path);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].timestamp, 2'123'456'000'000);
}

TEST(read_pcap, empty_capture_has_no_records) {
    const std::string path = test::scratch_dir("pcap_reader_empty") + "/a.pcap";
    write_capture(path, DLT_EN10MB, PCAP_TSTAMP_PRECISION_NANO, {});
    EXPECT_TRUE(read_pcap(path).empty());
}

TEST(read_pcap, pcapng_file) {
    if (test::run_command("command -v editcap >/dev/null") != 0) GTEST_SKIP() << "editcap not installed";
    const std::string dir = test::scratch_dir("pcap_reader_pcapng");
    write_capture(dir + "/a.pcap", DLT_EN10MB, PCAP_TSTAMP_PRECISION_NANO,
                  {{{1, 1}, packet(64, 1)}, {{1, 2}, packet(100, 2)}});
    std::string out;
    ASSERT_EQ(test::run_command("editcap -F pcapng '" + dir + "/a.pcap' '" + dir + "/a.pcapng'", &out), 0) << out;
    const auto r = read_pcap(dir + "/a.pcapng");
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].timestamp, 1'000'000'001'000);
    EXPECT_EQ(r[1].timestamp, 1'000'000'002'000);
    EXPECT_EQ(r[1].bytes, packet(100, 2));
}

TEST(read_pcap, missing_file) {
    const std::string path = test::scratch_dir("pcap_reader_missing") + "/none.pcap";
    const std::string e = error_of(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("No such file or directory"), std::string::npos) << e;
}

TEST(read_pcap, garbage_file) {
    const std::string path = test::scratch_dir("pcap_reader_garbage") + "/garbage.pcap";
    write_bytes(path, "this is not a capture file, just some text that is long enough\n");
    const std::string e = error_of(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("format"), std::string::npos) << e;   // libpcap: "unknown file format"
}

TEST(read_pcap, file_shorter_than_its_header) {
    const std::string dir = test::scratch_dir("pcap_reader_short_header");
    write_capture(dir + "/full.pcap", DLT_EN10MB, PCAP_TSTAMP_PRECISION_NANO, {});
    std::ifstream in(dir + "/full.pcap", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_EQ(bytes.size(), 24u);
    write_bytes(dir + "/cut.pcap", bytes.substr(0, 10));
    const std::string e = error_of(dir + "/cut.pcap");
    EXPECT_NE(e.find(dir + "/cut.pcap"), std::string::npos) << e;
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST(read_pcap, record_cut_short) {
    const std::string dir = test::scratch_dir("pcap_reader_truncated");
    write_capture(dir + "/full.pcap", DLT_EN10MB, PCAP_TSTAMP_PRECISION_NANO,
                  {{{1, 0}, packet(64, 1)}, {{2, 0}, packet(64, 2)}});
    const auto size = std::filesystem::file_size(dir + "/full.pcap");
    ASSERT_EQ(size, 24u + 2 * (16 + 64));
    for (const std::uintmax_t cut : {size - 10, size - 64 - 8}) {   // in the data, in the record header
        std::filesystem::copy_file(dir + "/full.pcap", dir + "/cut.pcap",
                                   std::filesystem::copy_options::overwrite_existing);
        std::filesystem::resize_file(dir + "/cut.pcap", cut);
        const std::string e = error_of(dir + "/cut.pcap");
        EXPECT_NE(e.find(dir + "/cut.pcap"), std::string::npos) << e;
        EXPECT_NE(e.find("truncated"), std::string::npos) << e;
    }
}

TEST(read_pcap, non_ethernet_link_type) {
    const std::string path = test::scratch_dir("pcap_reader_raw") + "/raw_ip.pcap";
    write_capture(path, DLT_RAW, PCAP_TSTAMP_PRECISION_NANO, {{{1, 0}, packet(40, 0x45)}});
    const std::string e = error_of(path);
    EXPECT_NE(e.find(path), std::string::npos) << e;
    EXPECT_NE(e.find("not Ethernet"), std::string::npos) << e;
}

} // namespace
} // namespace tte
