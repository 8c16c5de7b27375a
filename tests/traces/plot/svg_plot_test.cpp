// svg_plot: well-formed standalone SVG, escaping, nice ticks, decimation, robustness.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <cstring>
#include <algorithm>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/test_paths.h"
#include "traces/plot/svg_plot.h"

namespace tte::plot {
namespace {

// A strict little XML checker, independent of the writer (hand-written: std::regex recurses
// per character and overflows the stack on long path data): one root element, every tag
// closed in order, attribute values quoted, no raw '<' or '&' outside entity references in
// text or attributes. Returns "" when well-formed, else what is wrong; counts element names.
bool entities_ok(const std::string& t) {
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (t[i] == '<') return false;
        if (t[i] != '&') continue;
        bool known = false;
        for (const char* e : {"&amp;", "&lt;", "&gt;", "&quot;", "&apos;"})
            if (t.compare(i, std::strlen(e), e) == 0) known = true;
        if (!known) return false;
    }
    return true;
}

bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; }

// Attributes: ( space+ name="value" )* space*
std::string check_attributes(const std::string& a, const std::string& element) {
    std::size_t i = 0;
    while (i < a.size()) {
        if (!std::isspace(static_cast<unsigned char>(a[i]))) return "attributes of <" + element + "> not separated";
        while (i < a.size() && std::isspace(static_cast<unsigned char>(a[i]))) ++i;
        if (i == a.size()) break;
        std::size_t n0 = i;
        while (i < a.size() && name_char(a[i])) ++i;
        if (i == n0 || a.compare(i, 2, "=\"") != 0) return "bad attribute in <" + element + ">: " + a.substr(n0, 20);
        i += 2;
        std::size_t close = a.find('"', i);
        if (close == std::string::npos) return "unterminated attribute value in <" + element + ">";
        if (!entities_ok(a.substr(i, close - i))) return "bad attribute value in <" + element + ">";
        i = close + 1;
    }
    return "";
}

std::string check_xml(const std::string& s, std::map<std::string, int>* counts = nullptr) {
    std::vector<std::string> stack;
    int roots = 0;
    if (s.rfind("<?xml version=\"1.0\"", 0) != 0) return "no XML declaration";
    std::size_t i = s.find("?>");
    if (i == std::string::npos) return "unterminated declaration";
    i += 2;
    while (i < s.size()) {
        std::size_t lt = s.find('<', i);
        std::string txt = s.substr(i, lt == std::string::npos ? std::string::npos : lt - i);
        if (!entities_ok(txt)) return "bad text: " + txt;
        if (stack.empty() && txt.find_first_not_of(" \n\t\r") != std::string::npos) return "text outside root";
        if (lt == std::string::npos) break;
        std::size_t gt = s.find('>', lt);
        if (gt == std::string::npos) return "unterminated tag";
        std::string tag = s.substr(lt + 1, gt - lt - 1);
        i = gt + 1;
        if (tag.empty()) return "empty tag";
        if (tag[0] == '/') {
            if (stack.empty() || stack.back() != tag.substr(1)) return "mismatched </" + tag.substr(1) + ">";
            stack.pop_back();
            continue;
        }
        bool self_closing = tag.back() == '/';
        if (self_closing) tag.pop_back();
        std::size_t n = 0;
        while (n < tag.size() && name_char(tag[n])) ++n;
        std::string name = tag.substr(0, n);
        if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return "bad element name in <" + tag + ">";
        if (auto why = check_attributes(tag.substr(n), name); !why.empty()) return why;
        if (counts) ++(*counts)[name];
        if (stack.empty()) ++roots;
        if (!self_closing) stack.push_back(name);
    }
    if (!stack.empty()) return "unclosed <" + stack.back() + ">";
    if (roots != 1) return "root elements: " + std::to_string(roots);
    return "";
}

// The numbers of a path's M/L commands ("M1.00,2.00 L3.00,4.00"): the y values.
std::vector<double> path_ys(const std::string& d) {
    std::vector<double> ys;
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (d[i] != 'M' && d[i] != 'L') continue;
        std::size_t comma = d.find(',', i);
        if (comma == std::string::npos) break;
        ys.push_back(std::strtod(d.c_str() + comma + 1, nullptr));
    }
    return ys;
}

// The d attribute of the first <path>.
std::string first_path(const std::string& svg) {
    std::size_t p = svg.find("<path d=\"");
    if (p == std::string::npos) return "";
    p += 9;
    return svg.substr(p, svg.find('"', p) - p);
}

