#pragma once
// Fuzz entry point of the capture reader and what `ttesim delays` does with its records,
// shared by the libFuzzer target (pcap_reader_fuzz.cpp) and the regression test
// (tests/traces/fuzz_regression_test.cpp).
//
// One input is one capture file (pcap or pcapng, read from memory). It is either read or
// rejected with the reader's std::runtime_error naming the file; any other exception is a
// finding. The records of an accepted file must be consistent (never more captured bytes
// than the frame had, none beyond libpcap's 262144 B) and go through the three delay
// extractions: one capture holding both directions, the capture paired with itself (every
// record then matches itself: every delay is exactly 0, nothing is unmatched), and send
// stamps. Every report must be consistent (count = samples, min <= every sample <= max,
// sum = the samples' sum). Returns "" or what went wrong.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "traces/delay_extractor.h"
#include "traces/pcap_reader.h"

namespace tte::fuzz {

namespace pcap_detail {
inline std::string check_report(const traces::delay_report& r, const char* what) {
    for (const traces::delay_flow& f : r.flows) {
        if (f.count != f.samples.size()) return std::string(what) + ": count differs from the samples";
        __int128 sum = 0;
        for (const ps_t s : f.samples) {
            if (s < f.min || s > f.max) return std::string(what) + ": a sample outside [min, max]";
            sum += s;
        }
        if (sum != f.sum) return std::string(what) + ": sum differs from the samples";
        if (f.count > 0) {
            const ps_t median = f.quantile(0.5);
            if (median < f.min || median > f.max) return std::string(what) + ": median outside [min, max]";
        }
    }
    std::ostringstream table;
    traces::print_delay_table(r, table);
    if (table.str().empty()) return std::string(what) + ": empty table";
    return "";
}
} // namespace pcap_detail

inline std::string check_pcap_reader(const std::uint8_t* data, std::size_t size) {
    const std::string name = "fuzz.pcap";
    std::vector<traces::pcap_record> records;
    try {
        records = traces::read_pcap_bytes(data, size, name);
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        if (m.rfind("cannot read capture " + name + ": ", 0) != 0) return "an error that does not name the file: " + m;
        return "";
    } catch (const std::exception& e) {
        return std::string("the reader threw ") + e.what();
    }
    for (const auto& r : records)
        if (r.bytes.size() > r.original_length || r.bytes.size() > 262144) return "a record larger than its frame";
    try {
        const auto both = traces::extract_delays(records);
        if (both.records_a != records.size()) return "both directions: wrong record count";
        if (auto e = pcap_detail::check_report(both, "both directions"); !e.empty()) return e;

        const auto self = traces::extract_delays(records, records);
        std::uint64_t matched = 0;
        for (const auto& f : self.flows) {
            if (f.unmatched_a != 0 || f.unmatched_b != 0) return "paired with itself: unmatched records";
            if (f.count > 0 && (f.min != 0 || f.max != 0)) return "paired with itself: a delay other than 0";
            matched += f.count;
        }
        if (matched + self.skipped / 2 != records.size() || self.skipped % 2 != 0)
            return "paired with itself: records neither matched nor skipped";
        if (auto e = pcap_detail::check_report(self, "paired with itself"); !e.empty()) return e;

        const auto sent = traces::extract_send_delays(records, 0);
        if (auto e = pcap_detail::check_report(sent, "send stamps"); !e.empty()) return e;
    } catch (const std::exception& e) {
        return std::string("a delay extraction threw ") + e.what();
    }
    return "";
}

} // namespace tte::fuzz
