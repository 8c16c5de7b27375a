#include "traces/delay_extractor.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <ostream>
#include <stdexcept>
#include <tuple>

#include "ttethernet/core/frame_codec.h"

namespace tte::traces {
namespace {

// What a record is matched by, and which flow it counts in.
struct record_key {
    bool foreign = false;
    std::uint8_t cls = 0;
    std::uint16_t vl = 0;
    std::uint64_t dst = 0;     // foreign: destination MAC
    std::uint64_t id = 0;      // ttesim: sequence number; foreign: content hash
    auto tie() const { return std::tie(foreign, cls, vl, dst, id); }
    friend bool operator<(const record_key& a, const record_key& b) { return a.tie() < b.tie(); }
};

using flow_id = std::tuple<bool, std::uint8_t, std::uint16_t, std::uint64_t>;  // foreign, cls, vl, dst
flow_id flow_of(const record_key& k) { return {k.foreign, k.cls, k.vl, k.dst}; }

std::uint64_t fnv1a(std::uint64_t h, const std::uint8_t* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        h ^= p[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

// False for records that are not matched (PCFs, records too short to decode).
bool key_of(const pcap_record& r, record_key& k) {
    const auto d = decode_frame(r.bytes.data(), r.bytes.size());
    if (r.bytes.size() < 14) return false;
    std::uint64_t dst = 0;
    for (int i = 0; i < 6; ++i) dst = (dst << 8) | r.bytes[static_cast<std::size_t>(i)];
    const std::uint16_t ethertype = static_cast<std::uint16_t>((r.bytes[12] << 8) | r.bytes[13]);
    if (ethertype == ethertype_pcf) return false;
    if (d && d->has_ttesim_header) {
        k.foreign = false;
        k.cls = static_cast<std::uint8_t>(d->cls);
        k.vl = d->vl;
        k.id = d->seq;
        return true;
    }
    k.foreign = true;
    k.dst = dst;
    std::size_t n = r.bytes.size();
    // A whole frame with a valid FCS: hash without it, like a capture that strips the FCS.
    if (n >= 18 && n == r.original_length) {
        const std::uint32_t fcs = crc32_ieee(r.bytes.data(), n - 4);
        const std::uint8_t* t = r.bytes.data() + n - 4;
        const std::uint32_t stored = std::uint32_t(t[0]) | std::uint32_t(t[1]) << 8 | std::uint32_t(t[2]) << 16 |
                                     std::uint32_t(t[3]) << 24;
        const std::uint32_t stored_be = std::uint32_t(t[3]) | std::uint32_t(t[2]) << 8 | std::uint32_t(t[1]) << 16 |
                                        std::uint32_t(t[0]) << 24;
        if (fcs == stored || fcs == stored_be) n -= 4;
    }
    k.id = fnv1a(0xcbf29ce484222325ULL, r.bytes.data(), n);
    return true;
}

struct builder {
    std::map<flow_id, delay_flow> flows;
    delay_flow& flow(const record_key& k) {
        auto [it, fresh] = flows.try_emplace(flow_of(k));
        if (fresh) {
            it->second.foreign = k.foreign;
            it->second.cls = static_cast<traffic_class>(k.cls);
            it->second.vl = k.vl;
            it->second.dst = mac_address::from_u64(k.dst);
        }
        return it->second;
    }
    void add(const record_key& k, ps_t delay) {
        delay_flow& f = flow(k);
        if (f.count == 0 || delay < f.min) f.min = delay;
        if (f.count == 0 || delay > f.max) f.max = delay;
        f.sum += delay;
        ++f.count;
        f.samples.push_back(delay);
    }
    delay_report finish(delay_report r) {
        for (auto& [id, f] : flows) r.flows.push_back(f);
        return r;
    }
};

} // namespace

ps_t delay_flow::quantile(double q) const {
    if (samples.empty()) return 0;
    std::vector<ps_t> s = samples;
    const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(s.size()));
    const std::size_t k = rank < 1 ? 0 : static_cast<std::size_t>(rank) - 1;
    std::nth_element(s.begin(), s.begin() + static_cast<std::ptrdiff_t>(k), s.end());
    return s[k];
}

std::string delay_flow::name() const {
    if (foreign) return "foreign " + dst.to_string();
    return std::string(to_string(cls)) + " " + std::to_string(vl);
}

const delay_flow* delay_report::find(traffic_class c, std::uint16_t vl) const {
    for (const auto& f : flows)
        if (!f.foreign && f.cls == c && f.vl == vl) return &f;
    return nullptr;
}

delay_report extract_delays(const std::vector<pcap_record>& a, const std::vector<pcap_record>& b) {
    delay_report rep;
    rep.records_a = a.size();
    rep.records_b = b.size();
    builder bld;
    std::map<record_key, std::deque<ps_t>> pending;   // A timestamps not yet matched, in order
    for (const auto& r : a) {
        record_key k;
        if (!key_of(r, k)) {
            ++rep.skipped;
            continue;
        }
        pending[k].push_back(r.timestamp);
    }
    for (const auto& r : b) {
        record_key k;
        if (!key_of(r, k)) {
            ++rep.skipped;
            continue;
        }
        auto it = pending.find(k);
        if (it == pending.end() || it->second.empty()) {
            ++bld.flow(k).unmatched_b;
            continue;
        }
        bld.add(k, r.timestamp - it->second.front());
        it->second.pop_front();
    }
    for (const auto& [k, left] : pending)
        if (!left.empty()) bld.flow(k).unmatched_a += left.size();
    return bld.finish(std::move(rep));
}

delay_report extract_delays(const std::vector<pcap_record>& both) {
    delay_report rep;
    rep.records_a = rep.records_b = both.size();
    builder bld;
    std::vector<const pcap_record*> sorted;
    for (const auto& r : both) sorted.push_back(&r);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const pcap_record* x, const pcap_record* y) { return x->timestamp < y->timestamp; });
    std::map<record_key, ps_t> open;   // first of a pair, waiting for the second
    for (const pcap_record* r : sorted) {
        record_key k;
        if (!key_of(*r, k)) {
            ++rep.skipped;
            continue;
        }
        auto it = open.find(k);
        if (it == open.end()) {
            open.emplace(k, r->timestamp);
            continue;
        }
        bld.add(k, r->timestamp - it->second);
        open.erase(it);
    }
    for (const auto& [k, t] : open) ++bld.flow(k).unmatched_a;
    return bld.finish(std::move(rep));
}