TEST(SvgPlot, CheckerRejectsBrokenXml) {   // the checker itself can fail
    std::string head = "<?xml version=\"1.0\"?>\n";
    EXPECT_EQ(check_xml(head + "<svg><g></g></svg>"), "");
    EXPECT_NE(check_xml(head + "<svg><g></svg>"), "");
    EXPECT_NE(check_xml(head + "<svg><text>a<b</text></svg>"), "");
    EXPECT_NE(check_xml(head + "<svg><text>a & b</text></svg>"), "");
    EXPECT_NE(check_xml(head + "<svg x=1></svg>"), "");
    EXPECT_NE(check_xml(head + "<svg></svg><svg></svg>"), "");
}

chart sample() {
    chart c;
    c.title = "TT delay vs frame size";
    c.x.label = "frame size [B]";
    c.y.label = "delay [us]";
    series a;
    a.label = "simulated";
    a.x = {64, 123, 124, 500, 1518};
    a.y = {60, 70, 160, 200, 280};
    series b;
    b.label = "measured";
    b.style = series::style::points;
    b.x = {64, 500, 1518};
    b.y = {62, 205, 282};
    series s;
    s.label = "profile";
    s.style = series::style::steps;
    s.dashed = true;
    s.x = {64, 124, 1518};
    s.y = {40, 130, 130};
    c.series = {a, b, s};
    c.markers.push_back({marker::vertical, 123.5, "123|124 B"});
    c.markers.push_back({marker::horizontal, 250, "bound"});
    return c;
}

TEST(SvgPlot, WellFormedStandaloneSvg11) {
    std::map<std::string, int> n;
    std::string svg = to_svg(sample());
    ASSERT_EQ(check_xml(svg, &n), "") << svg;
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"900\" height=\"500\""),
              std::string::npos);
    EXPECT_EQ(n["svg"], 1);
    // line + steps series, each one path; 3 measured points + 1 legend circle.
    EXPECT_EQ(n["path"], 2);
    EXPECT_EQ(n["circle"], 4);
    EXPECT_NE(svg.find("stroke-dasharray=\"6,4\""), std::string::npos);   // the dashed series
    // Legend entries and marker labels are text.
    for (const char* t : {">simulated<", ">measured<", ">profile<", ">123|124 B<", ">bound<", ">frame size [B]<"})
        EXPECT_NE(svg.find(t), std::string::npos) << t;
    // Steps hold y until the next x: H then V.
    EXPECT_NE(svg.find(" H"), std::string::npos);
    EXPECT_NE(svg.find(" V"), std::string::npos);
}

TEST(SvgPlot, EscapesTextAndColours) {
    chart c;
    c.title = "a<b & \"c\" 'd'";
    series s;
    s.label = "x>y&z\x01";
    s.color = "red\" onload=\"alert(1)";
    s.x = {1, 2};
    s.y = {1, 2};
    c.series = {s};
    std::string svg = to_svg(c);
    ASSERT_EQ(check_xml(svg), "") << svg;
    EXPECT_NE(svg.find("a&lt;b &amp; &quot;c&quot; &apos;d&apos;"), std::string::npos);
    EXPECT_NE(svg.find("x&gt;y&amp;z?"), std::string::npos);
    EXPECT_EQ(svg.find("onload=\""), std::string::npos);
    EXPECT_EQ(xml_escape("<&>\"'"), "&lt;&amp;&gt;&quot;&apos;");
}

