#include "traces/plot/svg_plot.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace tte::plot {
namespace {

// Okabe–Ito: distinguishable with the common colour-vision deficiencies.
constexpr std::array<const char*, 8> palette = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                "#E69F00", "#56B4E9", "#000000", "#F0E442"};
constexpr int font_px = 12;
constexpr double char_px = 7.0;   // estimated advance of one character at font_px (no metrics)

// Coordinates: two decimals, and never "-0.00".
std::string num(double v) {
    if (std::fabs(v) < 0.005) v = 0;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

bool usable(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

struct mapping {
    double lo, hi;        // data range
    double p0, p1;        // pixel range (p1 may be < p0 for the y axis)
    bool log;
    double operator()(double v) const {
        double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
        double t = ((log ? std::log10(v) : v) - a) / (b - a);
        return p0 + t * (p1 - p0);
    }
};

// Data range of one axis over every drawable value (and the markers on that axis).
void data_range(const chart& c, bool for_x, double& lo, double& hi, bool& any) {
    const axis& ax = for_x ? c.x : c.y;
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    any = false;
    for (const auto& s : c.series) {
        for (std::size_t i = 0; i < s.x.size(); ++i) {
            if (!usable(s.x[i], c.x.log) || !usable(s.y[i], c.y.log)) continue;
            double v = for_x ? s.x[i] : s.y[i];
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            any = true;
        }
    }
    for (const auto& m : c.markers) {
        bool on_this_axis = (m.dir == marker::vertical) == for_x;
        if (!on_this_axis || !usable(m.at, ax.log)) continue;
        lo = std::min(lo, m.at);
        hi = std::max(hi, m.at);
        any = true;
    }
}

tick_set axis_ticks(const chart& c, bool for_x, int max_intervals) {
    const axis& ax = for_x ? c.x : c.y;
    double lo, hi;
    bool any;
    data_range(c, for_x, lo, hi, any);
    if (!any) {
        lo = ax.log ? 1 : 0;
        hi = ax.log ? 10 : 1;
    }
    if (ax.min) lo = *ax.min;
    if (ax.max) hi = *ax.max;
    if (ax.min && !ax.max && hi < lo) hi = lo;   // data entirely below the explicit minimum
    if (ax.max && !ax.min && lo > hi) lo = hi;
    if (ax.log) return log_ticks(lo, hi, !ax.min, !ax.max);
    return nice_ticks(lo, hi, max_intervals, !ax.min, !ax.max);
}

void text(std::string& out, double x, double y, const std::string& s, const char* anchor,
          const char* extra = "") {
    out += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" text-anchor=\"" + anchor + "\"" +
           extra + ">" + xml_escape(s) + "</text>\n";
}

std::string series_path(const series& s, const std::vector<std::size_t>& keep, const mapping& mx,
                        const mapping& my) {
    std::string d;
    bool pen_down = false;
    for (std::size_t i : keep) {
        if (!usable(s.x[i], mx.log) || !usable(s.y[i], my.log)) {
            pen_down = false;   // a gap in the line
            continue;
        }
        double px = mx(s.x[i]), py = my(s.y[i]);
        if (!pen_down) {
            d += (d.empty() ? "M" : " M") + num(px) + "," + num(py);
            pen_down = true;
        } else if (s.style == series::style::steps) {
            d += " H" + num(px) + " V" + num(py);
        } else {
            d += " L" + num(px) + "," + num(py);
        }
    }
    return d;
}

} // namespace

std::string xml_escape(const std::string& s) {
    std::string out;
    out.reserve(s.size());
    for (char ch : s) {
        unsigned char u = static_cast<unsigned char>(ch);
        switch (ch) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&apos;"; break;
        default:
            if (u < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out += '?';
            else out += ch;
        }
    }
    return out;
}

tick_set nice_ticks(double lo, double hi, int max_intervals, bool widen_lo, bool widen_hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("nice_ticks: non-finite range");
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) {
        double d = lo == 0 ? 1 : std::fabs(lo) * 0.1;
        lo -= d;
        hi += d;
        widen_lo = widen_hi = true;
    }
    max_intervals = std::max(1, max_intervals);
    // Smallest {1,2,5}·10^n with at most max_intervals intervals: start one decade below the
    // raw step and walk up (a few iterations at most).
    double raw = (hi - lo) / max_intervals;
    double step = std::pow(10.0, std::floor(std::log10(raw)) - 1);
    static constexpr double mult[] = {1, 2, 5};
    long long k_lo = 0, k_hi = 0;
    bool found = false;
    for (int guard = 0; guard < 64 && !found; ++guard) {
        double s = step * mult[guard % 3] * std::pow(10.0, guard / 3);
        double a = std::floor(lo / s + 1e-9), b = std::ceil(hi / s - 1e-9);
        if (std::fabs(a) > 1e15 || std::fabs(b) > 1e15) continue;   // range tiny next to |lo|
        k_lo = static_cast<long long>(a);
        k_hi = static_cast<long long>(b);
        if (k_hi - k_lo <= max_intervals) {
            step = s;
            found = true;
        }
    }
    tick_set t;
    if (!found) {   // no representable nice step (e.g. 1e300 wide): just the two ends
        t.lo = lo;
        t.hi = hi;
        t.values = {lo, hi};
        return t;
    }
    t.step = step;
    t.lo = widen_lo ? k_lo * step : lo;
    t.hi = widen_hi ? k_hi * step : hi;
    for (long long k = k_lo; k <= k_hi; ++k) {
        double v = k == 0 ? 0.0 : k * step;
        // Keep ticks inside the (possibly explicit) range, allowing for rounding.
        double eps = step * 1e-9;
        if (v < t.lo - eps || v > t.hi + eps) continue;
        t.values.push_back(v);
    }
    return t;
}

