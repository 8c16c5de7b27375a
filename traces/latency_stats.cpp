#include "traces/latency_stats.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <ostream>
#include <stdexcept>

namespace tte::traces {
namespace {

// Nearest integer to a / n for n > 0, halves away from zero: exact in 128-bit integers.
__int128 round_div(__int128 a, __int128 n) {
    return a >= 0 ? (a + n / 2) / n : -((-a + n / 2) / n);
}

// `value` scaled by 10^-decimals, printed exactly: fixed_point(30770123, 6) == "30.770123".
std::string fixed_point(__int128 value, int decimals) {
    const bool negative = value < 0;
    unsigned __int128 v = negative ? static_cast<unsigned __int128>(-value) : static_cast<unsigned __int128>(value);
    std::string digits;
    do {
        digits.insert(digits.begin(), char('0' + int(v % 10)));
        v /= 10;
    } while (v != 0);
    if (decimals > 0) {
        if (digits.size() <= static_cast<std::size_t>(decimals))
            digits.insert(0, static_cast<std::size_t>(decimals) + 1 - digits.size(), '0');
        digits.insert(digits.size() - static_cast<std::size_t>(decimals), 1, '.');
    }
    return negative ? "-" + digits : digits;
}

std::string fixed_point(long double value, int decimals) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*Lf", decimals, value);
    return buf;
}

// Mean in units of 10^-decimals ps, rounded, exact.
__int128 scaled_mean(const flow_stats& s, int decimals) {
    __int128 scale = 1;
    for (int i = 0; i < decimals; ++i) scale *= 10;
    return static_cast<__int128>(s.reference) * scale + round_div(s.sum_offsets * scale, s.count);
}

std::string us(ps_t ps) { return fixed_point(static_cast<__int128>(ps), 6); }
std::string mean_us(const flow_stats& s) { return fixed_point(scaled_mean(s, 0), 6); }
std::string stddev_us(const flow_stats& s) { return fixed_point(s.stddev_ps() / 1e6L, 6); }
std::string mean_ps_text(const flow_stats& s) { return fixed_point(scaled_mean(s, 3), 3); }
std::string stddev_ps_text(const flow_stats& s) { return fixed_point(s.stddev_ps(), 3); }

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}

std::string json_string(const std::string& s) {
    std::string q = "\"";
    for (unsigned char c : s) {
        if (c == '"' || c == '\\') {
            q += '\\';
            q += char(c);
        } else if (c < 0x20) {
            char buf[8];
            std::snprintf(buf, sizeof buf, "\\u%04x", c);
            q += buf;
        } else {
            q += char(c);
        }
    }
    return q + "\"";
}

std::ofstream open_output(const std::string& path) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
    return out;
}

void finish_output(std::ofstream& out, const std::string& path) {
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
}

constexpr std::array<traffic_class, traffic_class_count> all_classes = {
    traffic_class::tt, traffic_class::rc, traffic_class::be, traffic_class::pcf};

std::size_t widest(const std::vector<std::string>& v) {
    std::size_t w = 0;
    for (const auto& s : v) w = std::max(w, s.size());
    return w;
}

std::string pad_left(const std::string& s, std::size_t w) { return std::string(w - std::min(w, s.size()), ' ') + s; }
std::string pad_right(const std::string& s, std::size_t w) { return s + std::string(w - std::min(w, s.size()), ' '); }

} // namespace

// --- flow_stats -----------------------------------------------------------------------------

void flow_stats::add(ps_t latency) {
    if (count == 0) {
        reference = latency;
        min = max = latency;
    }
    min = std::min(min, latency);
    max = std::max(max, latency);
    const __int128 d = static_cast<__int128>(latency) - reference;
    sum_offsets += d;
    sum_squared_offsets += static_cast<unsigned __int128>(d * d);
    ++count;
}

long double flow_stats::mean_ps() const {
    if (count == 0) return 0;
    return static_cast<long double>(reference) +
           static_cast<long double>(sum_offsets) / static_cast<long double>(count);
}

ps_t flow_stats::mean_ps_rounded() const {
    return count == 0 ? 0 : static_cast<ps_t>(scaled_mean(*this, 0));
}

long double flow_stats::stddev_ps() const {
    if (count < 2) return 0;
    // Sum of squared deviations = S2 − S1²/n, with offsets from the first sample so that S2
    // and S1²/n stay close to the data's spread, not to the latency itself.
    const long double n = static_cast<long double>(count);
    const long double s1 = static_cast<long double>(sum_offsets);
    const long double squares = static_cast<long double>(sum_squared_offsets) - s1 * s1 / n;
    return squares <= 0 ? 0 : std::sqrt(squares / (n - 1));
}

// --- hooks ----------------------------------------------------------------------------------

latency_stats::latency_stats(const network_names& names) : names_(names) {}

