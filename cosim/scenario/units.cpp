#include "cosim/scenario/units.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace tte::cosim {
namespace {

using u128 = unsigned __int128;

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

std::string_view trim(std::string_view s) {
    const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
    return s;
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// A decimal number as written: sign, integer digits, fraction digits (either may be empty
// but not both), followed by the unit text.
struct decimal_text {
    bool negative = false;
    std::string_view int_digits;
    std::string_view frac_digits;
    std::string_view unit;      // trimmed; empty when missing
};

std::optional<decimal_text> split_decimal(std::string_view s) {
    decimal_text d;
    std::size_t i = 0;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) d.negative = s[i++] == '-';
    const std::size_t int_begin = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    d.int_digits = s.substr(int_begin, i - int_begin);
    if (i < s.size() && s[i] == '.') {
        const std::size_t frac_begin = ++i;
        while (i < s.size() && is_digit(s[i])) ++i;
        d.frac_digits = s.substr(frac_begin, i - frac_begin);
    }
    // "5." and ".5" are accepted; "." and "" are not numbers.
    if (d.int_digits.empty() && d.frac_digits.empty()) return std::nullopt;
    d.unit = trim(s.substr(i));
    return d;
}

enum class scale_error { none, too_large, too_fine };

// value = number * factor, exactly, or an error. `factor` is the target resolution per unit
// (e.g. 1e6 ps per us). Only factors of the form k * 10^n with small k occur, so a fraction of
// more than 18 significant digits can never give a whole result.
scale_error scale_decimal(std::string_view int_digits, std::string_view frac_digits, std::uint64_t factor,
                          std::uint64_t limit, std::uint64_t& out) {
    while (!int_digits.empty() && int_digits.front() == '0') int_digits.remove_prefix(1);
    while (!frac_digits.empty() && frac_digits.back() == '0') frac_digits.remove_suffix(1);
    if (int_digits.size() > 19) return scale_error::too_large;
    if (frac_digits.size() > 18) return scale_error::too_fine;

    u128 whole = 0;
    for (char c : int_digits) whole = whole * 10 + static_cast<unsigned>(c - '0');
    u128 frac = 0, frac_den = 1;
    for (char c : frac_digits) {
        frac = frac * 10 + static_cast<unsigned>(c - '0');
        frac_den *= 10;
    }
    const u128 frac_scaled = frac * factor;   // < 1e18 * 1e13: fits
    if (frac_scaled % frac_den != 0) return scale_error::too_fine;
    const u128 value = whole * factor + frac_scaled / frac_den;   // < 1e19 * 1e13: fits
    if (value > limit) return scale_error::too_large;
    out = static_cast<std::uint64_t>(value);
    return scale_error::none;
}

struct unit_def {
    std::string_view name;
    std::uint64_t factor;   // target resolution steps per unit
};

// Everything that differs between quantities; the parsing is shared.
struct quantity {
    const char* noun;                 // "time", "rate", ...
    const unit_def* units;
    std::size_t unit_count;
    const char* expected_units;       // for messages
    const char* too_fine;             // completes "'<text>' ..."
    std::uint64_t limit;
    bool allow_negative;
};

const std::array<unit_def, 7> time_units{{{"ps", 1},
                                          {"ns", ps_per_ns},
                                          {"us", ps_per_us},
                                          {"\xC2\xB5s", ps_per_us},   // MICRO SIGN
                                          {"\xCE\xBCs", ps_per_us},   // GREEK SMALL LETTER MU
                                          {"ms", ps_per_ms},
                                          {"s", ps_per_s}}};
const std::array<unit_def, 8> rate_units{{{"bit/s", 1},
                                          {"kbit/s", 1'000},
                                          {"Mbit/s", 1'000'000},
                                          {"Gbit/s", 1'000'000'000},
                                          {"bps", 1},
                                          {"kbps", 1'000},
                                          {"Mbps", 1'000'000},
                                          {"Gbps", 1'000'000'000}}};
const std::array<unit_def, 3> size_units{{{"B", 1}, {"byte", 1}, {"bytes", 1}}};
const std::array<unit_def, 4> length_units{{{"mm", propagation_ps_per_m / 1000},
                                            {"cm", propagation_ps_per_m / 100},
                                            {"m", propagation_ps_per_m},
                                            {"km", propagation_ps_per_m * 1000}}};
const std::array<unit_def, 1> percent_units{{{"%", 10'000}}};

constexpr std::uint64_t int64_limit = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
constexpr std::uint64_t uint64_limit = std::numeric_limits<std::uint64_t>::max();

// The signed value in the quantity's resolution, or the reason it is not one.
parse_result<std::int64_t> parse_quantity(std::string_view raw, const quantity& q) {
    using result = parse_result<std::int64_t>;
    const std::string_view text = trim(raw);
    if (text.empty()) return result::failure(std::string("empty value: expected a ") + q.noun + " with a unit (" +
                                             q.expected_units + ")");
    const auto d = split_decimal(text);
    if (!d) return result::failure(quote(text) + " is not a number with a unit (" + q.expected_units + ")");
    if (d->unit.empty())
        return result::failure("missing unit in " + quote(text) + " (expected " + q.expected_units + ")");
    const unit_def* unit = nullptr;
    for (std::size_t i = 0; i < q.unit_count; ++i)
        if (q.units[i].name == d->unit) unit = &q.units[i];
    if (!unit)
        return result::failure("unknown unit " + quote(d->unit) + " in " + quote(text) + " (expected " +
                               q.expected_units + ")");

    std::uint64_t magnitude = 0;
    switch (scale_decimal(d->int_digits, d->frac_digits, unit->factor, q.limit, magnitude)) {
    case scale_error::too_large: return result::failure(quote(text) + " is too large");
    case scale_error::too_fine: return result::failure(quote(text) + " " + q.too_fine);
    case scale_error::none: break;
    }
    if (d->negative && magnitude != 0) {
        if (!q.allow_negative) return result::failure(std::string("negative ") + q.noun + " " + quote(text) +
                                                      " is not allowed");
        return result::success(-static_cast<std::int64_t>(magnitude));
    }
    return result::success(static_cast<std::int64_t>(magnitude));
}

template <std::size_t N>
quantity make_quantity(const char* noun, const std::array<unit_def, N>& units, const char* expected,
                       const char* too_fine, std::uint64_t limit, bool allow_negative = false) {
    return quantity{noun, units.data(), N, expected, too_fine, limit, allow_negative};
}

parse_result<std::uint64_t> to_unsigned(const parse_result<std::int64_t>& r) {
    if (!r) return parse_result<std::uint64_t>::failure(r.error);
    return parse_result<std::uint64_t>::success(static_cast<std::uint64_t>(*r));
}

} // namespace

parse_result<ps_t> parse_time(std::string_view text, bool allow_negative) {
    return parse_quantity(text, make_quantity("time", time_units, "ps, ns, us, \xC2\xB5s, ms, s",
                                              "is finer than 1 ps", int64_limit, allow_negative));
}

parse_result<std::uint64_t> parse_rate(std::string_view text) {
    // int64 limit: rates are multiplied by times elsewhere; 9.2e18 bit/s is plenty.
    auto r = to_unsigned(parse_quantity(
        text, make_quantity("rate", rate_units, "bit/s, kbit/s, Mbit/s, Gbit/s, bps, kbps, Mbps, Gbps",
                            "is not a whole number of bit/s", int64_limit)));
    if (r && *r == 0) return parse_result<std::uint64_t>::failure("a rate must be positive, got " + quote(trim(text)));
    return r;
}

parse_result<std::uint64_t> parse_size(std::string_view text) {
    return to_unsigned(parse_quantity(
        text, make_quantity("size", size_units, "B, byte, bytes", "is not a whole number of bytes", int64_limit)));
}

parse_result<ps_t> parse_length(std::string_view text) {
    return parse_quantity(text, make_quantity("length", length_units, "mm, cm, m, km",
                                              "gives a propagation delay finer than 1 ps (5 ns/m)", int64_limit));
}

parse_result<std::uint64_t> parse_percent(std::string_view text) {
    return to_unsigned(
        parse_quantity(text, make_quantity("percentage", percent_units, "%", "is finer than 0.0001 %", int64_limit)));
}

parse_result<double> parse_ppm(std::string_view raw, bool allow_negative) {
    using result = parse_result<double>;
    const std::string_view text = trim(raw);
    if (text.empty()) return result::failure("empty value: expected a drift with a unit (ppm)");
    const auto d = split_decimal(text);
    if (!d) return result::failure(quote(text) + " is not a number with a unit (ppm)");
    if (d->unit.empty()) return result::failure("missing unit in " + quote(text) + " (expected ppm)");
    if (d->unit != "ppm")
        return result::failure("unknown unit " + quote(d->unit) + " in " + quote(text) + " (expected ppm)");
    // The digits as one decimal number (from_chars is locale-independent and rounds to nearest).
    const std::string number = std::string(d->int_digits.empty() ? "0" : d->int_digits) + "." +
                               std::string(d->frac_digits.empty() ? "0" : d->frac_digits);
    double magnitude = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), magnitude);
    if (ec != std::errc() || end != number.data() + number.size() || !std::isfinite(magnitude) ||
        magnitude >= 1e6)
        return result::failure(quote(text) + " is too large (a drift must be less than 1000000 ppm)");
    if (magnitude == 0) return result::success(0.0);
    if (d->negative && !allow_negative) return result::failure("negative drift " + quote(text) + " is not allowed");
    return result::success(d->negative ? -magnitude : magnitude);
}

parse_result<std::uint64_t> parse_integer(std::string_view raw) {
    using result = parse_result<std::uint64_t>;
    const std::string_view text = trim(raw);
    if (text.empty()) return result::failure("empty value: expected an integer");
    if (text.front() == '-') return result::failure("negative integer " + quote(text) + " is not allowed");
    const bool hex = text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X');
    const std::string_view digits = hex ? text.substr(2) : text;
    const std::uint64_t base = hex ? 16 : 10;
    std::uint64_t value = 0;
    for (char c : digits) {
        std::uint64_t d;
        if (is_digit(c)) d = static_cast<std::uint64_t>(c - '0');
        else if (hex && c >= 'a' && c <= 'f') d = static_cast<std::uint64_t>(c - 'a' + 10);
        else if (hex && c >= 'A' && c <= 'F') d = static_cast<std::uint64_t>(c - 'A' + 10);
        else return result::failure(quote(text) + " is not an integer (decimal, or hexadecimal with 0x)");
        if (value > (uint64_limit - d) / base) return result::failure(quote(text) + " is too large");
        value = value * base + d;
    }
    return result::success(value);
}

std::string format_time(ps_t t) {
    struct unit { const char* name; ps_t ps; };
    static const unit units[] = {{"s", ps_per_s}, {"ms", ps_per_ms}, {"us", ps_per_us}, {"ns", ps_per_ns}};
    const bool negative = t < 0;
    // |INT64_MIN| does not fit; it never occurs in a scenario, so clamp for safety.
    const std::uint64_t mag = negative ? static_cast<std::uint64_t>(-(t + 1)) + 1 : static_cast<std::uint64_t>(t);
    std::string out = negative ? "-" : "";
    if (mag == 0) return "0 s";
    // The largest unit that shows the value with at most 3 decimals.
    for (const unit& u : units) {
        const std::uint64_t per = static_cast<std::uint64_t>(u.ps);
        if (mag < per || (mag % per) % (per / 1000) != 0) continue;
        std::string frac = std::to_string(1000 + (mag % per) / (per / 1000)).substr(1);
        while (!frac.empty() && frac.back() == '0') frac.pop_back();
        out += std::to_string(mag / per);
        if (!frac.empty()) out += "." + frac;
        return out + " " + u.name;
    }
    return out + std::to_string(mag) + " ps";
}

std::string format_ppm(double ppm) {
    if (ppm == 0) return "0 ppm";
    // The fewest decimals that read back as the same double ("12.5", not "1.25e+01"); values
    // too small for 15 decimals fall back to exponent notation.
    const auto reads_back = [ppm](const char* text) {
        double back = 0;
        const std::string_view s(text);
        std::from_chars(s.data(), s.data() + s.size(), back);
        return back == ppm;
    };
    char buf[64];
    for (int decimals = 0; decimals <= 15; ++decimals) {
        std::snprintf(buf, sizeof buf, "%.*f", decimals, ppm);
        if (reads_back(buf)) return std::string(buf) + " ppm";
    }
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, ppm);
        if (reads_back(buf)) break;
    }
    return std::string(buf) + " ppm";
}

std::string format_time_us(ps_t t) {
    const bool negative = t < 0;
    const std::uint64_t mag = negative ? static_cast<std::uint64_t>(-(t + 1)) + 1 : static_cast<std::uint64_t>(t);
    const auto per = static_cast<std::uint64_t>(ps_per_us);
    std::string frac = std::to_string(per + mag % per).substr(1);
    while (!frac.empty() && frac.back() == '0') frac.pop_back();
    return (negative ? "-" : "") + std::to_string(mag / per) + (frac.empty() ? "" : "." + frac) + " us";
}

} // namespace tte::cosim
