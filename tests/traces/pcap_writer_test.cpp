// pcap_capture driven by hand through the observer hooks, read back with read_pcap and tshark.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "tests/traces/trace_test_frames.h"
#include "traces/pcap_reader.h"
#include "traces/pcap_writer.h"

namespace tte {
namespace {

using test::node1;
using test::node2;
using test::sw0;
using test::test_rate;
using traces::pcap_capture;
using traces::read_pcap;

const network_names names = test::test_network();
// The longest frame on the slowest link: what a caller passes as the horizon.
const ps_t horizon = frame_wire_time(max_frame_bytes, test_rate);

std::vector<std::uint8_t> bytes_of(const frame& f) {
    std::vector<std::uint8_t> b(max_frame_bytes);
    b.resize(encode_frame(f, b.data()));
    return b;
}

ps_t wire(const frame& f) { return frame_wire_time(f.size, test_rate); }
ps_t truncated_to_ns(ps_t t) { return t / 1000 * 1000; }

std::string scratch_file(const std::string& test, const std::string& file) {
    return test::scratch_dir("pcap_writer_" + test) + "/" + file;
}

// What the file must contain: (timestamp in ps, already truncated to ns; bytes).
struct expected_record {
    ps_t timestamp;
    std::vector<std::uint8_t> bytes;
};

void expect_file(const std::string& path, const std::vector<expected_record>& expected) {
    const auto got = read_pcap(path);
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].timestamp, expected[i].timestamp) << "record " << i;
        EXPECT_EQ(got[i].bytes, expected[i].bytes) << "record " << i;
        EXPECT_EQ(got[i].original_length, expected[i].bytes.size()) << "record " << i;
    }
}

TEST(pcap_capture, receives_reported_late_come_out_sorted_by_first_bit) {
    frame_pool pool;
    const std::string path = scratch_file("sorted", "sw0.pcap");
    auto big = test::critical_frame(pool, traffic_class::rc, 0x200, 1518, 1);
    auto small = test::critical_frame(pool, traffic_class::tt, 0x100, 64, 2);
    auto be = test::be_frame(pool, 3, 700, 3);
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        // Hooks in simulation-time order, as a kernel would call them:
        //  10 us      big starts arriving at sw0.0 (reported at its last bit, 10 us + 123.36 us)
        //  20.5 us    small leaves sw0.1
        //  30.000123  be leaves sw0.1 (sub-ns part is truncated in the file)
        //  133.36 us  big's receive report
        //  140 us     small arrives at sw0.0
        const ps_t big_first = 10 * ps_per_us;
        const ps_t small_tx = 20'500'000;
        const ps_t be_tx = 30'000'123;
        const ps_t small_rx = 140 * ps_per_us;
        cap.on_transmit({sw0, 1}, *small, small_tx, small_tx + wire(*small));
        cap.on_transmit({sw0, 1}, *be, be_tx, be_tx + wire(*be));
        cap.on_receive({sw0, 0}, *big, big_first, big_first + wire(*big));
        cap.on_receive({sw0, 0}, *small, small_rx - wire(*small), small_rx);
        cap.close();
        EXPECT_EQ(cap.records_written(), 4u);
        expect_file(path, {{big_first, bytes_of(*big)},
                           {small_tx, bytes_of(*small)},
                           {truncated_to_ns(be_tx), bytes_of(*be)},
                           {small_rx - wire(*small), bytes_of(*small)}});
    }
}

TEST(pcap_capture, equal_timestamps_keep_report_order) {
    frame_pool pool;
    const std::string path = scratch_file("ties", "sw0.pcap");
    auto a = test::critical_frame(pool, traffic_class::tt, 1, 64);
    auto b = test::critical_frame(pool, traffic_class::tt, 2, 64);
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    cap.on_transmit({sw0, 1}, *a, 5000, 5000 + wire(*a));
    cap.on_transmit({sw0, 0}, *b, 5000, 5000 + wire(*b));
    cap.close();
    expect_file(path, {{5000, bytes_of(*a)}, {5000, bytes_of(*b)}});
}