delay_report extract_delays_from_files(const std::string& path_a, const std::string& path_b) {
    const auto first_a = first_record_second(path_a);
    const auto first_b = path_a == path_b ? first_a : first_record_second(path_b);
    std::int64_t base = 0;
    if (first_a && first_b) base = std::min(*first_a, *first_b);
    else if (first_a || first_b) base = first_a ? *first_a : *first_b;
    if (path_a == path_b) return extract_delays(read_pcap(path_a, base));
    const auto a = read_pcap(path_a, base);
    const auto b = read_pcap(path_b, base);
    return extract_delays(a, b);
}

delay_report extract_send_delays(const std::vector<pcap_record>& b, std::int64_t base_seconds) {
    delay_report rep;
    rep.records_b = b.size();
    builder bld;
    // The capture instant in ps modulo 2^64 on the sender's scale: unsigned arithmetic wraps.
    const std::uint64_t base_ps = static_cast<std::uint64_t>(base_seconds) * static_cast<std::uint64_t>(ps_per_s);
    for (const auto& r : b) {
        record_key k;
        const auto d = decode_frame(r.bytes.data(), r.bytes.size());
        if (!key_of(r, k) || k.foreign || !d) {
            ++rep.skipped;
            continue;
        }
        const std::uint64_t at = base_ps + static_cast<std::uint64_t>(r.timestamp);
        bld.add(k, static_cast<ps_t>(at - static_cast<std::uint64_t>(d->created)));
    }
    return bld.finish(std::move(rep));
}

delay_report extract_send_delays_from_file(const std::string& path) {
    const std::int64_t base = first_record_second(path).value_or(0);
    return extract_send_delays(read_pcap(path, base), base);
}

namespace {
std::string us_text(long double ps) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6Lf", ps / 1e6L);
    return buf;
}
// Exact: integer ps to µs with 6 decimals.
std::string us_text(bool neg, unsigned long long v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%llu.%06llu", neg ? "-" : "", v / 1000000ULL, v % 1000000ULL);
    return buf;
}
std::string us_text(ps_t ps) {
    // The magnitude in unsigned arithmetic: -ps overflows for the most negative ps_t.
    const auto u = static_cast<unsigned long long>(ps);
    return ps < 0 ? us_text(true, 0ULL - u) : us_text(false, u);
}
std::string us_text(std::uint64_t ps) { return us_text(false, static_cast<unsigned long long>(ps)); }
} // namespace

void print_delay_table(const delay_report& r, std::ostream& out) {
    char line[256];
    std::snprintf(line, sizeof line, "%-28s %8s %16s %16s %16s %16s %10s %10s\n", "flow", "count", "min_us", "mean_us",
                  "max_us", "jitter_us", "unmatchA", "unmatchB");
    out << line;
    for (const auto& f : r.flows) {
        const bool any = f.count > 0;
        std::snprintf(line, sizeof line, "%-28s %8llu %16s %16s %16s %16s %10llu %10llu\n", f.name().c_str(),
                      static_cast<unsigned long long>(f.count), any ? us_text(f.min).c_str() : "-",
                      any ? us_text(f.mean_ps()).c_str() : "-", any ? us_text(f.max).c_str() : "-",
                      any ? us_text(f.jitter()).c_str() : "-", static_cast<unsigned long long>(f.unmatched_a),
                      static_cast<unsigned long long>(f.unmatched_b));
        out << line;
    }
    out << r.records_a << " records in A, " << r.records_b << " in B, " << r.skipped << " skipped (PCF or short)\n";
}

void write_delay_csv(const delay_report& r, const std::string& path) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path + ": cannot create file");
    out << "flow,class,vl,count,min_ps,mean_ps,max_ps,jitter_ps,unmatched_a,unmatched_b\n";
    for (const auto& f : r.flows) {
        char mean[64];
        std::snprintf(mean, sizeof mean, "%.3Lf", f.mean_ps());
        out << f.name() << ',' << (f.foreign ? "foreign" : to_string(f.cls)) << ','
            << (f.foreign ? f.dst.to_string() : std::to_string(f.vl)) << ',' << f.count << ',' << f.min << ','
            << mean << ',' << f.max << ',' << f.jitter() << ',' << f.unmatched_a << ',' << f.unmatched_b << '\n';
    }
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed");
}

} // namespace tte::traces