TEST(SvgPlot, NiceTicksForKnownRanges) {
    // 0..9.3 in at most 5 intervals: step 1 needs 10, step 2 needs ceil(4.65) = 5.
    tick_set t = nice_ticks(0, 9.3, 5);
    EXPECT_DOUBLE_EQ(t.step, 2);
    EXPECT_DOUBLE_EQ(t.lo, 0);
    EXPECT_DOUBLE_EQ(t.hi, 10);
    EXPECT_EQ(t.values, (std::vector<double>{0, 2, 4, 6, 8, 10}));
    // -0.37..0.81 in at most 6: 0.1 -> 13, 0.2 -> 7, 0.5 -> 3 intervals.
    t = nice_ticks(-0.37, 0.81, 6);
    EXPECT_DOUBLE_EQ(t.step, 0.5);
    EXPECT_EQ(t.values, (std::vector<double>{-0.5, 0, 0.5, 1}));
    std::vector<std::string> labels;
    for (double v : t.values) labels.push_back(format_tick(v, t.step));
    EXPECT_EQ(labels, (std::vector<std::string>{"-0.5", "0.0", "0.5", "1.0"}));
    // 64..1518 B in at most 10: 100 -> ceil(15.18) - floor(0.64) = 16, 200 -> 8.
    t = nice_ticks(64, 1518, 10);
    EXPECT_DOUBLE_EQ(t.step, 200);
    EXPECT_DOUBLE_EQ(t.lo, 0);
    EXPECT_DOUBLE_EQ(t.hi, 1600);
    EXPECT_EQ(t.values.size(), 9u);
    // Explicit limits are kept; only the ticks inside are listed.
    t = nice_ticks(64, 1518, 10, false, false);
    EXPECT_DOUBLE_EQ(t.lo, 64);
    EXPECT_DOUBLE_EQ(t.hi, 1518);
    EXPECT_EQ(t.values, (std::vector<double>{200, 400, 600, 800, 1000, 1200, 1400}));
    // 0.1 + 0.2 style values come out exact: k * step.
    t = nice_ticks(0, 0.3, 3);
    EXPECT_EQ(format_tick(t.values[3], t.step), "0.3");
    EXPECT_EQ(format_tick(0.25, 0.05), "0.25");
    // A degenerate range is widened by 10 % (5 -> 4.5..5.5), then made nice.
    t = nice_ticks(5, 5, 4);
    EXPECT_LE(t.lo, 4.5);
    EXPECT_GE(t.hi, 5.5);
    EXPECT_DOUBLE_EQ(t.step, 0.5);
    // Exponent notation only for huge values or tiny steps.
    EXPECT_EQ(format_tick(2.5e8, 5e7), "2.5e+08");
    EXPECT_EQ(format_tick(1e-7, 1e-7), "1e-07");
    EXPECT_EQ(format_tick(-1e-12, 0.5), "0.0");   // never "-0.0"
}

TEST(SvgPlot, LogTicksAreDecades) {
    tick_set t = log_ticks(3, 4000);
    EXPECT_DOUBLE_EQ(t.lo, 1);
    EXPECT_DOUBLE_EQ(t.hi, 10000);
    ASSERT_EQ(t.values.size(), 5u);
    for (std::size_t i = 0; i < 5; ++i) EXPECT_NEAR(t.values[i], std::pow(10.0, double(i)), 1e-9);
    // One decade: 1, 2, 5 multiples.
    t = log_ticks(2, 9, false, false);
    EXPECT_EQ(t.values, (std::vector<double>{2, 5}));
    t = log_ticks(2, 9);
    EXPECT_EQ(t.values, (std::vector<double>{1, 2, 5, 10}));
    EXPECT_THROW(log_ticks(0, 10), std::invalid_argument);

    chart c;
    c.y.log = true;
    series s;
    s.x = {1, 2, 3, 4};
    s.y = {10, -1, 0, 1000};   // non-positive values are not drawn on a log axis
    c.series = {s};
    std::string svg = to_svg(c);
    EXPECT_EQ(check_xml(svg), "");
    EXPECT_NE(svg.find(">1000<"), std::string::npos);
    c.y.min = 0;
    EXPECT_THROW(to_svg(c), std::invalid_argument);
}

TEST(SvgPlot, DecimationKeepsTheExtremes) {
    const std::size_t n = 100000;
    std::vector<double> x(n), y(n);
    for (std::size_t i = 0; i < n; ++i) {
        x[i] = double(i);
        y[i] = std::sin(double(i) * 0.01);
    }
    y[54321] = 1000;    // a one-sample peak
    y[77777] = -1000;   // and dip
    std::vector<std::size_t> keep = decimate(x, y, 0, double(n), 800);
    EXPECT_LE(keep.size(), 4u * 801u);
    EXPECT_GE(keep.size(), 800u);
    EXPECT_TRUE(std::is_sorted(keep.begin(), keep.end()));
    EXPECT_NE(std::find(keep.begin(), keep.end(), 54321u), keep.end());
    EXPECT_NE(std::find(keep.begin(), keep.end(), 77777u), keep.end());
    EXPECT_EQ(keep.front(), 0u);
    EXPECT_EQ(keep.back(), n - 1);
    // Small series are kept whole.
    std::vector<double> sx = {0, 1, 2}, sy = {3, 4, 5};
    EXPECT_EQ(decimate(sx, sy, 0, 2, 800).size(), 3u);

    // In the SVG the peak reaches the top of the plot (y range is 0..1000 after widening to
    // the nice tick 1000, so the peak maps to the plot's top edge) and the file stays small.
    chart c;
    series s;
    s.label = "big";
    s.x = x;
    s.y = y;
    c.series = {s};
    std::string svg = to_svg(c);
    EXPECT_EQ(check_xml(svg), "");
    EXPECT_LT(svg.size(), 150000u);
    std::vector<double> ys = path_ys(first_path(svg));
    ASSERT_FALSE(ys.empty());
    double min_py = *std::min_element(ys.begin(), ys.end()), max_py = *std::max_element(ys.begin(), ys.end());
    // No title: top margin 20; height 500 - 20 - (50 + 18 legend row) = 412 plot pixels.
    EXPECT_DOUBLE_EQ(min_py, 20.0);
    EXPECT_DOUBLE_EQ(max_py, 432.0);
}

