#pragma once
// Physical quantities of the plant and of the control software ("65 km/h", "130 m",
// "1500 kg", "-5 m/s^2", "1.5 s", "250 Nm", "6000 rpm"), converted to SI doubles.
//
// Unlike network times (units.h: exact integers in ps) these feed floating-point models, so a
// double is the natural type. The unit is still mandatory for every dimensioned quantity; only
// `dimensionless` takes a bare number (a gain, a ratio, a coefficient). NaN and infinities are
// rejected whatever the spelling; a magnitude above 1e12 (in SI) is rejected as absurd.
#include <string>
#include <string_view>

#include "cosim/scenario/units.h"

namespace tte::cosim {

enum class physical {
    dimensionless,   // bare number: gains, ratios, coefficients
    speed,           // m/s, km/h
    distance,        // mm, cm, m, km
    mass,            // kg, t
    acceleration,    // m/s^2 (also m/s2, m/s²)
    duration,        // s, ms, us (seconds as a double: time constants, time gaps)
    torque,          // Nm (also N m, N·m)
    force,           // N, kN
    angular_speed,   // rpm, rad/s  -> rad/s
    area,            // m^2 (also m2, m²)
    density,         // kg/m^3 (also kg/m3, kg/m³)
    fraction,        // a bare number or a percentage: "0.3", "30 %" -> 0.3
    stiffness,       // N/m, kN/m
    damping,         // N s/m (also Ns/m, kN s/m)
};

// What the unit list of `p` reads like, for messages: "a speed (m/s, km/h)".
const char* describe(physical p);

parse_result<double> parse_physical(std::string_view text, physical p);

} // namespace tte::cosim
