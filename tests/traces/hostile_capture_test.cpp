// Hostile capture files for `ttesim delays`: a huge snap length, records longer than the snap
// length or than their frame, truncated records, 10^9 claimed records. Each is rejected with
// a std::runtime_error naming the file (and the record), in memory and time bounded by
// construction: by libpcap's largest record (262144 B) and by pcap_limits (pcap_reader.h),
// the file size checked before the first record is read.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "tests/traces/capture_bytes.h"
#include "traces/delay_extractor.h"
#include "traces/pcap_reader.h"

namespace tte::traces {
namespace {

using test::capture_bytes;


std::string write(const std::string& name, const std::string& bytes) {
    const std::string path = test::scratch_dir("hostile_capture_" + name) + "/" + name + ".pcap";
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
}

// The message of read_pcap's runtime_error, "" if it reads the file.
std::string error_of(const std::string& path, const pcap_limits& limits = {}) {
    try {
        read_pcap(path, 0, limits);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

std::string memory_error_of(const std::string& bytes, const pcap_limits& limits = {}) {
    try {
        read_pcap_bytes(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), "mem.pcap", 0, limits);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

TEST(HostileCapture, HugeSnapLengthInTheHeaderDoesNotMeanHugeBuffers) {
    // libpcap treats a header snap length beyond 262144 B as 262144: the frame reads whole.
    const auto path = write("huge_snaplen", capture_bytes(0xffffffff).frame(64).bytes);
    const auto r = read_pcap(path);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].bytes.size(), 64u);
    EXPECT_EQ(r[0].original_length, 64u);
}

TEST(HostileCapture, ARecordClaimingFourGigabytesIsRejectedBeforeItIsRead) {
    const auto path = write("huge_record", capture_bytes(0xffffffff).record(0xffffffff, 0xffffffff, 64).bytes);
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind("cannot read capture " + path + ": record 1: ", 0), 0u) << e;
    EXPECT_NE(e.find("4294967295"), std::string::npos) << e;   // libpcap names the claimed length
}

TEST(HostileCapture, ARecordLongerThanTheSnapLengthIsAnError) {
    // Header snap length 32 B, a record of 64 captured bytes: libpcap would cut it to 32.
    const auto path = write("over_snaplen", capture_bytes(32).frame(64).bytes);
    EXPECT_EQ(error_of(path), "cannot read capture " + path +
                                  ": record 1: it claims 64 captured bytes, more than the snap length of the file (32 B)");
    // At the snap length it is fine (a snapped frame of 64 bytes on the wire).
    EXPECT_EQ(error_of(write("at_snaplen", capture_bytes(32).record(32, 64, 32).bytes)), "");
}

TEST(HostileCapture, MoreCapturedBytesThanTheFrameHadIsAnError) {
    const auto path = write("over_length", capture_bytes(65535).frame(64).record(64, 10, 64).bytes);
    EXPECT_EQ(error_of(path),
              "cannot read capture " + path + ": record 2: it holds 64 captured bytes of a frame of only 10 bytes");
}

TEST(HostileCapture, TruncatedRecordsNameTheRecord) {
    // Record 2 claims 1518 bytes, the file ends after 100 of them.
    const auto path = write("truncated", capture_bytes(65535).frame(64).record(1518, 1518, 100).bytes);
    const std::string e = error_of(path);
    EXPECT_EQ(e.rfind("cannot read capture " + path + ": record 2: truncated", 0), 0u) << e;
}

// 10^9 records of 16 header bytes claimed by a sparse file of 16 GB (no disk space): rejected
// by its size before a record is read, so neither memory nor time grows with the claim.
TEST(HostileCapture, ABillionClaimedRecordsAreRejectedByTheFileSize) {
    const auto path = write("billion", capture_bytes(65535).bytes);
    std::filesystem::resize_file(path, 24 + std::uintmax_t{16} * 1'000'000'000);
    const std::string e = error_of(path);
    std::filesystem::remove(path);
    EXPECT_EQ(e, "cannot read capture " + path +
                     ": the file has 16000000024 bytes, more than the limit of 1073741824 bytes for a capture read into memory");
}

TEST(HostileCapture, TheRecordLimitCountsRecords) {
    capture_bytes c(65535);
    for (int i = 0; i < 4; ++i) c.frame(64);
    const auto path = write("four_records", c.bytes);
    pcap_limits three;
    three.max_records = 3;
    EXPECT_EQ(error_of(path, three),
              "cannot read capture " + path + ": more than 3 records, the limit for a capture read into memory");
    pcap_limits four;
    four.max_records = 4;
    EXPECT_EQ(error_of(path, four), "");
}

// A delay is the difference of two timestamps: both within 53 days of the time base
// (INT64_MAX ps / 2 = 4611686.018 s, whole seconds below it: 4611685), so it never overflows.
TEST(HostileCapture, TimestampsAreWithinHalfThePicosecondRange) {
    const auto path = write("far_apart", capture_bytes(65535).record(64, 64, 64, 0).record(64, 64, 64, 4611685).bytes);
    const auto both = extract_delays(read_pcap(path));
    ASSERT_EQ(both.flows.size(), 1u);   // the same bytes twice: one foreign frame seen twice
    EXPECT_EQ(both.flows[0].count, 1u);
    EXPECT_EQ(both.flows[0].min, 4'611'685'000'000'000'000);
    const auto over = write("too_far", capture_bytes(65535).record(64, 64, 64, 0).record(64, 64, 64, 4611686).bytes);
    EXPECT_EQ(error_of(over), "cannot read capture " + over +
                                  ": timestamp 4611686 s is more than 53 days from the time base 0 s (picoseconds of a "
                                  "delay would overflow)");
}

TEST(HostileCapture, CapturesInMemoryHaveTheSameChecks) {
    pcap_limits small;
    small.max_file_bytes = 100;
    const std::string two = capture_bytes(65535).frame(64).frame(64).bytes;   // 24 + 2 x 80 B
    EXPECT_EQ(memory_error_of(two, small),
              "cannot read capture mem.pcap: the file has 184 bytes, more than the limit of 100 bytes for a capture read into memory");
    EXPECT_EQ(memory_error_of(capture_bytes(32).frame(64).bytes),
              "cannot read capture mem.pcap: record 1: it claims 64 captured bytes, more than the snap length of the file (32 B)");
    EXPECT_EQ(memory_error_of(""), "cannot read capture mem.pcap: truncated dump file; tried to read 4 file header bytes, only got 0");
    EXPECT_EQ(memory_error_of(two), "");
}

} // namespace
} // namespace tte::traces