void latency_stats::on_transmit(port_id, const frame& f, ps_t, ps_t) { ++transmitted_[index(f.cls)]; }

void latency_stats::on_abort(port_id, const frame& f, ps_t, ps_t) { ++aborted_[index(f.cls)]; }

void latency_stats::on_drop(port_id at, const frame& f, drop_reason why, ps_t) {
    const auto cls = static_cast<std::uint8_t>(f.cls);
    const auto reason = static_cast<std::uint8_t>(why);
    std::uint64_t*& count = drop_index_[pack(cls, reason, at.device)];
    if (!count) count = &drops_[drop_key{cls, reason, at.device}];
    ++*count;
}

void latency_stats::on_deliver(std::uint16_t device, const frame& f, ps_t when) {
    ++delivered_[index(f.cls)];
    if (f.source_tx < 0) {
        ++no_source_tx_;
        return;
    }
    const auto cls = static_cast<std::uint8_t>(f.cls);
    flow_stats*& slot = flow_index_[pack(cls, f.vl, device)];
    if (!slot) slot = &flows_[flow_key{cls, f.vl, device}];
    flow_stats& s = *slot;
    if (s.count == 0) {
        s.cls = f.cls;
        s.vl = f.vl;
        s.source_device = f.source_device;
        s.destination_device = device;
    }
    s.add(when - f.source_tx);
}

// --- queries --------------------------------------------------------------------------------

const flow_stats* latency_stats::find(traffic_class c, std::uint16_t vl, std::uint16_t dest_device) const {
    const auto it = flows_.find(flow_key{static_cast<std::uint8_t>(c), vl, dest_device});
    return it == flows_.end() ? nullptr : &it->second;
}

std::vector<const flow_stats*> latency_stats::flows() const {
    std::vector<const flow_stats*> v;
    v.reserve(flows_.size());
    for (const auto& [key, s] : flows_) v.push_back(&s);
    return v;
}

std::uint64_t latency_stats::aborted() const {
    std::uint64_t n = 0;
    for (auto a : aborted_) n += a;
    return n;
}

std::uint64_t latency_stats::dropped(drop_reason r) const {
    std::uint64_t n = 0;
    for (const auto& [key, count] : drops_)
        if (std::get<1>(key) == static_cast<std::uint8_t>(r)) n += count;
    return n;
}

std::uint64_t latency_stats::dropped(traffic_class c, drop_reason r) const {
    std::uint64_t n = 0;
    for (const auto& [key, count] : drops_)
        if (std::get<0>(key) == static_cast<std::uint8_t>(c) && std::get<1>(key) == static_cast<std::uint8_t>(r))
            n += count;
    return n;
}

std::uint64_t latency_stats::dropped(traffic_class c, drop_reason r, std::uint16_t device) const {
    const auto it = drops_.find(drop_key{static_cast<std::uint8_t>(c), static_cast<std::uint8_t>(r), device});
    return it == drops_.end() ? 0 : it->second;
}

std::uint64_t latency_stats::total_dropped() const {
    std::uint64_t n = 0;
    for (const auto& [key, count] : drops_) n += count;
    return n;
}

std::string latency_stats::device_name(std::uint16_t device) const {
    if (device < names_.devices.size() && !names_.devices[device].name.empty()) return names_.devices[device].name;
    return "device" + std::to_string(device);
}

// --- reports --------------------------------------------------------------------------------

