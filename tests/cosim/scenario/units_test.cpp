// Unit strings of scenario files: exact values (integer maths, no rounding) and every error.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "cosim/scenario/units.h"

namespace tte::cosim {
namespace {

// The error text of a failed parse (and a failure of the test if it did not fail).
template <typename T>
std::string error_of(const parse_result<T>& r) {
    EXPECT_FALSE(r) << "unexpectedly parsed as " << *r;
    return r.error;
}

// --- time -------------------------------------------------------------------

TEST(ParseTime, ExactValuesInEveryUnit) {
    EXPECT_EQ(*parse_time("995.12 us"), 995'120'000);
    EXPECT_EQ(*parse_time("1 ps"), 1);
    EXPECT_EQ(*parse_time("80 ns"), 80'000);
    EXPECT_EQ(*parse_time("5.76 us"), 5'760'000);
    EXPECT_EQ(*parse_time("10 ms"), 10'000'000'000);
    EXPECT_EQ(*parse_time("100 s"), 100'000'000'000'000);
    EXPECT_EQ(*parse_time("0.000000000001 s"), 1);    // 1 ps, exactly
    EXPECT_EQ(*parse_time("1024.96 us"), 1'024'960'000);
    EXPECT_EQ(*parse_time("0 s"), 0);
}

TEST(ParseTime, MicroSignsAndSpacing) {
    EXPECT_EQ(*parse_time("3 \xC2\xB5s"), 3'000'000);   // µ MICRO SIGN
    EXPECT_EQ(*parse_time("3 \xCE\xBCs"), 3'000'000);   // μ GREEK SMALL LETTER MU
    EXPECT_EQ(*parse_time("10ms"), 10'000'000'000);
    EXPECT_EQ(*parse_time("  10   ms  "), 10'000'000'000);
    EXPECT_EQ(*parse_time("+5 ns"), 5'000);
}

TEST(ParseTime, DecimalFormsAndTrailingZeros) {
    EXPECT_EQ(*parse_time("5. us"), 5'000'000);
    EXPECT_EQ(*parse_time(".5 us"), 500'000);
    EXPECT_EQ(*parse_time("007 ns"), 7'000);
    // Trailing zeros beyond the resolution do not make a value "too fine".
    EXPECT_EQ(*parse_time("1.0000000000000000000000 ps"), 1);
    EXPECT_EQ(*parse_time("0.001000 ns"), 1);
}

TEST(ParseTime, NoRoundingThroughDouble) {
    // 0.1 + 0.2 style values that a double would not hold exactly.
    EXPECT_EQ(*parse_time("0.3 s"), 300'000'000'000);
    EXPECT_EQ(*parse_time("1020.12 us"), 1'020'120'000);
    EXPECT_EQ(*parse_time("9223372.036854775807 s"), std::numeric_limits<std::int64_t>::max());
}

TEST(ParseTime, MissingUnit) {
    const std::string e = error_of(parse_time("10"));
    EXPECT_NE(e.find("missing unit"), std::string::npos) << e;
    EXPECT_NE(e.find("'10'"), std::string::npos) << e;
}

TEST(ParseTime, UnknownUnitIsNamed) {
    const std::string e = error_of(parse_time("5 xs"));
    EXPECT_NE(e.find("unknown unit 'xs'"), std::string::npos) << e;
    EXPECT_NE(e.find("ms"), std::string::npos) << "lists the accepted units: " << e;
    EXPECT_NE(error_of(parse_time("5 Ms")).find("unknown unit 'Ms'"), std::string::npos);
    EXPECT_NE(error_of(parse_time("5 MS")).find("unknown unit"), std::string::npos);
    EXPECT_NE(error_of(parse_time("5 Mbit/s")).find("unknown unit 'Mbit/s'"), std::string::npos);
    EXPECT_NE(error_of(parse_time("1e3 us")).find("unknown unit"), std::string::npos);
}

TEST(ParseTime, FinerThanOnePicosecond) {
    EXPECT_NE(error_of(parse_time("0.5 ps")).find("finer than 1 ps"), std::string::npos);
    EXPECT_NE(error_of(parse_time("1.0001 ns")).find("finer than 1 ps"), std::string::npos);
    EXPECT_NE(error_of(parse_time("0.0000000000001 s")).find("finer than 1 ps"), std::string::npos);
    EXPECT_NE(error_of(parse_time("1.0000000000000000000001 s")).find("finer"), std::string::npos);
}

TEST(ParseTime, Negative) {
    EXPECT_NE(error_of(parse_time("-5 us")).find("negative"), std::string::npos);
    EXPECT_EQ(*parse_time("-5 us", true), -5'000'000);
    EXPECT_EQ(*parse_time("-0 us"), 0);   // minus zero is zero, not negative
}

TEST(ParseTime, Overflow) {
    EXPECT_NE(error_of(parse_time("9223372.036854775808 s")).find("too large"), std::string::npos);
    EXPECT_NE(error_of(parse_time("10000000 s")).find("too large"), std::string::npos);
    EXPECT_NE(error_of(parse_time("99999999999999999999999 ps")).find("too large"), std::string::npos);
}

TEST(ParseTime, NotANumber) {
    EXPECT_NE(error_of(parse_time("")).find("empty"), std::string::npos);
    EXPECT_NE(error_of(parse_time("   ")).find("empty"), std::string::npos);
    EXPECT_NE(error_of(parse_time("ms")).find("not a number"), std::string::npos);
    EXPECT_NE(error_of(parse_time(". ms")).find("not a number"), std::string::npos);
    EXPECT_NE(error_of(parse_time("abc")).find("not a number"), std::string::npos);
    EXPECT_NE(error_of(parse_time("--5 ms")).find("not a number"), std::string::npos);
    EXPECT_FALSE(parse_time("5 ms ms"));
    EXPECT_FALSE(parse_time("1.2.3 ms"));
    EXPECT_FALSE(parse_time("0x10 ms"));
}

// --- rate -------------------------------------------------------------------

TEST(ParseRate, AllUnitSpellings) {
    EXPECT_EQ(*parse_rate("100 Mbit/s"), 100'000'000u);
    EXPECT_EQ(*parse_rate("1 Gbit/s"), 1'000'000'000u);
    EXPECT_EQ(*parse_rate("10Mbps"), 10'000'000u);
    EXPECT_EQ(*parse_rate("9600 bit/s"), 9'600u);
    EXPECT_EQ(*parse_rate("64 kbit/s"), 64'000u);
    EXPECT_EQ(*parse_rate("1 bps"), 1u);
    EXPECT_EQ(*parse_rate("56 kbps"), 56'000u);
    EXPECT_EQ(*parse_rate("2.5 Gbps"), 2'500'000'000u);
    EXPECT_EQ(*parse_rate("1.5 Mbit/s"), 1'500'000u);
}

TEST(ParseRate, Errors) {
    EXPECT_NE(error_of(parse_rate("100")).find("missing unit"), std::string::npos);
    EXPECT_NE(error_of(parse_rate("100 MB/s")).find("unknown unit 'MB/s'"), std::string::npos);
    EXPECT_NE(error_of(parse_rate("100 mbit/s")).find("unknown unit"), std::string::npos);   // m is milli, not mega
    EXPECT_NE(error_of(parse_rate("1.5 bit/s")).find("whole number"), std::string::npos);
    EXPECT_NE(error_of(parse_rate("0 Mbit/s")).find("positive"), std::string::npos);
    EXPECT_NE(error_of(parse_rate("-1 Mbit/s")).find("negative"), std::string::npos);
    EXPECT_NE(error_of(parse_rate("10000000000 Gbit/s")).find("too large"), std::string::npos);
}

// --- size -------------------------------------------------------------------

TEST(ParseSize, Units) {
    EXPECT_EQ(*parse_size("64 B"), 64u);
    EXPECT_EQ(*parse_size("1518 bytes"), 1518u);
    EXPECT_EQ(*parse_size("1 byte"), 1u);
    EXPECT_EQ(*parse_size("1518B"), 1518u);
}

TEST(ParseSize, Errors) {
    EXPECT_NE(error_of(parse_size("64")).find("missing unit"), std::string::npos);
    EXPECT_NE(error_of(parse_size("64 kB")).find("unknown unit 'kB'"), std::string::npos);
    EXPECT_NE(error_of(parse_size("64 b")).find("unknown unit 'b'"), std::string::npos);
    EXPECT_NE(error_of(parse_size("64.5 B")).find("whole number of bytes"), std::string::npos);
    EXPECT_NE(error_of(parse_size("-64 B")).find("negative"), std::string::npos);
}

// --- length -----------------------------------------------------------------

TEST(ParseLength, PropagationAtFiveNsPerMetre) {
    EXPECT_EQ(*parse_length("20 m"), 100'000);     // 100 ns
    EXPECT_EQ(*parse_length("10 m"), 50'000);
    EXPECT_EQ(*parse_length("5 m"), 25'000);
    EXPECT_EQ(*parse_length("1.5 km"), 7'500'000);   // 7.5 us
    EXPECT_EQ(*parse_length("50 cm"), 2'500);
    EXPECT_EQ(*parse_length("1 mm"), 5);
    EXPECT_EQ(*parse_length("0.2 mm"), 1);
    EXPECT_EQ(*parse_length("0 m"), 0);
}

TEST(ParseLength, Errors) {
    EXPECT_NE(error_of(parse_length("20")).find("missing unit"), std::string::npos);
    EXPECT_NE(error_of(parse_length("20 ft")).find("unknown unit 'ft'"), std::string::npos);
    EXPECT_NE(error_of(parse_length("0.1 mm")).find("finer than 1 ps"), std::string::npos);
    EXPECT_NE(error_of(parse_length("-3 m")).find("negative"), std::string::npos);
    EXPECT_NE(error_of(parse_length("99999999999999999 km")).find("too large"), std::string::npos);
}

// --- percent ----------------------------------------------------------------

TEST(ParsePercent, PartsPerMillion) {
    EXPECT_EQ(*parse_percent("35 %"), 350'000u);
    EXPECT_EQ(*parse_percent("100%"), 1'000'000u);
    EXPECT_EQ(*parse_percent("0.0001 %"), 1u);
    EXPECT_EQ(*parse_percent("34.7 %"), 347'000u);
    EXPECT_EQ(*parse_percent("0 %"), 0u);   // range checks are the caller's
}

TEST(ParsePercent, Errors) {
    EXPECT_NE(error_of(parse_percent("35")).find("missing unit"), std::string::npos);
    EXPECT_NE(error_of(parse_percent("35 pct")).find("unknown unit 'pct'"), std::string::npos);
    EXPECT_NE(error_of(parse_percent("0.00001 %")).find("finer than 0.0001 %"), std::string::npos);
    EXPECT_NE(error_of(parse_percent("-5 %")).find("negative"), std::string::npos);
}

// --- ppm (clock drift) --------------------------------------------------------

TEST(ParsePpm, DecimalValuesAsTheNearestDouble) {
    EXPECT_EQ(*parse_ppm("40 ppm"), 40.0);
    EXPECT_EQ(*parse_ppm("50ppm"), 50.0);
    EXPECT_EQ(*parse_ppm("0.1 ppm"), 0.1);            // the same double as the literal
    EXPECT_EQ(*parse_ppm("12.5 ppm"), 12.5);
    EXPECT_EQ(*parse_ppm(".5 ppm"), 0.5);
    EXPECT_EQ(*parse_ppm("0.000001 ppm"), 1e-6);
    EXPECT_EQ(*parse_ppm("999999.999 ppm"), 999999.999);
    EXPECT_EQ(*parse_ppm("  7 ppm "), 7.0);
    EXPECT_EQ(*parse_ppm("0 ppm"), 0.0);
    EXPECT_EQ(*parse_ppm("+3 ppm"), 3.0);
}

TEST(ParsePpm, NegativeOnlyWhenAllowed) {
    EXPECT_EQ(*parse_ppm("-40 ppm", true), -40.0);
    EXPECT_EQ(*parse_ppm("-0.25 ppm", true), -0.25);
    EXPECT_EQ(*parse_ppm("-0 ppm"), 0.0);             // no sign on zero, so not "negative"
    EXPECT_FALSE(std::signbit(*parse_ppm("-0 ppm", true)));
    EXPECT_NE(error_of(parse_ppm("-40 ppm")).find("negative drift '-40 ppm' is not allowed"), std::string::npos);
}

TEST(ParsePpm, Errors) {
    EXPECT_NE(error_of(parse_ppm("40")).find("missing unit in '40' (expected ppm)"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("40 ppb")).find("unknown unit 'ppb'"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("40 %")).find("unknown unit '%'"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("")).find("empty value"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("ppm")).find("not a number"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("1e3 ppm")).find("unknown unit 'e3 ppm'"), std::string::npos);
    // A drift of 100 % or more would stop or reverse the clock.
    EXPECT_NE(error_of(parse_ppm("1000000 ppm")).find("too large"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm("-1000000 ppm", true)).find("too large"), std::string::npos);
    EXPECT_NE(error_of(parse_ppm(std::string(400, '9') + " ppm")).find("too large"), std::string::npos);
}

TEST(FormatPpm, ShortestExactDecimal) {
    EXPECT_EQ(format_ppm(0), "0 ppm");
    EXPECT_EQ(format_ppm(50), "50 ppm");
    EXPECT_EQ(format_ppm(-12.5), "-12.5 ppm");
    EXPECT_EQ(format_ppm(0.1), "0.1 ppm");
    EXPECT_EQ(format_ppm(999999.999), "999999.999 ppm");
    EXPECT_NE(format_ppm(1e-20).find("e-20 ppm"), std::string::npos);   // exponent only when 15 decimals do not do
}

// --- integers ---------------------------------------------------------------

TEST(ParseInteger, DecimalAndHex) {
    EXPECT_EQ(*parse_integer("100"), 100u);
    EXPECT_EQ(*parse_integer("0"), 0u);
    EXPECT_EQ(*parse_integer("0x03040506"), 0x03040506u);
    EXPECT_EQ(*parse_integer("0xFFFFFFFF"), 0xffffffffu);
    EXPECT_EQ(*parse_integer("0XaB"), 0xabu);
    EXPECT_EQ(*parse_integer("18446744073709551615"), std::numeric_limits<std::uint64_t>::max());
    EXPECT_EQ(*parse_integer("0xffffffffffffffff"), std::numeric_limits<std::uint64_t>::max());
    EXPECT_EQ(*parse_integer(" 7 "), 7u);
}

TEST(ParseInteger, Errors) {
    EXPECT_NE(error_of(parse_integer("")).find("empty"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("-1")).find("negative"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("12a")).find("not an integer"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("1.5")).find("not an integer"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("0x")).find("not an integer"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("0xg1")).find("not an integer"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("10 ms")).find("not an integer"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("18446744073709551616")).find("too large"), std::string::npos);
    EXPECT_NE(error_of(parse_integer("0x10000000000000000")).find("too large"), std::string::npos);
}

// --- formatting (used in messages) --------------------------------------------

TEST(FormatTime, ShortAndExact) {
    EXPECT_EQ(format_time(995'120'000), "995.12 us");
    EXPECT_EQ(format_time(0), "0 s");
    EXPECT_EQ(format_time(100'000), "100 ns");
    EXPECT_EQ(format_time(10 * ps_per_ms), "10 ms");
    EXPECT_EQ(format_time(100 * ps_per_s), "100 s");
    EXPECT_EQ(format_time(1), "1 ps");
    EXPECT_EQ(format_time(1'234'567), "1234.567 ns");
    EXPECT_EQ(format_time(1'500), "1.5 ns");
    EXPECT_EQ(format_time(-5'000'000), "-5 us");
    // Round trip through the parser.
    for (ps_t t : {ps_t{1}, ps_t{999}, ps_t{123'456'789}, ps_t{5'760'000}, ps_t{7 * ps_per_s + 1}})
        EXPECT_EQ(*parse_time(format_time(t)), t) << format_time(t);
}

} // namespace
} // namespace tte::cosim