// A late reception with the timestamp of a record already pending goes after it (report
// order breaks ties), before the later ones.
TEST(pcap_capture, a_late_record_lands_after_its_equals_and_before_later_ones) {
    frame_pool pool;
    const std::string path = scratch_file("late_tie", "sw0.pcap");
    auto a = test::critical_frame(pool, traffic_class::tt, 1, 64);
    auto b = test::critical_frame(pool, traffic_class::tt, 2, 64);
    auto c = test::critical_frame(pool, traffic_class::rc, 3, 200);
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    const ps_t t0 = 100 * ps_per_us;
    cap.on_transmit({sw0, 1}, *a, t0, t0 + wire(*a));
    cap.on_transmit({sw0, 1}, *b, t0 + wire(*c), t0 + wire(*c) + wire(*b));
    cap.on_receive({sw0, 0}, *c, t0, t0 + wire(*c));   // first bit at t0, like a
    cap.close();
    expect_file(path, {{t0, bytes_of(*a)}, {t0, bytes_of(*c)}, {t0 + wire(*c), bytes_of(*b)}});
}

// Many records pending at once (a busy device, frames every 1-3 us, receptions reported up to
// one 1518 B wire time late): the file holds every record in (first bit, report) order — a
// stable sort of the reports — through the buffer's compaction of its written prefix.
TEST(pcap_capture, a_long_busy_stream_comes_out_as_a_stable_sort_of_the_reports) {
    frame_pool pool;
    const std::string path = scratch_file("busy", "sw0.pcap");
    std::uint64_t rng = 12345;
    const auto next = [&](std::uint64_t n) {
        rng = rng * 6364136223846793005ULL + 1442695040888963407ULL;
        return (rng >> 33) % n;
    };
    std::vector<frame_ref> frames;
    std::vector<std::pair<ps_t, std::size_t>> reports;   // (first bit, frame index), report order
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        ps_t now = 200 * ps_per_us;
        std::size_t most_pending = 0;
        for (std::uint32_t i = 0; i < 5000; ++i) {
            now += static_cast<ps_t>(1 + next(3)) * ps_per_us;
            const auto size = static_cast<std::uint16_t>(64 + next(1455));
            frames.push_back(test::critical_frame(pool, traffic_class::rc, 0x200, size, i));
            const frame& f = *frames.back();
            if (next(2) == 0) {
                cap.on_transmit({sw0, 1}, f, now, now + wire(f));
                reports.emplace_back(now, i);
            } else {
                cap.on_receive({sw0, 0}, f, now - wire(f), now);
                reports.emplace_back(now - wire(f), i);
            }
            most_pending = std::max(most_pending, cap.records_pending());
        }
        EXPECT_GT(most_pending, 40u);   // the buffer really held many records
        cap.close();
        EXPECT_EQ(cap.records_written(), 5000u);
    }
    std::stable_sort(reports.begin(), reports.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<expected_record> expected;
    for (const auto& [t, i] : reports) expected.push_back({truncated_to_ns(t), bytes_of(*frames[i])});
    expect_file(path, expected);
}

// Whole frames: the FCS of a frame object is remembered between records (and captures) and
// reused only for identical bytes. Every record must equal an independent encode_frame of the
// frame as it was when recorded: the same frame in two captures, the frame after a change
// (payload and sequence, as a pooled frame reused), two frame objects, the sizes around the
// 64-byte minimum where the plain path is kept.
TEST(pcap_capture, whole_frames_carry_the_fcs_of_their_bytes_at_every_record) {
    frame_pool pool;
    const std::string path_a = scratch_file("fcs", "sw0.pcap");
    const std::string path_b = scratch_file("fcs", "node2.pcap");
    pcap_capture a(path_a, names, sw0, std::nullopt, horizon);
    pcap_capture b(path_b, names, node2, std::nullopt, horizon);
    auto f = test::be_frame(pool, 1, 1518, 7);
    auto g = test::be_frame(pool, 2, 1518, 7);
    std::vector<expected_record> in_a, in_b;
    ps_t t = 1000;
    const auto record = [&](pcap_capture& cap, std::vector<expected_record>& expected, std::uint16_t dev,
                            const frame& fr) {
        cap.on_transmit({dev, 0}, fr, t, t + wire(fr));
        expected.push_back({truncated_to_ns(t), bytes_of(fr)});
        t += wire(fr) + 1000;
    };
    record(a, in_a, sw0, *f);
    record(b, in_b, node2, *f);            // the same bytes in another capture
    f->data[0] = 0x5a;                     // the same object, other bytes
    f->data_len = 1;
    record(a, in_a, sw0, *f);
    f->seq = 8;
    record(b, in_b, node2, *f);
    record(a, in_a, sw0, *g);
    record(b, in_b, node2, *f);
    for (std::uint16_t size : {64, 65, 66, 67, 68, 69, 100}) {
        auto h = test::critical_frame(pool, traffic_class::rc, 0x20, size, size);
        record(a, in_a, sw0, *h);
        record(b, in_b, node2, *h);
    }
    a.close();
    b.close();
    expect_file(path_a, in_a);
    expect_file(path_b, in_b);
    for (const auto* records : {&in_a, &in_b})
        for (const auto& r : *records) EXPECT_TRUE(decode_frame(r.bytes.data(), r.bytes.size())->fcs_ok);
}

