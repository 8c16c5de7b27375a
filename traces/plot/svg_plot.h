#pragma once
// A small, dependency-free chart writer: line / point / step series on linear or log axes,
// vertical and horizontal markers, a legend, rendered as one standalone SVG 1.1 document.
//
//   tte::plot::chart c;
//   c.title = "TT delay vs frame size";
//   c.x = {"frame size [B]"};
//   c.y = {"delay [µs]", 0.0};                       // y from 0, upper end from the data
//   c.series.push_back({"measured", sizes, means, tte::plot::series::style::points});
//   c.markers.push_back({tte::plot::marker::vertical, 123.5, "123|124 B"});
//   tte::plot::write_svg(c, "out/fig6.svg");
//
// Guarantees:
//  - Deterministic: the same chart gives byte-identical text (fixed "%.2f" coordinates, tick
//    labels formatted from the tick step, no locale, no time stamps, no random ids).
//  - Robust: empty charts, empty series, a single point, all-equal values, NaN and ±inf (not
//    drawn; a line is broken at such a point) and, on a log axis, values <= 0 (not drawn) are
//    all rendered without error. Points outside explicit axis limits are clipped.
//  - Text (title, labels, legend) and colours are XML-escaped; control characters that XML 1.0
//    forbids are replaced by '?'.
//  - Large series are decimated per pixel column: of each run of consecutive points falling in
//    the same column the first, the minimum, the maximum and the last are kept, so peaks and
//    dips survive while the output stays O(plot width) per series.
// Errors: x and y of different lengths, a size too small to draw, or an explicit non-positive
// limit on a log axis throw std::invalid_argument naming the chart/series.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace tte::plot {

struct series {
    std::string label;                // "" = not in the legend
    std::vector<double> x, y;         // same length
    enum class style { line, points, steps } style = style::line;   // steps: y holds until next x
    std::string color;                // any SVG colour; "" = the next palette colour
    bool dashed = false;
};

struct marker {
    enum { vertical, horizontal } dir = vertical;   // vertical: a line at x = at
    double at = 0;
    std::string label;
};

struct axis {
    std::string label;
    std::optional<double> min, max;   // unset: from the data, widened to the next tick
    bool log = false;                 // base-10 log scale (decade ticks)
};

struct chart {
    std::string title;
    axis x, y;
    std::vector<tte::plot::series> series;   // qualified: the member hides the type
    std::vector<marker> markers;
    int width = 900, height = 500;    // pixels; at least 200 x 150
};

// Builders for the common cases (aggregate initialisation leaves later members out).
inline axis make_axis(std::string label, std::optional<double> min = {}, std::optional<double> max = {}) {
    axis a;
    a.label = std::move(label);
    a.min = min;
    a.max = max;
    return a;
}
inline tte::plot::series make_series(std::string label, std::vector<double> x = {}, std::vector<double> y = {}) {
    tte::plot::series s;
    s.label = std::move(label);
    s.x = std::move(x);
    s.y = std::move(y);
    return s;
}

std::string to_svg(const chart& c);
// Throws std::runtime_error naming the file when it cannot be written.
void write_svg(const chart& c, const std::string& path);

// ---- building blocks, public so that callers and tests can rely on the same numbers --------

struct tick_set {
    double lo = 0, hi = 1;            // axis range (widened to the outer ticks where allowed)
    double step = 0;                  // linear: the tick step; log: 0
    std::vector<double> values;       // tick positions, ascending, all within [lo, hi]
};

// Linear ticks: the smallest step of the form {1, 2, 5} × 10^n giving at most max_intervals
// intervals between the outer ticks floor(lo/step)·step and ceil(hi/step)·step. With widen
// (no explicit limit) lo/hi become those outer ticks; otherwise they stay and only ticks inside
// are listed. Ticks are k·step for integer k (no accumulated error; −0 printed as 0).
// lo == hi is widened first (±10 % of |lo|, or ±1 around 0).
tick_set nice_ticks(double lo, double hi, int max_intervals, bool widen_lo = true,
                    bool widen_hi = true);
// Log ticks (lo > 0): every power of ten in [lo, hi]; with widening the range goes out to
// the enclosing powers of ten. If that gives fewer than 3 ticks, 2× and 5× ticks are added.
tick_set log_ticks(double lo, double hi, bool widen_lo = true, bool widen_hi = true);
// The tick label: fixed notation with as many decimals as the step needs ("0.5", "10",
// "0.25"); exponent notation ("1e-07", "2.5e+08") when |v| >= 1e7 or the step < 1e-5.
std::string format_tick(double v, double step);

// Indices of the points kept when drawing x/y into `columns` pixel columns across [x_lo, x_hi]
// (ascending). Keeps every point when n <= 4 × columns; otherwise first/min/max/last of each run
// of consecutive finite points in one column, and every non-finite point (the line breaks).
std::vector<std::size_t> decimate(const std::vector<double>& x, const std::vector<double>& y,
                                  double x_lo, double x_hi, int columns, bool x_log = false);

std::string xml_escape(const std::string& s);

} // namespace tte::plot
