#pragma once
// Exact parsing of the unit strings of scenario files ("995.12 us", "100 Mbit/s", "64 B",
// "20 m", "35 %", "0x03040506", and the clock drift "40 ppm").
//
// Values are decimal strings converted with integer maths only (never through a double), so
// "995.12 us" is exactly 995'120'000 ps. A unit is mandatory: a bare number is an error
// ("missing unit"), because a silently assumed unit is the classic configuration bug. A value
// that is not a whole number of the target resolution (1 ps, 1 bit/s, 1 byte, ...) is an error
// rather than being rounded. Each parser returns the value or a message naming the problem;
// the message does not repeat the key (the loader adds file, line and key path).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "ttethernet/core/time.h"

namespace tte::cosim {

template <typename T>
struct parse_result {
    std::optional<T> value;
    std::string error;    // empty when value is set

    static parse_result success(T v) { return {v, {}}; }
    static parse_result failure(std::string message) { return {std::nullopt, std::move(message)}; }
    explicit operator bool() const { return value.has_value(); }
    const T& operator*() const { return *value; }
};

// Propagation speed assumed for `length:` (copper/fibre, ~0.67 c).
constexpr ps_t propagation_ps_per_m = 5 * ps_per_ns;

// "995.12 us" -> 995120000. Units ps, ns, us, µs (also Greek μ), ms, s; the space before the
// unit is optional. Negative values only when `allow_negative`.
parse_result<ps_t> parse_time(std::string_view text, bool allow_negative = false);

// "100 Mbit/s" -> 100000000. Units bit/s kbit/s Mbit/s Gbit/s and bps kbps Mbps Gbps. Must be > 0.
parse_result<std::uint64_t> parse_rate(std::string_view text);

// "64 B" -> 64. Units B, byte, bytes.
parse_result<std::uint64_t> parse_size(std::string_view text);

// Cable length converted to its propagation delay at 5 ns/m: "20 m" -> 100000 ps.
// Units mm, cm, m, km.
parse_result<ps_t> parse_length(std::string_view text);

// "35 %" -> 350000: the fraction in parts per million (1 % = 10000 ppm, resolution 0.0001 %).
parse_result<std::uint64_t> parse_percent(std::string_view text);

// Clock drift "40 ppm" -> 40.0, "-12.5 ppm" -> -12.5 (parts per million; the one quantity kept
// as a double: a rate, never summed into a time here). Unit `ppm`; decimal, converted to the
// nearest double. |value| must be below 1000000 ppm (a clock at rate <= 0 is no clock);
// negative values only when `allow_negative`.
parse_result<double> parse_ppm(std::string_view text, bool allow_negative = false);

// Unsigned integer, decimal ("100") or hexadecimal ("0x64"); no unit.
parse_result<std::uint64_t> parse_integer(std::string_view text);

// Formats a time with the largest unit that keeps it exact-looking and short, for messages:
// 995120000 -> "995.12 us", 0 -> "0 s", 100000 -> "100 ns".
std::string format_time(ps_t t);
// "40 ppm", "-12.5 ppm", "0 ppm": shortest form that reads back as the same double.
std::string format_ppm(double ppm);
// Always in microseconds, exact ("1016 us", "1015.12 us", "0.000001 us"): for schedule times,
// so that the times in one message compare at a glance.
std::string format_time_us(ps_t t);

} // namespace tte::cosim