TEST(pcap_capture, selected_port_only_and_other_devices_ignored) {
    frame_pool pool;
    const std::string path = scratch_file("port", "sw0_1.pcap");
    auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 64);
    pcap_capture cap(path, names, sw0, std::uint16_t{1}, horizon);
    cap.on_transmit({node1, 0}, *f, 1000, 1000 + wire(*f));              // other device
    cap.on_receive({sw0, 0}, *f, 2000, 2000 + wire(*f));                 // other port
    cap.on_transmit({sw0, 1}, *f, 10000, 10000 + wire(*f));              // captured
    cap.on_receive({node2, 0}, *f, 11000, 11000 + wire(*f));             // other device
    cap.close();
    expect_file(path, {{10000, bytes_of(*f)}});
}

TEST(pcap_capture, abort_removes_the_preempted_transmission) {
    frame_pool pool;
    const std::string path = scratch_file("abort", "sw0.pcap");
    auto be = test::be_frame(pool, 1, 1518);
    auto tt = test::critical_frame(pool, traffic_class::tt, 0x100, 64);
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    const ps_t be_start = 1 * ps_per_us;
    const ps_t cut = 40 * ps_per_us;
    cap.on_transmit({sw0, 1}, *be, be_start, be_start + wire(*be));
    // An abort for another transmission of the same frame (other port, other start) is no match.
    cap.on_abort({sw0, 0}, *be, be_start, cut);
    cap.on_abort({sw0, 1}, *be, be_start + 1, cut);
    cap.on_abort({sw0, 1}, *be, be_start, cut);
    cap.on_transmit({sw0, 1}, *tt, cut + 960'000, cut + 960'000 + wire(*tt));
    // The preempted frame is sent again later, as a new transmission.
    const ps_t retry = cut + 960'000 + frame_slot_time(64, test_rate);
    cap.on_transmit({sw0, 1}, *be, retry, retry + wire(*be));
    cap.close();
    EXPECT_EQ(cap.transmissions_aborted(), 1u);
    expect_file(path, {{cut + 960'000, bytes_of(*tt)}, {retry, bytes_of(*be)}});
}

// The aborted record is the oldest of several pending ones, one of which (a late reception)
// went in front of a younger transmission: the others keep their bytes and their order.
TEST(pcap_capture, abort_among_pending_records_keeps_the_others_intact) {
    frame_pool pool;
    const std::string path = scratch_file("abort_among", "sw0.pcap");
    auto be = test::be_frame(pool, 1, 1518);
    auto a = test::critical_frame(pool, traffic_class::tt, 0x100, 64, 1);
    auto b = test::critical_frame(pool, traffic_class::rc, 0x200, 300, 2);
    auto c = test::critical_frame(pool, traffic_class::tt, 0x101, 200, 3);
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    const ps_t us = ps_per_us;
    cap.on_transmit({sw0, 1}, *be, 1 * us, 1 * us + wire(*be));
    cap.on_receive({sw0, 0}, *a, 2 * us, 2 * us + wire(*a));
    cap.on_transmit({sw0, 0}, *b, 10 * us, 10 * us + wire(*b));
    cap.on_receive({sw0, 0}, *c, 8 * us, 8 * us + wire(*c));   // after a ends, before b starts
    EXPECT_EQ(cap.records_pending(), 4u);
    cap.on_abort({sw0, 1}, *be, 1 * us, 30 * us);   // within the BE frame's wire time
    EXPECT_EQ(cap.records_pending(), 3u);
    cap.close();
    EXPECT_EQ(cap.transmissions_aborted(), 1u);
    expect_file(path, {{2 * us, bytes_of(*a)}, {8 * us, bytes_of(*c)}, {10 * us, bytes_of(*b)}});
}

TEST(pcap_capture, records_leave_the_buffer_once_older_than_the_horizon) {
    frame_pool pool;
    const std::string path = scratch_file("horizon", "node1.pcap");
    auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 64);
    pcap_capture cap(path, names, node1, std::nullopt, horizon);
    cap.on_transmit({node1, 0}, *f, 1000, 1000 + wire(*f));
    EXPECT_EQ(cap.records_pending(), 1u);
    cap.on_deliver(node2, *f, 1000 + horizon);   // not yet older than now - horizon
    EXPECT_EQ(cap.records_written(), 0u);
    cap.on_drop({sw0, 1}, *f, drop_reason::queue_full, 1001 + horizon);
    EXPECT_EQ(cap.records_written(), 1u);
    EXPECT_EQ(cap.records_pending(), 0u);
}

TEST(pcap_capture, no_allocation_per_frame_once_warm) {
    frame_pool pool;
    const std::string path = scratch_file("warm", "sw0.pcap");
    auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 1518);
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    const ps_t slot = frame_slot_time(1518, test_rate);
    std::size_t warm = 0;
    for (int i = 0; i < 2000; ++i) {
        const ps_t t = i * slot;
        cap.on_receive({sw0, 0}, *f, t, t + wire(*f));
        cap.on_transmit({sw0, 1}, *f, t + wire(*f), t + 2 * wire(*f));
        if (i == 100) warm = cap.buffer_bytes();
    }
    EXPECT_GT(warm, 0u);
    EXPECT_EQ(cap.buffer_bytes(), warm);
    EXPECT_LE(cap.records_pending(), 4u);
    cap.close();
    EXPECT_EQ(read_pcap(path).size(), 4000u);
}

// A horizon far longer than a frame keeps more records pending than the output buffer holds
// (64 KiB): the buffer grows, late receptions still move in front of younger records, and the
// file is complete and sorted.
TEST(pcap_capture, records_pending_beyond_the_buffer_size_are_all_written_in_order) {
    frame_pool pool;
    const std::string path = scratch_file("long_horizon", "sw0.pcap");
    auto big = test::critical_frame(pool, traffic_class::rc, 0x200, 1518, 1);
    auto small = test::critical_frame(pool, traffic_class::tt, 0x100, 64, 2);
    const ps_t long_horizon = 100 * frame_wire_time(max_frame_bytes, test_rate);
    std::vector<expected_record> expected;
    {
        pcap_capture cap(path, names, sw0, std::nullopt, long_horizon);
        const ps_t slot = frame_slot_time(1518, test_rate);
        std::size_t most_pending = 0;
        for (int i = 0; i < 300; ++i) {
            const ps_t t = i * slot;
            // A big transmission on port 1, and a small reception on port 0 that started
            // during it and is reported after it started (out of order by 1 us).
            cap.on_transmit({sw0, 1}, *big, t + ps_per_us, t + ps_per_us + wire(*big));
            cap.on_receive({sw0, 0}, *small, t, t + wire(*small));
            expected.push_back({t, bytes_of(*small)});
            expected.push_back({t + ps_per_us, bytes_of(*big)});
            most_pending = std::max(most_pending, cap.records_pending());
        }
        EXPECT_GT(most_pending * (1518 + 16), 64u * 1024u);   // more than one buffer pending
        cap.close();
        EXPECT_EQ(cap.records_written(), 600u);
    }
    expect_file(path, expected);
}

TEST(pcap_capture, timestamps_beyond_one_second_split_into_seconds_and_nanoseconds) {
    frame_pool pool;
    const std::string path = scratch_file("seconds", "sw0.pcap");
    auto f = test::be_frame(pool, 1, 64);
    const ps_t t = 3 * ps_per_s + 123'456'789'999;   // 3.123456789999 s
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        cap.on_transmit({sw0, 0}, *f, t, t + wire(*f));
    }   // the destructor writes and closes
    expect_file(path, {{3 * ps_per_s + 123'456'789'000, bytes_of(*f)}});
}

TEST(pcap_capture, a_horizon_shorter_than_a_frame_is_reported) {
    frame_pool pool;
    const std::string path = scratch_file("short_horizon", "sw0.pcap");
    auto big = test::be_frame(pool, 1, 1518);
    auto small = test::be_frame(pool, 2, 64);
    pcap_capture cap(path, names, sw0, std::nullopt, frame_wire_time(64, test_rate));
    cap.on_transmit({sw0, 1}, *small, 50 * ps_per_us, 50 * ps_per_us + wire(*small));
    cap.on_deliver(node2, *small, 100 * ps_per_us);   // the small frame's record is written
    // The 1518-byte frame started arriving before the small one left, but is reported after
    // the small one was written.
    EXPECT_THROW(cap.on_receive({sw0, 0}, *big, 40 * ps_per_us, 40 * ps_per_us + wire(*big)), std::logic_error);
}

TEST(pcap_capture, bad_arguments_are_rejected) {
    const std::string dir = test::scratch_dir("pcap_writer_arguments");
    EXPECT_THROW(pcap_capture(dir + "/a.pcap", names, 7, std::nullopt, horizon), std::invalid_argument);
    EXPECT_THROW(pcap_capture(dir + "/b.pcap", names, node1, std::uint16_t{1}, horizon), std::invalid_argument);
    EXPECT_THROW(pcap_capture(dir + "/c.pcap", names, node1, std::nullopt, -1), std::invalid_argument);
}

TEST(pcap_capture, open_error_names_the_file_and_the_reason) {
    const std::string path = test::scratch_dir("pcap_writer_open_error") + "/no/such/dir/x.pcap";
    try {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos) << e.what();
    }
}

TEST(pcap_capture, write_error_names_the_file_and_the_reason) {
    if (!std::ifstream("/dev/full")) GTEST_SKIP() << "no /dev/full";
    // The file header is written (and flushed) by the constructor: a device that takes nothing
    // fails there.
    try {
        pcap_capture cap("/dev/full", names, sw0, std::nullopt, horizon);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    }
}

// Restores the process's file size limit and SIGXFSZ's disposition.
struct file_size_limit {
    explicit file_size_limit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &saved);
        old_handler = std::signal(SIGXFSZ, SIG_IGN);   // a write past the limit fails with EFBIG instead
        rlimit r = saved;
        r.rlim_cur = bytes;
        setrlimit(RLIMIT_FSIZE, &r);
    }
    ~file_size_limit() {
        setrlimit(RLIMIT_FSIZE, &saved);
        std::signal(SIGXFSZ, old_handler);
    }
    rlimit saved{};
    void (*old_handler)(int) = nullptr;
};

