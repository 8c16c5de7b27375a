#include <gtest/gtest.h>

#include "cosim/scenario/physical_units.h"

using tte::cosim::parse_physical;
using tte::cosim::physical;

namespace {
double si(const char* text, physical p) {
    const auto r = parse_physical(text, p);
    EXPECT_TRUE(r) << text << ": " << r.error;
    return r ? *r : -1;
}
std::string error(const char* text, physical p) { return parse_physical(text, p).error; }
} // namespace

TEST(physical_units, converts_to_si) {
    EXPECT_DOUBLE_EQ(si("72 km/h", physical::speed), 20.0);
    EXPECT_DOUBLE_EQ(si("3.5 m/s", physical::speed), 3.5);
    EXPECT_DOUBLE_EQ(si("1.2 km", physical::distance), 1200.0);
    EXPECT_DOUBLE_EQ(si("15cm", physical::distance), 0.15);
    EXPECT_DOUBLE_EQ(si("1.5 t", physical::mass), 1500.0);
    EXPECT_DOUBLE_EQ(si("-5 m/s^2", physical::acceleration), -5.0);
    EXPECT_DOUBLE_EQ(si("2 m/s\xc2\xb2", physical::acceleration), 2.0);
    EXPECT_DOUBLE_EQ(si("250 ms", physical::duration), 0.25);
    EXPECT_DOUBLE_EQ(si("300 N m", physical::torque), 300.0);
    EXPECT_DOUBLE_EQ(si("6000 rpm", physical::angular_speed), 6000 * 2 * 3.14159265358979323846 / 60);
    EXPECT_DOUBLE_EQ(si("0.66 m^2", physical::area), 0.66);
    EXPECT_DOUBLE_EQ(si("1.2 kg/m3", physical::density), 1.2);
    EXPECT_DOUBLE_EQ(si("30 %", physical::fraction), 0.3);
    EXPECT_DOUBLE_EQ(si("0.3", physical::fraction), 0.3);
    EXPECT_DOUBLE_EQ(si("1e-3", physical::dimensionless), 0.001);
    EXPECT_DOUBLE_EQ(si("35 kN/m", physical::stiffness), 35000.0);
    EXPECT_DOUBLE_EQ(si("4000 Ns/m", physical::damping), 4000.0);
}

TEST(physical_units, rejects_what_is_not_a_quantity) {
    EXPECT_EQ(error("65", physical::speed), "missing unit in '65' (expected a speed (m/s, km/h))");
    EXPECT_EQ(error("65 mph", physical::speed), "unknown unit 'mph' in '65 mph' (expected a speed (m/s, km/h))");
    EXPECT_EQ(error("2 m", physical::dimensionless), "unexpected unit 'm' in '2 m' (expected a bare number)");
    EXPECT_EQ(error("nan m/s", physical::speed), "'nan m/s' is not a finite number");
    EXPECT_EQ(error("inf", physical::dimensionless), "'inf' is not a finite number");
    EXPECT_EQ(error("1e30 km", physical::distance), "'1e30 km' is absurdly large");
    EXPECT_EQ(error("1e999 m", physical::distance), "'1e999 m' is out of range");
    EXPECT_EQ(error("fast", physical::speed), "'fast' is not a number with a unit (expected a speed (m/s, km/h))");
    EXPECT_EQ(error("", physical::mass), "empty value: expected a mass (kg, t)");
}
