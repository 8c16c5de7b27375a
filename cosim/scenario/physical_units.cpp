#include "cosim/scenario/physical_units.h"

#include <array>
#include <charconv>
#include <cmath>

namespace tte::cosim {
namespace {

struct unit {
    const char* name;
    double to_si;
};

struct dimension_def {
    physical kind;
    const char* description;
    std::array<unit, 4> units;   // unused entries have a null name
};

constexpr double pi = 3.14159265358979323846;

// Alternative spellings (m/s2, m/s², N m, N·m) are folded into the first name by normalise().
constexpr std::array<dimension_def, 14> dimensions{{
    {physical::dimensionless, "a number (no unit)", {}},
    {physical::speed, "a speed (m/s, km/h)", {{{"m/s", 1.0}, {"km/h", 1.0 / 3.6}}}},
    {physical::distance, "a distance (mm, cm, m, km)", {{{"m", 1.0}, {"km", 1000.0}, {"cm", 0.01}, {"mm", 0.001}}}},
    {physical::mass, "a mass (kg, t)", {{{"kg", 1.0}, {"t", 1000.0}}}},
    {physical::acceleration, "an acceleration (m/s^2)", {{{"m/s^2", 1.0}}}},
    {physical::duration, "a duration (s, ms, us)", {{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}}}},
    {physical::torque, "a torque (Nm)", {{{"Nm", 1.0}}}},
    {physical::force, "a force (N, kN)", {{{"N", 1.0}, {"kN", 1000.0}}}},
    {physical::angular_speed, "an angular speed (rpm, rad/s)", {{{"rpm", 2.0 * pi / 60.0}, {"rad/s", 1.0}}}},
    {physical::area, "an area (m^2)", {{{"m^2", 1.0}}}},
    {physical::density, "a density (kg/m^3)", {{{"kg/m^3", 1.0}}}},
    {physical::fraction, "a fraction (0..1 or %)", {{{"%", 0.01}}}},
    {physical::stiffness, "a stiffness (N/m, kN/m)", {{{"N/m", 1.0}, {"kN/m", 1000.0}}}},
    {physical::damping, "a damping (N s/m, kN s/m)", {{{"N s/m", 1.0}, {"kN s/m", 1000.0}}}},
}};

const dimension_def& def(physical p) { return dimensions[static_cast<std::size_t>(p)]; }

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::string normalise(std::string_view u) {
    std::string s(u);
    auto replace = [&s](const std::string& from, const std::string& to) {
        for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
            s.replace(at, from.size(), to);
    };
    replace("\xc2\xb2", "^2");   // ²
    replace("\xc2\xb3", "^3");   // ³
    replace("\xc2\xb7", " ");    // ·
    replace("\xc2\xb5", "u");    // µ
    replace("\xce\xbc", "u");    // μ
    if (s == "m/s2") s = "m/s^2";
    if (s == "m2") s = "m^2";
    if (s == "kg/m3") s = "kg/m^3";
    if (s == "N m" || s == "N*m" || s == "N.m") s = "Nm";
    if (s == "Ns/m" || s == "N*s/m") s = "N s/m";
    if (s == "kNs/m") s = "kN s/m";
    return s;
}

std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

} // namespace

const char* describe(physical p) { return def(p).description; }

parse_result<double> parse_physical(std::string_view raw, physical p) {
    using result = parse_result<double>;
    const dimension_def& d = def(p);
    const std::string_view text = trim(raw);
    if (text.empty()) return result::failure(std::string("empty value: expected ") + d.description);
    // The longest prefix that is a number (sign, digits, point, exponent), then the unit.
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    const char* number_begin = begin + (*begin == '+' ? 1 : 0);
    double value = 0;
    const auto [stop, ec] = std::from_chars(number_begin, end, value, std::chars_format::general);
    if (ec == std::errc::result_out_of_range) return result::failure(quote(text) + " is out of range");
    if (ec != std::errc() || stop == number_begin)
        return result::failure(quote(text) + " is not a number" +
                               (p == physical::dimensionless ? std::string() : std::string(" with a unit")) +
                               " (expected " + d.description + ")");
    // from_chars accepts "nan"/"inf": never a configuration value.
    if (!std::isfinite(value)) return result::failure(quote(text) + " is not a finite number");
    const std::string unit_text = normalise(trim(std::string_view(stop, static_cast<std::size_t>(end - stop))));
    double factor = 1.0;
    if (unit_text.empty()) {
        if (p != physical::dimensionless && p != physical::fraction)
            return result::failure("missing unit in " + quote(text) + " (expected " + d.description + ")");
    } else {
        bool found = false;
        for (const unit& u : d.units)
            if (u.name && unit_text == u.name) {
                factor = u.to_si;
                found = true;
            }
        if (!found) {
            if (p == physical::dimensionless)
                return result::failure("unexpected unit " + quote(unit_text) + " in " + quote(text) + " (expected a bare number)");
            return result::failure("unknown unit " + quote(unit_text) + " in " + quote(text) + " (expected " +
                                   d.description + ")");
        }
    }
    const double si = value * factor;
    if (std::fabs(si) > 1e12) return result::failure(quote(text) + " is absurdly large");
    return result::success(si);
}

} // namespace tte::cosim