TEST(pcap_capture, write_error_during_the_run_names_the_file_and_the_reason_and_closes_it) {
    const std::string path = test::scratch_dir("pcap_writer_write_error") + "/x.pcap";
    frame_pool pool;
    auto f = test::be_frame(pool, 1, 1518);
    std::optional<pcap_capture> cap;
    {
        // Room for the header and a few records, not for the 200 records (about 300 kB): the
        // buffer of records reaches the file in a hook, or at the latest in flush().
        file_size_limit limit(20000);
        cap.emplace(path, names, sw0, std::nullopt, horizon);
        try {
            for (int i = 0; i < 200; ++i) cap->on_transmit({sw0, 0}, *f, i * ps_per_ms, i * ps_per_ms + wire(*f));
            cap->flush();
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos) << e.what();
        }
    }
    EXPECT_FALSE(cap->is_open());
    cap->on_transmit({sw0, 0}, *f, 300 * ps_per_ms, 300 * ps_per_ms + wire(*f));   // ignored after the failure
    cap->close();
}

// --- tshark ------------------------------------------------------------------------------

bool have_tshark() { return test::run_command("command -v tshark >/dev/null") == 0; }

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, sep)) out.push_back(cell);
    if (!line.empty() && line.back() == sep) out.emplace_back();
    return out;
}