void latency_stats::print_summary(std::ostream& out) const {
    // Cells first, so every column can be padded to its widest entry.
    std::vector<std::string> cls, vl, path, n, mn, mean, mx, jit, sd;
    for (const auto& [key, s] : flows_) {
        cls.push_back(to_string(s.cls));
        vl.push_back(std::to_string(s.vl));
        path.push_back(device_name(s.source_device) + " -> " + device_name(s.destination_device) + ":");
        n.push_back(std::to_string(s.count));
        mn.push_back(us(s.min));
        mean.push_back(mean_us(s));
        mx.push_back(us(s.max));
        jit.push_back(us(s.jitter()));
        sd.push_back(stddev_us(s));
    }
    out << "Latency per flow (first bit at the source -> delivery at the destination):\n";
    if (flows_.empty()) out << "  no deliveries\n";
    // Widths once, not per row: a thousand-end-system run has ~10^4 flows.
    const std::size_t w_cls = widest(cls), w_vl = widest(vl), w_path = widest(path), w_n = widest(n),
                      w_mn = widest(mn), w_mean = widest(mean), w_mx = widest(mx), w_jit = widest(jit),
                      w_sd = widest(sd);
    for (std::size_t i = 0; i < cls.size(); ++i) {
        out << "  " << pad_right(cls[i], w_cls) << " VL " << pad_left(vl[i], w_vl) << " "
            << pad_right(path[i], w_path) << " n=" << pad_left(n[i], w_n) << " min=" << pad_left(mn[i], w_mn)
            << " us mean=" << pad_left(mean[i], w_mean) << " us max=" << pad_left(mx[i], w_mx)
            << " us jitter=" << pad_left(jit[i], w_jit) << " us stddev=" << pad_left(sd[i], w_sd) << " us\n";
    }

    char line[128];
    std::snprintf(line, sizeof line, "Frames per class: %24s %10s %10s\n", "transmitted (frame-hops)", "aborted",
                  "delivered");
    out << line;
    for (traffic_class c : all_classes) {
        std::snprintf(line, sizeof line, "  %-15s %24llu %10llu %10llu\n", to_string(c),
                      static_cast<unsigned long long>(transmitted(c)), static_cast<unsigned long long>(aborted(c)),
                      static_cast<unsigned long long>(delivered(c)));
        out << line;
    }
    if (no_source_tx_ > 0) out << "  (" << no_source_tx_ << " deliveries without source_tx carry no latency)\n";

    out << "Drops:";
    if (drops_.empty()) {
        out << " no drops\n";
        return;
    }
    out << " " << total_dropped() << "\n";
    std::vector<std::string> dcls, reason, dev, count;
    for (const auto& [key, c] : drops_) {
        dcls.push_back(to_string(static_cast<traffic_class>(std::get<0>(key))));
        reason.push_back(to_string(static_cast<drop_reason>(std::get<1>(key))));
        dev.push_back(device_name(std::get<2>(key)));
        count.push_back(std::to_string(c));
    }
    const std::size_t w_dcls = widest(dcls), w_reason = widest(reason), w_dev = widest(dev), w_count = widest(count);
    for (std::size_t i = 0; i < dcls.size(); ++i)
        out << "  " << pad_right(dcls[i], w_dcls) << " " << pad_right(reason[i], w_reason) << " at "
            << pad_right(dev[i] + ":", w_dev + 1) << " " << pad_left(count[i], w_count) << "\n";
}

void latency_stats::write_csv(const std::string& path) const {
    std::ofstream out = open_output(path);
    out << "class,vl,source,destination,count,min_ps,mean_ps,max_ps,jitter_ps,stddev_ps\n";
    for (const auto& [key, s] : flows_)
        out << to_string(s.cls) << ',' << s.vl << ',' << csv_field(device_name(s.source_device)) << ','
            << csv_field(device_name(s.destination_device)) << ',' << s.count << ',' << s.min << ','
            << mean_ps_text(s) << ',' << s.max << ',' << s.jitter() << ',' << stddev_ps_text(s) << '\n';
    finish_output(out, path);
}

void latency_stats::write_json(const std::string& path) const {
    std::ofstream out = open_output(path);
    out << "{\n  \"flows\": [";
    const char* sep = "\n";
    for (const auto& [key, s] : flows_) {
        out << sep << "    {\"class\": " << json_string(to_string(s.cls)) << ", \"vl\": " << s.vl
            << ", \"source\": " << json_string(device_name(s.source_device))
            << ", \"destination\": " << json_string(device_name(s.destination_device)) << ", \"count\": " << s.count
            << ", \"min_ps\": " << s.min << ", \"mean_ps\": " << mean_ps_text(s) << ", \"max_ps\": " << s.max
            << ", \"jitter_ps\": " << s.jitter() << ", \"stddev_ps\": " << stddev_ps_text(s) << "}";
        sep = ",\n";
    }
    out << (flows_.empty() ? "]" : "\n  ]");

    // Per-class counters as {"TT": n, "RC": n, "BE": n, "PCF": n}.
    const auto per_class = [&](const char* name, const std::array<std::uint64_t, traffic_class_count>& v) {
        out << ",\n  " << json_string(name) << ": {";
        for (std::size_t i = 0; i < all_classes.size(); ++i)
            out << (i ? ", " : "") << json_string(to_string(all_classes[i])) << ": " << v[index(all_classes[i])];
        out << "}";
    };
    per_class("transmitted", transmitted_);
    per_class("aborted", aborted_);
    per_class("delivered", delivered_);
    out << ",\n  \"delivered_without_source_tx\": " << no_source_tx_;

    out << ",\n  \"drops\": [";
    sep = "\n";
    for (const auto& [key, c] : drops_) {
        out << sep << "    {\"class\": " << json_string(to_string(static_cast<traffic_class>(std::get<0>(key))))
            << ", \"reason\": " << json_string(to_string(static_cast<drop_reason>(std::get<1>(key))))
            << ", \"device\": " << json_string(device_name(std::get<2>(key))) << ", \"count\": " << c << "}";
        sep = ",\n";
    }
    out << (drops_.empty() ? "]" : "\n  ]");
    out << ",\n  \"total_dropped\": " << total_dropped() << "\n}\n";
    finish_output(out, path);
}

} // namespace tte::traces
