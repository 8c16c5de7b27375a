// Wall-clock captures and send stamps: read_pcap against a time base (64-bit ps cannot hold
// ps since 1970), two-capture delays on tcpdump-like timestamps, and delays from the
// `created` stamp in the ttesim header taken modulo 2^64.
#include <gtest/gtest.h>
#include <pcap/pcap.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "traces/delay_extractor.h"
#include "traces/pcap_reader.h"
#include "ttethernet/core/frame_codec.h"

namespace tte {
namespace {

using traces::extract_delays_from_files;
using traces::extract_send_delays;
using traces::extract_send_delays_from_file;
using traces::read_pcap;

constexpr std::int64_t wall_s = 1'790'000'000;   // a 2026 wall-clock second

struct record {
    std::int64_t sec;
    std::int64_t nsec;
    std::vector<std::uint8_t> bytes;
};

// A TT frame as a sender writes it: encode_frame without the FCS (a NIC appends it).
std::vector<std::uint8_t> tt_bytes(std::uint16_t vl, std::uint32_t seq, std::uint64_t created, std::uint16_t size) {
    frame f;
    f.cls = traffic_class::tt;
    f.vl = vl;
    f.seq = seq;
    f.size = size;
    f.created = static_cast<ps_t>(created);
    f.dst = mac_address::critical(0x03040506, vl);
    f.src = mac_address::from_u64(0x0a0000000001ULL);
    f.ethertype = static_cast<std::uint16_t>(size - 18);
    std::vector<std::uint8_t> b(max_frame_bytes);
    b.resize(encode_frame(f, b.data()) - fcs_bytes);
    return b;
}

// Written by libpcap itself in nanosecond precision, as dumpcap would.
void write_capture(const std::string& path, const std::vector<record>& records) {
    pcap_t* p = pcap_open_dead_with_tstamp_precision(DLT_EN10MB, 65535, PCAP_TSTAMP_PRECISION_NANO);
    ASSERT_NE(p, nullptr);
    pcap_dumper_t* d = pcap_dump_open(p, path.c_str());
    ASSERT_NE(d, nullptr) << pcap_geterr(p);
    for (const auto& r : records) {
        pcap_pkthdr h{};
        h.ts.tv_sec = static_cast<time_t>(r.sec);
        h.ts.tv_usec = static_cast<suseconds_t>(r.nsec);
        h.caplen = h.len = static_cast<bpf_u_int32>(r.bytes.size());
        pcap_dump(reinterpret_cast<u_char*>(d), &h, r.bytes.data());
    }
    pcap_dump_close(d);
    pcap_close(p);
}

// Picoseconds since 1970 modulo 2^64, as the measured suite's senders stamp them.
std::uint64_t wall_ps(std::int64_t sec, std::int64_t nsec) {
    return static_cast<std::uint64_t>(sec) * 1'000'000'000'000ULL + static_cast<std::uint64_t>(nsec) * 1000ULL;
}

TEST(WallClockCaptures, ReadAgainstATimeBase) {
    const std::string path = test::scratch_dir("wall_read") + "/w.pcap";
    write_capture(path, {{wall_s, 5, tt_bytes(1, 0, 0, 64)}, {wall_s + 2, 999'999'999, tt_bytes(1, 1, 0, 64)}});
    // 1.79e9 s in ps overflows 64 bits: without a base the reader refuses, naming the file.
    try {
        read_pcap(path);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("53 days"), std::string::npos) << e.what();
    }
    ASSERT_EQ(traces::first_record_second(path), wall_s);
    const auto r = read_pcap(path, wall_s);
    ASSERT_EQ(r.size(), 2u);
    EXPECT_EQ(r[0].timestamp, 5'000);
    EXPECT_EQ(r[1].timestamp, 2'999'999'999'000);
    const std::string empty = test::scratch_dir("wall_empty") + "/e.pcap";
    write_capture(empty, {});
    EXPECT_FALSE(traces::first_record_second(empty).has_value());
}

TEST(WallClockCaptures, TwoCapturesOnTheWallClock) {
    const std::string dir = test::scratch_dir("wall_two");
    // Frame 0 seen at A at s+0.9999999 and at B 1.5 us later (across a second boundary);
    // frame 1: 20 us later at B.
    write_capture(dir + "/a.pcap", {{wall_s, 999'999'900, tt_bytes(7, 0, 0, 64)}, {wall_s + 1, 500, tt_bytes(7, 1, 0, 64)}});
    write_capture(dir + "/b.pcap", {{wall_s + 1, 1'400, tt_bytes(7, 0, 0, 64)}, {wall_s + 1, 20'500, tt_bytes(7, 1, 0, 64)}});
    const auto rep = extract_delays_from_files(dir + "/a.pcap", dir + "/b.pcap");
    const auto* f = rep.find(traffic_class::tt, 7);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->count, 2u);
    EXPECT_EQ(f->min, 1'500'000);
    EXPECT_EQ(f->max, 20'000'000);
}

TEST(SendStamps, DelayFromTheCreatedStampModulo2To64) {
    // created = wall ps mod 2^64; captured 31.25 us (ns capture: 31 250 ns) later.
    const std::int64_t s = wall_s, ns0 = 123'456'789;
    const std::vector<record> recs = {
        {s, ns0 + 31'250, tt_bytes(124, 0, wall_ps(s, ns0), 124)},
        {s, ns0 + 1'000'000 + 90'000, tt_bytes(124, 1, wall_ps(s, ns0 + 1'000'000), 124)},
        {s, ns0 + 2'000'000 + 12'000, tt_bytes(64, 0, wall_ps(s, ns0 + 2'000'000), 64)},
    };
    const std::string path = test::scratch_dir("send_stamp") + "/rx.pcap";
    write_capture(path, recs);
    const auto rep = extract_send_delays_from_file(path);
    EXPECT_EQ(rep.records_b, 3u);
    EXPECT_EQ(rep.skipped, 0u);
    const auto* a = rep.find(traffic_class::tt, 124);
    const auto* b = rep.find(traffic_class::tt, 64);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_EQ(a->count, 2u);
    EXPECT_EQ(a->min, 31'250'000);
    EXPECT_EQ(a->max, 90'000'000);
    EXPECT_EQ(b->count, 1u);
    EXPECT_EQ(b->min, 12'000'000);
}

TEST(SendStamps, ExactAcrossTheWrapOf2To64) {
    // Pick a base whose ps value modulo 2^64 is just below 2^64: the stamp is near 2^64 - 1,
    // the capture instant has wrapped past 0. 2^64 ps = 18 446 744.073709551616 s.
    const std::int64_t base = 18'446'744;   // seconds: base x 1e12 < 2^64 < (base + 1) x 1e12
    const std::uint64_t created = wall_ps(base, 73'709'000);   // 551 616 ps before the wrap
    ASSERT_GT(created, wall_ps(base, 73'000'000));
    std::vector<traces::pcap_record> b(1);
    b[0].timestamp = 73'710'000'000;   // base + 73.71 ms: past 2^64 ps (wraps)
    b[0].bytes = tt_bytes(10, 0, created, 64);
    b[0].original_length = static_cast<std::uint32_t>(b[0].bytes.size());
    ASSERT_LT(wall_ps(base, 73'710'000), created);   // the capture's ps value has wrapped
    const auto rep = extract_send_delays(b, base);
    const auto* f = rep.find(traffic_class::tt, 10);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->min, 1'000'000);   // 73.710 ms - 73.709 ms
}

TEST(SendStamps, ForeignFramesAreSkipped) {
    std::vector<traces::pcap_record> b(1);
    b[0].bytes.assign(60, 0xab);
    b[0].original_length = 60;
    const auto rep = extract_send_delays(b, 0);
    EXPECT_TRUE(rep.flows.empty());
    EXPECT_EQ(rep.skipped, 1u);
}

} // namespace
} // namespace tte

namespace tte {
namespace {

TEST(DelayFlow, QuantileIsTheNearestRank) {
    traces::delay_flow f;
    EXPECT_EQ(f.quantile(0.99), 0);
    // 1..100 in scrambled order: the 99th percentile by nearest rank is the 99th value.
    for (int i = 0; i < 100; ++i) f.samples.push_back((i * 37) % 100 + 1);
    EXPECT_EQ(f.quantile(0.99), 99);
    EXPECT_EQ(f.quantile(0.5), 50);
    EXPECT_EQ(f.quantile(1.0), 100);
    EXPECT_EQ(f.quantile(0.0), 1);
    EXPECT_EQ(f.quantile(0.001), 1);   // ceil(0.1) = rank 1
}

} // namespace
} // namespace tte