// Runs tshark with -T fields; returns one row per packet. run_command mixes stderr into the
// output (tshark warns when run as root), so only lines with the full set of fields whose
// first field (frame.number) is a number count as data.
std::vector<std::vector<std::string>> tshark_fields(const std::string& file, const std::string& options,
                                                    const std::vector<std::string>& fields) {
    std::string cmd = "tshark -r '" + file + "' " + options + " -T fields -E separator=/t -E occurrence=f";
    cmd += " -e frame.number";
    for (const auto& f : fields) cmd += " -e " + f;
    std::string out;
    EXPECT_EQ(test::run_command(cmd, &out), 0) << cmd << "\n" << out;
    std::vector<std::vector<std::string>> rows;
    std::istringstream lines(out);
    for (std::string line; std::getline(lines, line);) {
        auto cells = split(line, '\t');
        if (cells.size() != fields.size() + 1 || cells[0].empty()) continue;
        if (cells[0].find_first_not_of("0123456789") != std::string::npos) continue;
        cells.erase(cells.begin());
        rows.push_back(std::move(cells));
    }
    return rows;
}

std::uint64_t hex(const std::string& s) { return std::strtoull(s.c_str(), nullptr, 16); }

// "3.123456789" -> ps, exactly.
ps_t epoch_to_ps(const std::string& s) {
    const auto dot = s.find('.');
    const ps_t sec = std::stoll(s.substr(0, dot));
    std::string frac = dot == std::string::npos ? "" : s.substr(dot + 1);
    frac.resize(9, '0');
    return sec * ps_per_s + std::stoll(frac) * ps_per_ns;
}

