#pragma once
// End-to-end delays from packet captures: pair each frame seen at capture point A with the
// same frame seen at capture point B and report per-VL delay statistics (B − A).
//
// Matching key:
//  - frames carrying the ttesim payload header (tte::decode_frame: "TS" v1): (class, VL — the
//    CT-ID for TT/RC, the flow number for BE —, sequence number);
//  - any other frame ("foreign", e.g. traffic captured by tcpdump from another tool): a 64-bit
//    FNV-1a hash of the original length and of the captured bytes, the FCS excluded when
//    the record holds the whole frame with a valid FCS (tcpdump usually strips it, our captures
//    keep it). Foreign flows are grouped by destination MAC.
//  - PCFs (EtherType 0x891d) are skipped: their transparent clock changes at every hop.
// Identical keys are paired in order of occurrence (the k-th in A with the k-th in B), so a
// frame multicast twice past B gives one match and one unmatched B record.
//
// One capture holding both directions (the two-ports-on-one-box method): the occurrences of
// a key, in timestamp order, are paired 1st with 2nd, 3rd with 4th, ...
//
// Statistics per flow are exact: integer ps for min/max/jitter (= max − min), 128-bit sum for
// the mean. Unmatched counts say how many A records found no B record and vice versa.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "traces/pcap_reader.h"
#include "ttethernet/core/frame.h"

namespace tte::traces {

struct delay_flow {
    bool foreign = false;            // no ttesim header: grouped by destination MAC
    traffic_class cls = traffic_class::be;
    std::uint16_t vl = 0;            // ttesim header VL / flow number
    mac_address dst{};               // foreign flows: destination MAC
    std::uint64_t count = 0;         // matched pairs
    ps_t min = 0;
    ps_t max = 0;
    __int128 sum = 0;                // of the delays, ps
    std::uint64_t unmatched_a = 0;   // records of A with no counterpart in B
    std::uint64_t unmatched_b = 0;   // records of B with no counterpart in A
    std::vector<ps_t> samples;       // every matched delay, in the order B saw the frames

    // Unsigned: send-stamp delays (modulo 2^64) may be anywhere in the ps_t range, so max - min
    // can exceed it; computed exactly in unsigned arithmetic (max >= min).
    std::uint64_t jitter() const { return static_cast<std::uint64_t>(max) - static_cast<std::uint64_t>(min); }
    long double mean_ps() const { return count ? static_cast<long double>(sum) / count : 0.0L; }
    // The q-quantile (0..1) of the samples: the smallest sample with at least q x count
    // samples <= it (nearest rank); 0 without samples.
    ps_t quantile(double q) const;
    std::string name() const;        // "TT 100", "BE 3", "foreign 01-00-5e-00-00-01"
};

struct delay_report {
    std::vector<delay_flow> flows;     // ttesim flows by (class, vl), then foreign by MAC
    std::uint64_t records_a = 0;
    std::uint64_t records_b = 0;
    std::uint64_t skipped = 0;         // PCFs and records too short to decode
    const delay_flow* find(traffic_class c, std::uint16_t vl) const;
};

delay_report extract_delays(const std::vector<pcap_record>& a, const std::vector<pcap_record>& b);
delay_report extract_delays(const std::vector<pcap_record>& both);
// Reads the files (read_pcap: std::runtime_error naming the file when it is unreadable,
// truncated or not Ethernet). a == b (same path) means one capture holding both directions.
// Both files are read against one time base (the earlier first record's second), so
// wall-clock captures (seconds since 1970) work as well as simulator captures.
delay_report extract_delays_from_files(const std::string& path_a, const std::string& path_b);

// Send-stamp delays: for every frame with the ttesim header, capture time − `created` (the
// sender's clock when it produced the frame, written into the header), with no second
// capture. Used where the send side cannot be captured at the right place, e.g. a Linux
// host, whose transmit tap sits after the qdisc (validation/measured/README.md). `created`
// is 64-bit ps, too small for ps since 1970: senders on a wall clock write it modulo 2^64,
// and the difference is taken modulo 2^64 — exact for any delay below 2^63 ps. base_seconds
// is the time base of the records (read_pcap). The report counts the frames in records_b;
// records without the header count as skipped.
delay_report extract_send_delays(const std::vector<pcap_record>& b, std::int64_t base_seconds);
delay_report extract_send_delays_from_file(const std::string& path);

// Fixed-width table, times in µs with 6 decimals (exact ps), one line per flow.
void print_delay_table(const delay_report& r, std::ostream& out);
// flow,class,vl,count,min_ps,mean_ps,max_ps,jitter_ps,unmatched_a,unmatched_b
// Throws std::runtime_error naming the file when it cannot be written.
void write_delay_csv(const delay_report& r, const std::string& path);

} // namespace tte::traces