tick_set log_ticks(double lo, double hi, bool widen_lo, bool widen_hi) {
    if (!(lo > 0) || !(hi > 0) || !std::isfinite(lo) || !std::isfinite(hi))
        throw std::invalid_argument("log_ticks: the range must be positive and finite");
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) {
        lo /= 10;
        hi *= 10;
    }
    int e_lo = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    int e_hi = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    tick_set t;
    t.lo = widen_lo ? std::pow(10.0, e_lo) : lo;
    t.hi = widen_hi ? std::pow(10.0, e_hi) : hi;
    auto inside = [&](double v) { return v >= t.lo * (1 - 1e-9) && v <= t.hi * (1 + 1e-9); };
    for (int e = e_lo; e <= e_hi; ++e)
        if (double v = std::pow(10.0, e); inside(v)) t.values.push_back(v);
    if (t.values.size() < 3) {
        t.values.clear();
        for (int e = e_lo - 1; e <= e_hi; ++e)
            for (double m : {1.0, 2.0, 5.0})
                if (double v = m * std::pow(10.0, e); inside(v)) t.values.push_back(v);
    }
    return t;
}

std::string format_tick(double v, double step) {
    char buf[48];
    if (v == 0 || std::fabs(v) < std::fabs(step) * 1e-9) v = 0;   // never "-0"
    bool exponent = std::fabs(v) >= 1e7 || (step > 0 && step < 1e-5) ||
                    (step == 0 && v != 0 && (std::fabs(v) < 1e-5 || std::fabs(v) >= 1e7));
    if (exponent) {
        std::snprintf(buf, sizeof buf, "%.3g", v);
        return buf;
    }
    int decimals = 0;
    if (step > 0) {
        // The number of decimals of the step itself: 0.5 -> 1, 0.25 -> 2, 20 -> 0.
        for (decimals = 0; decimals < 10; ++decimals) {
            double scaled = step * std::pow(10.0, decimals);
            if (std::fabs(scaled - std::round(scaled)) < 1e-6 * scaled) break;
        }
    } else {
        // Log ticks: as many decimals as the value needs (0.001, 0.02, 50).
        for (decimals = 0; decimals < 10; ++decimals) {
            double scaled = std::fabs(v) * std::pow(10.0, decimals);
            if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
        }
    }
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

std::vector<std::size_t> decimate(const std::vector<double>& x, const std::vector<double>& y,
                                  double x_lo, double x_hi, int columns, bool x_log) {
    std::size_t n = std::min(x.size(), y.size());
    std::vector<std::size_t> keep;
    if (columns < 1 || n <= 4 * static_cast<std::size_t>(columns)) {
        keep.resize(n);
        for (std::size_t i = 0; i < n; ++i) keep[i] = i;
        return keep;
    }
    mapping m{x_lo, x_hi, 0.0, static_cast<double>(columns), x_log};
    auto column_of = [&](double v) {
        double p = std::floor(m(v));
        // Everything left/right of the range shares one column each: still drawn (clipped),
        // so lines crossing the border keep their direction.
        return static_cast<long>(std::clamp(p, -1.0, static_cast<double>(columns)));
    };
    bool open = false;
    long col = 0;
    std::size_t first = 0, lo = 0, hi = 0, last = 0;
    auto flush = [&] {
        if (!open) return;
        std::array<std::size_t, 4> idx{first, lo, hi, last};
        std::sort(idx.begin(), idx.end());
        for (std::size_t k = 0; k < idx.size(); ++k)
            if (k == 0 || idx[k] != idx[k - 1]) keep.push_back(idx[k]);
        open = false;
    };
    auto gap = [&](std::size_t i) {
        return !std::isfinite(x[i]) || !std::isfinite(y[i]) || (x_log && !(x[i] > 0));
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (gap(i)) {
            flush();
            if (keep.empty() || !gap(keep.back())) keep.push_back(i);   // one break per gap
            continue;
        }
        long c = column_of(x[i]);
        if (open && c != col) flush();
        if (!open) {
            open = true;
            col = c;
            first = lo = hi = last = i;
            continue;
        }
        if (y[i] < y[lo]) lo = i;
        if (y[i] > y[hi]) hi = i;
        last = i;
    }
    flush();
    return keep;
}

std::string to_svg(const chart& c) {
    if (c.width < 200 || c.height < 150)
        throw std::invalid_argument("chart '" + c.title + "': size " + std::to_string(c.width) + "x" +
                                    std::to_string(c.height) + " is below the minimum 200x150");
    for (const auto& s : c.series)
        if (s.x.size() != s.y.size())
            throw std::invalid_argument("chart '" + c.title + "', series '" + s.label + "': " +
                                        std::to_string(s.x.size()) + " x values but " +
                                        std::to_string(s.y.size()) + " y values");
    for (const axis* a : {&c.x, &c.y})
        if (a->log && ((a->min && !(*a->min > 0)) || (a->max && !(*a->max > 0))))
            throw std::invalid_argument("chart '" + c.title + "', axis '" + a->label +
                                        "': a log axis needs positive limits");

    // Legend layout: entries in rows under the plot, wrapped at the chart width.
    struct entry { std::size_t series; double x; int row; };
    std::vector<entry> legend;
    const double legend_left = 70;
    {
        double x = legend_left;
        int row = 0;
        for (std::size_t i = 0; i < c.series.size(); ++i) {
            if (c.series[i].label.empty()) continue;
            double w = 30 + char_px * static_cast<double>(c.series[i].label.size()) + 20;
            if (x + w > c.width - 10 && x > legend_left) {
                ++row;
                x = legend_left;
            }
            legend.push_back({i, x, row});
            x += w;
        }
    }
    int legend_rows = legend.empty() ? 0 : legend.back().row + 1;

    const double left = 70, right = 25;
    const double top = c.title.empty() ? 20 : 40;
    const double bottom = 50 + 18.0 * legend_rows;
    const double pw = c.width - left - right, ph = c.height - top - bottom;
    if (ph < 40)
        throw std::invalid_argument("chart '" + c.title + "': too many legend entries for height " +
                                    std::to_string(c.height));

    tick_set tx = axis_ticks(c, true, std::clamp(static_cast<int>(pw / 70), 2, 10));
    tick_set ty = axis_ticks(c, false, std::clamp(static_cast<int>(ph / 45), 2, 10));
    mapping mx{tx.lo, tx.hi, left, left + pw, c.x.log};
    mapping my{ty.lo, ty.hi, top + ph, top, c.y.log};

    std::string o;
    o.reserve(8192);
    o += "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + std::to_string(c.width) +
         "\" height=\"" + std::to_string(c.height) + "\" viewBox=\"0 0 " + std::to_string(c.width) + " " +
         std::to_string(c.height) + "\" font-family=\"sans-serif\" font-size=\"" +
         std::to_string(font_px) + "\">\n";
    o += "<title>" + xml_escape(c.title) + "</title>\n";
    o += "<rect x=\"0\" y=\"0\" width=\"" + std::to_string(c.width) + "\" height=\"" +
         std::to_string(c.height) + "\" fill=\"white\"/>\n";
    o += "<defs><clipPath id=\"plot-area\"><rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" +
         num(pw) + "\" height=\"" + num(ph) + "\"/></clipPath></defs>\n";
    if (!c.title.empty()) text(o, c.width / 2.0, 24, c.title, "middle", " font-size=\"15\"");

    // Grid and tick labels.
    o += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
    for (double v : tx.values)
        o += "<line x1=\"" + num(mx(v)) + "\" y1=\"" + num(top) + "\" x2=\"" + num(mx(v)) + "\" y2=\"" +
             num(top + ph) + "\"/>\n";
    for (double v : ty.values)
        o += "<line x1=\"" + num(left) + "\" y1=\"" + num(my(v)) + "\" x2=\"" + num(left + pw) + "\" y2=\"" +
             num(my(v)) + "\"/>\n";
    o += "</g>\n";
    o += "<rect x=\"" + num(left) + "\" y=\"" + num(top) + "\" width=\"" + num(pw) + "\" height=\"" + num(ph) +
         "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\"/>\n";
    o += "<g fill=\"black\">\n";
    for (double v : tx.values) text(o, mx(v), top + ph + 16, format_tick(v, tx.step), "middle");
    for (double v : ty.values) text(o, left - 6, my(v) + 4, format_tick(v, ty.step), "end");
    o += "</g>\n";
    if (!c.x.label.empty()) text(o, left + pw / 2, top + ph + 36, c.x.label, "middle");
    if (!c.y.label.empty()) {
        double yx = 18, yy = top + ph / 2;
        text(o, yx, yy, c.y.label, "middle",
             (" transform=\"rotate(-90 " + num(yx) + " " + num(yy) + ")\"").c_str());
    }

    // Series, clipped to the plot area.
    std::vector<std::string> colors(c.series.size());
    std::size_t next_palette = 0;
    for (std::size_t i = 0; i < c.series.size(); ++i)
        colors[i] = c.series[i].color.empty() ? palette[next_palette++ % palette.size()] : c.series[i].color;

    o += "<g clip-path=\"url(#plot-area)\">\n";
    for (std::size_t i = 0; i < c.series.size(); ++i) {
        const series& s = c.series[i];
        std::vector<std::size_t> keep = decimate(s.x, s.y, tx.lo, tx.hi, static_cast<int>(pw), c.x.log);
        std::string color = xml_escape(colors[i]);
        if (s.style == series::style::points) {
            o += "<g fill=\"" + color + "\" stroke=\"none\">\n";
            for (std::size_t k : keep) {
                if (!usable(s.x[k], c.x.log) || !usable(s.y[k], c.y.log)) continue;
                o += "<circle cx=\"" + num(mx(s.x[k])) + "\" cy=\"" + num(my(s.y[k])) + "\" r=\"2.5\"/>\n";
            }
            o += "</g>\n";
        } else {
            std::string d = series_path(s, keep, mx, my);
            if (d.empty()) continue;
            o += "<path d=\"" + d + "\" fill=\"none\" stroke=\"" + color + "\" stroke-width=\"1.5\"" +
                 (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
        }
    }
    // Markers.
    for (const auto& m : c.markers) {
        bool vertical = m.dir == marker::vertical;
        if (!usable(m.at, vertical ? c.x.log : c.y.log)) continue;
        if (vertical) {
            double px = mx(m.at);
            o += "<line x1=\"" + num(px) + "\" y1=\"" + num(top) + "\" x2=\"" + num(px) + "\" y2=\"" +
                 num(top + ph) + "\" stroke=\"#555555\" stroke-dasharray=\"3,3\"/>\n";
            if (!m.label.empty()) text(o, px + 4, top + 14, m.label, "start", " fill=\"#555555\"");
        } else {
            double py = my(m.at);
            o += "<line x1=\"" + num(left) + "\" y1=\"" + num(py) + "\" x2=\"" + num(left + pw) + "\" y2=\"" +
                 num(py) + "\" stroke=\"#555555\" stroke-dasharray=\"3,3\"/>\n";
            if (!m.label.empty()) text(o, left + pw - 4, py - 4, m.label, "end", " fill=\"#555555\"");
        }
    }
    o += "</g>\n";

    // Legend.
    for (const auto& e : legend) {
        const series& s = c.series[e.series];
        std::string color = xml_escape(colors[e.series]);
        double ly = top + ph + 50 + 18.0 * e.row;
        if (s.style == series::style::points) {
            o += "<circle cx=\"" + num(e.x + 12) + "\" cy=\"" + num(ly - 4) + "\" r=\"3\" fill=\"" + color + "\"/>\n";
        } else {
            o += "<line x1=\"" + num(e.x) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" + num(e.x + 24) + "\" y2=\"" +
                 num(ly - 4) + "\" stroke=\"" + color + "\" stroke-width=\"2\"" +
                 (s.dashed ? " stroke-dasharray=\"6,4\"" : "") + "/>\n";
        }
        text(o, e.x + 30, ly, s.label, "start");
    }
    o += "</svg>\n";
    return o;
}

void write_svg(const chart& c, const std::string& path) {
    std::string svg = to_svg(c);
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write SVG file '" + path + "': " + std::strerror(errno));
    f.write(svg.data(), static_cast<std::streamsize>(svg.size()));
    f.close();
    if (!f) throw std::runtime_error("cannot write SVG file '" + path + "': write failed");
}

} // namespace tte::plot