struct written_frame {
    frame_ref f;
    ps_t timestamp;
};

// A capture with every kind of frame, in both directions, some received out of order (1 us
// apart: not a physical schedule, only the decoding matters here).
std::vector<written_frame> write_mixed_capture(frame_pool& pool, const std::string& path) {
    std::vector<written_frame> w;
    const auto add = [&](frame_ref f, ps_t t) { w.push_back({std::move(f), t}); };
    add(test::critical_frame(pool, traffic_class::tt, 0x0100, 64, 1), 1 * ps_per_s + 1'000'000);
    add(test::critical_frame(pool, traffic_class::tt, 0x0101, 1518, 2), 1 * ps_per_s + 2'000'000);
    add(test::critical_frame(pool, traffic_class::rc, 0x0200, 300, 3), 1 * ps_per_s + 3'000'000);
    add(test::critical_frame(pool, traffic_class::rc, 0xfffe, 65, 4), 1 * ps_per_s + 4'000'000);
    add(test::be_frame(pool, 7, 64, 5), 1 * ps_per_s + 5'000'000);
    add(test::be_frame(pool, 8, 1518, 6), 1 * ps_per_s + 6'000'000);
    const std::uint8_t types[] = {0x2, 0x4, 0x8};
    for (int i = 0; i < 3; ++i) {
        pcf_fields p;
        p.integration_cycle = 0x12345678u + std::uint32_t(i);
        p.membership_new = 0x00000005u << i;
        p.sync_priority = std::uint8_t(4 + i);
        p.sync_domain = std::uint8_t(2 + i);
        p.type = types[i];
        p.transparent_clock = (std::uint64_t(6960) + std::uint64_t(i)) << 16;   // 6.96 us in 2^-16 ns
        add(test::pcf_frame(pool, std::uint16_t(0x10 + i), p), 1 * ps_per_s + (7 + i) * 1'000'000 + 123);
    }
    pcap_capture cap(path, names, sw0, std::nullopt, horizon);
    for (std::size_t i = 0; i < w.size(); ++i) {
        const frame& f = *w[i].f;
        const ps_t t = w[i].timestamp;
        // Alternate receptions (reported at the last bit) and transmissions.
        if (i % 2 == 0) cap.on_receive({sw0, 0}, f, t, t + wire(f));
        else cap.on_transmit({sw0, 1}, f, t, t + wire(f));
    }
    cap.close();
    return w;
}

TEST(pcap_capture_tshark, frames_decode_as_tte_with_the_right_fields) {
    if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
    frame_pool pool;
    const std::string path = scratch_file("tshark", "mixed.pcap");
    const auto written = write_mixed_capture(pool, path);

    const std::string tte_prefs = "-o tte.ct_marker_value:0x03040506 -o tte.ct_mask_value:0xffffffff";
    const auto rows = tshark_fields(path, tte_prefs,
                                    {"frame.time_epoch", "tte.ctid", "frame.len", "_ws.malformed", "frame.protocols",
                                     "tte_pcf.type", "tte_pcf.tc", "tte_pcf.ic", "tte_pcf.mn", "tte_pcf.sp",
                                     "tte_pcf.sd", "eth.type", "_ws.expert", "tte.cf"});
    ASSERT_EQ(rows.size(), written.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& r = rows[i];
        const frame& f = *written[i].f;
        SCOPED_TRACE("frame " + std::to_string(i + 1) + " (" + r[4] + ")");
        EXPECT_EQ(epoch_to_ps(r[0]), truncated_to_ns(written[i].timestamp));
        EXPECT_EQ(std::stoul(r[2]), f.size);
        EXPECT_EQ(r[3], "") << "malformed";
        EXPECT_EQ(r[12], "") << "expert info";
        if (f.cls != traffic_class::be) {
            EXPECT_EQ(hex(r[13]), test::test_ct_marker) << "tte.cf";
        }
        switch (f.cls) {
        case traffic_class::tt:
        case traffic_class::rc:
            EXPECT_EQ(r[4], "eth:tte:ethertype:data");
            EXPECT_EQ(hex(r[1]), f.vl);
            EXPECT_EQ(hex(r[11]), f.size - 18u) << "802.3 length field";
            break;
        case traffic_class::pcf:
            EXPECT_EQ(r[4], "eth:tte:ethertype:tte_pcf");
            EXPECT_EQ(hex(r[1]), f.vl);
            EXPECT_EQ(hex(r[5]), f.pcf.type);
            EXPECT_EQ(hex(r[6]), f.pcf.transparent_clock);
            EXPECT_EQ(hex(r[7]), f.pcf.integration_cycle);
            EXPECT_EQ(hex(r[8]), f.pcf.membership_new);
            EXPECT_EQ(hex(r[9]), f.pcf.sync_priority);
            EXPECT_EQ(hex(r[10]), f.pcf.sync_domain);
            break;
        case traffic_class::be:
            EXPECT_EQ(r[4], "eth:ethertype:data");
            EXPECT_EQ(r[1], "") << "BE frames are not TTE";
            EXPECT_EQ(hex(r[11]), 0x88b5u);
            break;
        }
    }
}

