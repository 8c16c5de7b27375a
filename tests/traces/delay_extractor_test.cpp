// Delay extraction from captures: our own captures written through pcap_capture's hooks
// (exact, hand-computed delays), a foreign capture without the ttesim header (content hash),
// one capture holding both directions, and clear errors for bad files.
#include <gtest/gtest.h>
#include <pcap/pcap.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "tests/traces/trace_test_frames.h"
#include "traces/delay_extractor.h"
#include "traces/pcap_writer.h"

namespace tte {
namespace {

using test::node1;
using test::node2;
using test::sw0;
using test::test_rate;
using traces::delay_report;
using traces::extract_delays_from_files;
using traces::pcap_capture;

const network_names names = test::test_network();
const ps_t horizon = frame_wire_time(max_frame_bytes, test_rate);
ps_t wire(const frame& f) { return frame_wire_time(f.size, test_rate); }

std::string error_of(const std::string& a, const std::string& b) {
    try {
        extract_delays_from_files(a, b);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

// node1 sends TT VL 0x100 (seq 0..2) and RC 0x200 (seq 0..1); sw0 forwards them to node2 after
// known delays. Capture A = node1, capture B = sw0's port towards node2 (its transmissions).
TEST(delay_extractor, our_captures_give_exact_per_vl_delays) {
    const std::string dir = test::scratch_dir("delay_extractor_own");
    frame_pool pool;
    const std::string a = dir + "/node1.pcap", b = dir + "/sw0.pcap";
    {
        pcap_capture ca(a, names, node1, std::nullopt, horizon);
        pcap_capture cb(b, names, sw0, std::uint16_t{1}, horizon);
        const ps_t tt_delay[3] = {24'960'000, 24'960'000, 24'960'000};
        const ps_t rc_delay[2] = {20'000'000, 31'000'000};
        // Hooks in time order per capture, as a kernel calls them.
        for (std::uint32_t s = 0; s < 3; ++s) {
            auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 64, s);
            const ps_t t0 = (1000 + 5000 * s) * ps_per_us;
            ca.on_transmit({node1, 0}, *f, t0, t0 + wire(*f));
            cb.on_transmit({sw0, 1}, *f, t0 + tt_delay[s], t0 + tt_delay[s] + wire(*f));
            if (s == 2) break;
            auto g = test::critical_frame(pool, traffic_class::rc, 0x200, 300, s);
            const ps_t t1 = t0 + 1000 * ps_per_us;
            ca.on_transmit({node1, 0}, *g, t1, t1 + wire(*g));
            cb.on_transmit({sw0, 1}, *g, t1 + rc_delay[s], t1 + rc_delay[s] + wire(*g));
        }
        // An RC frame that never makes it past the switch (dropped): unmatched in A.
        auto lost = test::critical_frame(pool, traffic_class::rc, 0x200, 300, 7);
        ca.on_transmit({node1, 0}, *lost, 20'000 * ps_per_us, 20'000 * ps_per_us + wire(*lost));
        ca.close();
        cb.close();
    }
    const delay_report r = extract_delays_from_files(a, b);
    EXPECT_EQ(r.records_a, 6u);
    EXPECT_EQ(r.records_b, 5u);
    ASSERT_EQ(r.flows.size(), 2u);
    const auto* tt = r.find(traffic_class::tt, 0x100);
    ASSERT_NE(tt, nullptr);
    EXPECT_EQ(tt->count, 3u);
    EXPECT_EQ(tt->min, 24'960'000);
    EXPECT_EQ(tt->max, 24'960'000);
    EXPECT_EQ(tt->jitter(), 0u);
    EXPECT_EQ(tt->unmatched_a, 0u);
    const auto* rc = r.find(traffic_class::rc, 0x200);
    ASSERT_NE(rc, nullptr);
    EXPECT_EQ(rc->count, 2u);
    EXPECT_EQ(rc->min, 20'000'000);
    EXPECT_EQ(rc->max, 31'000'000);
    EXPECT_EQ(rc->mean_ps(), 25'500'000.0L);
    EXPECT_EQ(rc->jitter(), 11'000'000u);
    EXPECT_EQ(rc->unmatched_a, 1u);
    EXPECT_EQ(rc->unmatched_b, 0u);

    std::ostringstream table;
    traces::print_delay_table(r, table);
    EXPECT_NE(table.str().find("24.960000"), std::string::npos) << table.str();
    EXPECT_NE(table.str().find("RC 512"), std::string::npos) << table.str();

    traces::write_delay_csv(r, dir + "/delays.csv");
    std::ifstream in(dir + "/delays.csv");
    std::string header, row;
    std::getline(in, header);
    std::getline(in, row);
    EXPECT_EQ(header, "flow,class,vl,count,min_ps,mean_ps,max_ps,jitter_ps,unmatched_a,unmatched_b");
    EXPECT_EQ(row, "TT 256,TT,256,3,24960000,24960000.000,24960000,0,0,0");
}

// One capture at sw0 holding both directions: the frame arrives (first bit at 100 ns after
// node1's send over the cable) and leaves; each pair of occurrences is one delay.
TEST(delay_extractor, one_capture_holding_both_directions) {
    const std::string dir = test::scratch_dir("delay_extractor_both");
    frame_pool pool;
    const std::string path = dir + "/sw0.pcap";
    {
        pcap_capture cap(path, names, sw0, std::nullopt, horizon);
        for (std::uint32_t s = 0; s < 4; ++s) {
            auto f = test::critical_frame(pool, traffic_class::tt, 0x100, 1518, s);
            const ps_t in = (1000 + 1000 * s) * ps_per_us;
            const ps_t out = in + wire(*f) + 8 * ps_per_us + 40'000 * s;
            cap.on_receive({sw0, 0}, *f, in, in + wire(*f));
            cap.on_transmit({sw0, 1}, *f, out, out + wire(*f));
        }
        cap.close();
    }
    const delay_report r = extract_delays_from_files(path, path);
    const auto* tt = r.find(traffic_class::tt, 0x100);
    ASSERT_NE(tt, nullptr);
    EXPECT_EQ(tt->count, 4u);
    EXPECT_EQ(tt->min, 122'080'000 + 8'000'000);   // 1526 B at 80 ns/B, + 8 us
    EXPECT_EQ(tt->max, 122'080'000 + 8'000'000 + 120'000);
    EXPECT_EQ(tt->unmatched_a, 0u);
}

// A foreign capture (as tcpdump would write it: microsecond timestamps, no FCS, no ttesim
// header), frames matched by content; a repeated identical frame pairs in order.
void write_foreign(const std::string& path, const std::vector<std::pair<long, std::vector<std::uint8_t>>>& recs) {
    pcap_t* p = pcap_open_dead(DLT_EN10MB, 65535);
    ASSERT_NE(p, nullptr);
    pcap_dumper_t* d = pcap_dump_open(p, path.c_str());
    ASSERT_NE(d, nullptr);
    for (const auto& [us, bytes] : recs) {
        pcap_pkthdr h{};
        h.ts.tv_sec = us / 1000000;
        h.ts.tv_usec = us % 1000000;
        h.caplen = h.len = static_cast<bpf_u_int32>(bytes.size());
        pcap_dump(reinterpret_cast<u_char*>(d), &h, bytes.data());
    }
    pcap_dump_close(d);
    pcap_close(p);
}

std::vector<std::uint8_t> udp_like(std::uint8_t dst_last, std::uint8_t payload) {
    std::vector<std::uint8_t> b(60, 0);
    const std::uint8_t hdr[14] = {0x01, 0x00, 0x5e, 0x00, 0x00, dst_last, 0x02, 0, 0, 0, 0, 9, 0x08, 0x00};
    std::copy(hdr, hdr + 14, b.begin());
    for (std::size_t i = 14; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(payload + i);
    return b;
}

TEST(delay_extractor, foreign_frames_match_by_content) {
    const std::string dir = test::scratch_dir("delay_extractor_foreign");
    const std::string a = dir + "/tx.pcap", b = dir + "/rx.pcap";
    write_foreign(a, {{1'000'000, udp_like(1, 10)}, {1'000'100, udp_like(1, 20)}, {1'000'200, udp_like(2, 10)},
                      {1'000'300, udp_like(1, 10)}});
    write_foreign(b, {{1'000'050, udp_like(1, 10)}, {1'000'160, udp_like(1, 20)}, {1'000'230, udp_like(2, 10)},
                      {1'000'370, udp_like(1, 10)}, {1'000'400, udp_like(3, 99)}});
    const delay_report r = extract_delays_from_files(a, b);
    ASSERT_EQ(r.flows.size(), 3u);
    EXPECT_TRUE(r.flows[0].foreign);
    EXPECT_EQ(r.flows[0].name(), "foreign 01-00-5E-00-00-01");
    EXPECT_EQ(r.flows[0].count, 3u);
    EXPECT_EQ(r.flows[0].min, 50 * ps_per_us);
    EXPECT_EQ(r.flows[0].max, 70 * ps_per_us);
    EXPECT_EQ(r.flows[0].mean_ps(), 60.0L * ps_per_us);
    EXPECT_EQ(r.flows[1].count, 1u);
    EXPECT_EQ(r.flows[1].min, 30 * ps_per_us);
    EXPECT_EQ(r.flows[2].count, 0u);
    EXPECT_EQ(r.flows[2].unmatched_b, 1u);
}

TEST(delay_extractor, bad_files_are_reported_with_their_name) {
    const std::string dir = test::scratch_dir("delay_extractor_bad");
    const std::string good = dir + "/good.pcap";
    write_foreign(good, {{1, udp_like(1, 1)}});
    EXPECT_NE(error_of(dir + "/missing.pcap", good).find("missing.pcap"), std::string::npos);
    std::ofstream(dir + "/text.pcap") << "this is not a capture file at all\n";
    EXPECT_NE(error_of(good, dir + "/text.pcap").find("text.pcap"), std::string::npos);
    {
        std::ifstream in(good, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(dir + "/cut.pcap", std::ios::binary) << bytes.substr(0, bytes.size() - 10);
    }
    EXPECT_NE(error_of(good, dir + "/cut.pcap").find("cut.pcap"), std::string::npos);
    {
        pcap_t* p = pcap_open_dead(DLT_RAW, 65535);
        pcap_dumper_t* d = pcap_dump_open(p, (dir + "/raw.pcap").c_str());
        pcap_dump_close(d);
        pcap_close(p);
    }
    EXPECT_NE(error_of(dir + "/raw.pcap", good).find("raw.pcap"), std::string::npos);
}

} // namespace
} // namespace tte