TEST(SvgPlot, NaNBreaksTheLine) {
    chart c;
    series s;
    double nan = std::numeric_limits<double>::quiet_NaN();
    s.x = {0, 1, 2, 3, 4};
    s.y = {0, 1, nan, 3, std::numeric_limits<double>::infinity()};
    c.series = {s};
    std::string svg = to_svg(c);
    ASSERT_EQ(check_xml(svg), "");
    std::string d = first_path(svg);
    EXPECT_EQ(std::count(d.begin(), d.end(), 'M'), 2);   // two pieces: {0,1} and {3}
    EXPECT_EQ(std::count(d.begin(), d.end(), 'L'), 1);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
}

TEST(SvgPlot, DegenerateChartsRender) {
    chart empty;
    EXPECT_EQ(check_xml(to_svg(empty)), "");
    chart c;
    c.series.push_back(series{});                         // empty series
    series one;
    one.label = "single";
    one.x = {5};
    one.y = {7};
    c.series.push_back(one);
    series nans;
    nans.x = {std::nan(""), 1};
    nans.y = {1, std::nan("")};
    nans.style = series::style::points;
    c.series.push_back(nans);
    c.markers.push_back({marker::vertical, std::nan(""), "ignored"});
    std::string svg = to_svg(c);
    EXPECT_EQ(check_xml(svg), "");
    EXPECT_EQ(svg.find("ignored"), std::string::npos);
    // The single point (5, 7) gets a range around it: 4.5..5.5 and 6.3..7.7 widened to ticks.
    EXPECT_NE(svg.find(">5.0<"), std::string::npos);
    EXPECT_NE(svg.find(">7.0<"), std::string::npos);
}

TEST(SvgPlot, ExplicitLimitsClipAndKeepRange) {
    chart c = sample();
    c.y.min = 0;
    c.y.max = 100;   // data above 100 are clipped, not rescaled
    std::string svg = to_svg(c);
    EXPECT_EQ(check_xml(svg), "");
    EXPECT_NE(svg.find("clip-path=\"url(#plot-area)\""), std::string::npos);
    EXPECT_NE(svg.find(">100<"), std::string::npos);
    EXPECT_EQ(svg.find(">120<"), std::string::npos);
}

TEST(SvgPlot, DeterministicOutput) {
    EXPECT_EQ(to_svg(sample()), to_svg(sample()));
    chart c = sample();
    c.series[0].y[4] = 281;
    EXPECT_NE(to_svg(sample()), to_svg(c));
}

TEST(SvgPlot, BadInputIsNamed) {
    chart c;
    c.title = "fig";
    series s;
    s.label = "bad";
    s.x = {1, 2};
    s.y = {1};
    c.series = {s};
    try {
        to_svg(c);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("'bad'"), std::string::npos) << e.what();
    }
    chart tiny;
    tiny.width = 50;
    EXPECT_THROW(to_svg(tiny), std::invalid_argument);
}

TEST(SvgPlot, WriteSvgNamesTheFile) {
    std::string dir = tte::test::scratch_dir("svg_plot");
    std::string path = dir + "/c.svg";
    write_svg(sample(), path);
    std::ifstream f(path, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    EXPECT_EQ(ss.str(), to_svg(sample()));
    std::string bad = dir + "/no/such/dir/c.svg";
    try {
        write_svg(sample(), bad);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace tte::plot