TEST(pcap_capture_tshark, ethernet_dissector_finds_a_good_fcs) {
    if (!have_tshark()) GTEST_SKIP() << "tshark not installed";
    frame_pool pool;
    const std::string path = scratch_file("tshark_fcs", "mixed.pcap");
    const auto written = write_mixed_capture(pool, path);
    // Without the TTE preferences TT/RC frames are plain 802.3 (length field, then LLC); told
    // that records carry the FCS, the Ethernet dissector checks it. PCFs always go to tte_pcf,
    // which does not look at the FCS.
    const auto rows = tshark_fields(path, "-o eth.fcs:Always -o eth.check_fcs:TRUE",
                                    {"eth.fcs.status", "_ws.malformed", "eth.len", "frame.protocols"});
    ASSERT_EQ(rows.size(), written.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const frame& f = *written[i].f;
        SCOPED_TRACE("frame " + std::to_string(i + 1) + " (" + rows[i][3] + ")");
        EXPECT_EQ(rows[i][1], "") << "malformed";
        if (f.cls == traffic_class::pcf) continue;
        EXPECT_EQ(rows[i][0], "1") << "FCS status Good";
        if (f.cls != traffic_class::be) {
            EXPECT_EQ(std::stoul(rows[i][2]), f.size - 18u);
        }
    }
}

} // namespace
} // namespace tte

namespace tte {
namespace {

// A corrupted reception (fault): recorded like a reception, with every FCS bit inverted, so
// that the FCS no longer matches the bytes (Wireshark flags it); a snap length that cuts the
// FCS off leaves the captured bytes as they are.
TEST(pcap_capture, a_corrupted_reception_carries_the_inverted_fcs) {
    frame_pool pool;
    const std::string path = scratch_file("corrupt", "sw0.pcap");
    auto f = test::be_frame(pool, 3, 100, 7);
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        cap.on_corrupt({sw0, 0}, *f, 1'000'000, 1'000'000 + wire(*f));
        cap.close();
    }
    std::vector<std::uint8_t> want = bytes_of(*f);
    ASSERT_EQ(want.size(), 100u);
    for (std::size_t i = 96; i < 100; ++i) want[i] = static_cast<std::uint8_t>(~want[i]);
    expect_file(path, {{1'000'000, want}});
    const std::uint32_t good = crc32_ieee(want.data(), 96);
    const std::uint32_t written = want[96] | want[97] << 8 | want[98] << 16 | static_cast<std::uint32_t>(want[99]) << 24;
    EXPECT_EQ(written, ~good) << "the recorded FCS is the complement of the right one";
}

TEST(pcap_capture, snaplen_keeps_the_first_bytes_and_the_original_length) {
    frame_pool pool;
    const std::string path = scratch_file("snaplen", "sw0.pcap");
    auto big = test::be_frame(pool, 1, 1518);
    auto small = test::be_frame(pool, 2, 64);
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon, 128);
        cap.on_transmit({sw0, 0}, *big, 0, wire(*big));
        cap.on_transmit({sw0, 0}, *small, 200 * ps_per_us, 200 * ps_per_us + wire(*small));
    }
    const auto got = read_pcap(path);
    ASSERT_EQ(got.size(), 2u);
    auto full = bytes_of(*big);
    EXPECT_EQ(got[0].original_length, 1518u);
    EXPECT_EQ(got[0].bytes, std::vector<std::uint8_t>(full.begin(), full.begin() + 128));
    EXPECT_EQ(got[1].original_length, 64u);
    EXPECT_EQ(got[1].bytes, bytes_of(*small));   // shorter than the snap length: whole
}

TEST(pcap_capture, buffers_share_a_budget_within_bounds) {
    // A few captures get the largest buffer, a thousand the smallest, in between a share of
    // the budget.
    EXPECT_EQ(pcap_capture::buffer_bytes_for(0), pcap_capture::max_buffer_bytes);
    EXPECT_EQ(pcap_capture::buffer_bytes_for(4), 256u * 1024);
    EXPECT_EQ(pcap_capture::buffer_bytes_for(256), 256u * 1024);
    EXPECT_EQ(pcap_capture::buffer_bytes_for(512), 128u * 1024);
    EXPECT_EQ(pcap_capture::buffer_bytes_for(1089), 64u * 1024);
    // A buffer smaller than the minimum is not made.
    const std::string path = test::scratch_dir("pcap_writer_small_buffer") + "/x.pcap";
    pcap_capture cap(path, names, sw0, std::nullopt, horizon, 0, 1024);
    EXPECT_GE(cap.buffer_bytes(), pcap_capture::min_buffer_bytes);
}

// Captures share a cache of encoded frames (one slot per frame object): a frame changed in
// place (a PCF's transparent clock, a pooled frame reused) shows its new bytes, and captures
// with different snap lengths each get their own prefix.
TEST(pcap_capture, a_frame_changed_in_place_is_encoded_again) {
    frame_pool pool;
    const std::string dir = test::scratch_dir("pcap_writer_changed_frame");
    auto f = test::critical_frame(pool, traffic_class::rc, 0x200, 300, 1);
    const ps_t us = ps_per_us;
    std::vector<expected_record> whole, snapped;
    {
        pcap_capture full(dir + "/full.pcap", names, sw0, std::nullopt, horizon);
        pcap_capture snap(dir + "/snap.pcap", names, sw0, std::nullopt, horizon, 100);
        for (int i = 0; i < 4; ++i) {
            const ps_t t = (1 + 10 * i) * us;
            snap.on_transmit({sw0, 0}, *f, t, t + wire(*f));   // the first 100 bytes in the cache
            full.on_transmit({sw0, 0}, *f, t, t + wire(*f));   // needs all of them
            full.on_receive({sw0, 1}, *f, t, t + wire(*f));    // the same bytes again: from the cache
            const auto bytes = bytes_of(*f);
            whole.push_back({t, bytes});
            whole.push_back({t, bytes});
            snapped.push_back({t, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 100)});
            // Changed in place between captures: the sequence number, then the data, the size.
            if (i == 0) f->seq += 1;
            if (i == 1) f->data[0] ^= 0x5a, f->data_len = 8;
            if (i == 2) f->size = 400, f->ethertype = test::length_field(400);
        }
    }
    expect_file(dir + "/full.pcap", whole);
    const auto got = read_pcap(dir + "/snap.pcap");
    ASSERT_EQ(got.size(), snapped.size());
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].bytes, snapped[i].bytes) << i;
}

// The encoding cache keeps every encoding while a frame's records come close together, and
// only a few while they do not (a large network: its slots are taken before a frame comes
// again). Either way each record is the frame's bytes as they are at that record: 200 frames
// in turn, each changed in place every round (no two records of a frame hit), then the same
// frames each captured twice in a row (every second record could hit), then in turn again.
TEST(pcap_capture, records_are_right_whether_the_encoding_cache_keeps_encodings_or_not) {
    frame_pool pool;
    const std::string dir = test::scratch_dir("pcap_writer_cache_modes");
    std::vector<frame_ref> frames;
    for (std::uint16_t i = 0; i < 200; ++i)
        frames.push_back(test::critical_frame(pool, traffic_class::rc, static_cast<std::uint16_t>(0x100 + i),
                                              static_cast<std::uint16_t>(64 + i % 60), i));
    std::vector<expected_record> expected;
    {
        pcap_capture cap(dir + "/modes.pcap", names, sw0, std::nullopt, horizon);
        ps_t t = 0;
        auto record = [&](frame& f, std::uint16_t port) {
            t += ps_per_us;
            cap.on_transmit({sw0, port}, f, t, t + wire(f));
            expected.push_back({t, bytes_of(f)});
        };
        for (int round = 0; round < 60; ++round)   // 12,000 records in turn: nearly no hits
            for (auto& f : frames) {
                record(*f, 0);
                f->seq += 1;
            }
        for (int round = 0; round < 60; ++round)   // 24,000 records, every second one the same as the one before
            for (auto& f : frames) {
                record(*f, 0);
                record(*f, 1);
                f->seq += 1;
            }
        for (int round = 0; round < 60; ++round)
            for (auto& f : frames) {
                record(*f, 0);
                f->data[0] = static_cast<std::uint8_t>(round);
                f->data_len = 1;
            }
    }
    expect_file(dir + "/modes.pcap", expected);
}

} // namespace
} // namespace tte
