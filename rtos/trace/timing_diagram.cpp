#include "rtos/trace/timing_diagram.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace tte::rtos {
namespace {

std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        switch (c) {
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '&': out += "&amp;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

// A tick step of 1, 2 or 5 x 10^n ps giving about `target` ticks over `span`.
ps_t tick_step(ps_t span, int target) {
    const double raw = static_cast<double>(span) / target;
    double p = std::pow(10.0, std::floor(std::log10(std::max(raw, 1.0))));
    for (const double m : {1.0, 2.0, 5.0, 10.0})
        if (p * m >= raw) return static_cast<ps_t>(p * m);
    return static_cast<ps_t>(p * 10);
}

std::string time_label(ps_t t) {
    std::ostringstream o;
    if (t % ps_per_ms == 0) o << t / ps_per_ms << " ms";
    else if (t % ps_per_us == 0) o << t / ps_per_us << " us";
    else o << std::fixed << std::setprecision(3) << static_cast<double>(t) / ps_per_us << " us";
    return o.str();
}

} // namespace

timing_diagram::lane& timing_diagram::lane_of(const task_info& t) {
    const auto key = std::make_pair(t.pe, t.index);
    const auto it = index_.find(key);
    if (it != index_.end()) return lanes_[it->second];
    index_.emplace(key, lanes_.size());
    lanes_.push_back(lane{t.pe, t.name, t.isr, {}, -1});
    return lanes_.back();
}

void timing_diagram::on_task_event(const task_info& task, const task_event& e) {
    lane& l = lane_of(task);   // every task gets its lane, even one that never runs in the window
    if (e.when > to_) return;
    if (e.kind == task_event_kind::release) {
        if (e.when < from_) return;
        l.jobs.push_back(job{e.when, e.deadline, -1, {}, false});
        return;
    }
    if (l.jobs.empty()) return;   // a job released before the window
    job& j = l.jobs.back();
    switch (e.kind) {
    case task_event_kind::start:
    case task_event_kind::resume: l.running_since = e.when; break;
    case task_event_kind::preempt:
    case task_event_kind::finish:
    case task_event_kind::abort:
        if (l.running_since >= 0) j.runs.emplace_back(l.running_since, e.when);
        l.running_since = -1;
        if (e.kind != task_event_kind::preempt) j.finish = e.when;
        break;
    case task_event_kind::deadline_miss: j.missed = true; break;
    default: break;
    }
}

std::uint64_t timing_diagram::misses_in_window() const {
    std::uint64_t n = 0;
    for (const lane& l : lanes_)
        for (const job& j : l.jobs) n += j.missed ? 1 : 0;
    return n;
}

std::string timing_diagram::svg(const std::string& title) const {
    // Lane labels "task @ pe" (the PE without its module path): the margin fits the longest.
    auto label = [](const lane& l) {
        const std::size_t dot = l.pe.rfind('.');
        return l.task + (l.isr ? " (ISR)" : "") + " @ " + (dot == std::string::npos ? l.pe : l.pe.substr(dot + 1));
    };
    std::size_t longest = 10;
    for (const lane& l : lanes_) longest = std::max(longest, label(l).size());
    const int left = 20 + 7 * static_cast<int>(longest), right = 30, top = 50, lane_h = 34, bottom = 50;
    const int width = left + 1000 + right;
    const int height = top + lane_h * static_cast<int>(std::max<std::size_t>(lanes_.size(), 1)) + bottom;
    const double span = static_cast<double>(std::max<ps_t>(to_ - from_, 1));
    auto x = [&](ps_t t) {
        const double f = static_cast<double>(std::clamp(t, from_, to_) - from_) / span;
        return left + f * (width - left - right);
    };
    std::ostringstream o;
    o << std::fixed << std::setprecision(2);
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << width / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"16\">" << escape(title)
      << "</text>\n";
    // Time axis and grid.
    const ps_t step = tick_step(to_ - from_, 10);
    const int axis_y = top + lane_h * static_cast<int>(lanes_.size());
    o << "<line x1=\"" << left << "\" y1=\"" << axis_y << "\" x2=\"" << width - right << "\" y2=\"" << axis_y
      << "\" stroke=\"black\"/>\n";
    for (ps_t t = (from_ + step - 1) / step * step; t <= to_; t += step) {
        o << "<line x1=\"" << x(t) << "\" y1=\"" << top << "\" x2=\"" << x(t) << "\" y2=\"" << axis_y + 5
          << "\" stroke=\"#ddd\"/>\n"
          << "<text x=\"" << x(t) << "\" y=\"" << axis_y + 20 << "\" text-anchor=\"middle\">" << time_label(t)
          << "</text>\n";
    }
    o << "<text x=\"" << (left + width - right) / 2 << "\" y=\"" << height - 10
      << "\" text-anchor=\"middle\">simulation time</text>\n";
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        const lane& l = lanes_[i];
        const int y0 = top + lane_h * static_cast<int>(i);
        const int base = y0 + lane_h - 6;
        o << "<text x=\"" << left - 8 << "\" y=\"" << base - 8 << "\" text-anchor=\"end\">" << escape(label(l))
          << "</text>\n"
          << "<line x1=\"" << left << "\" y1=\"" << base << "\" x2=\"" << width - right << "\" y2=\"" << base
          << "\" stroke=\"#999\"/>\n";
        for (const job& j : l.jobs) {
            const char* fill = j.missed ? "#d62728" : "#1f77b4";
            for (const auto& [b, e] : j.runs)
                o << "<rect x=\"" << x(b) << "\" y=\"" << y0 + 8 << "\" width=\"" << std::max(x(e) - x(b), 0.8)
                  << "\" height=\"" << base - y0 - 8 << "\" fill=\"" << fill << "\"/>\n";
            if (l.running_since >= 0 && &j == &l.jobs.back() && j.finish < 0)   // still running at `to`
                o << "<rect x=\"" << x(l.running_since) << "\" y=\"" << y0 + 8 << "\" width=\""
                  << std::max(x(to_) - x(l.running_since), 0.8) << "\" height=\"" << base - y0 - 8 << "\" fill=\""
                  << fill << "\"/>\n";
            // Release: an upward tick; deadline: a dotted line.
            o << "<line x1=\"" << x(j.release) << "\" y1=\"" << base << "\" x2=\"" << x(j.release) << "\" y2=\""
              << y0 + 4 << "\" stroke=\"black\"/>\n";
            if (j.deadline >= from_ && j.deadline <= to_)
                o << "<line x1=\"" << x(j.deadline) << "\" y1=\"" << y0 + 2 << "\" x2=\"" << x(j.deadline)
                  << "\" y2=\"" << base << "\" stroke=\"" << (j.missed ? "#d62728" : "black")
                  << "\" stroke-dasharray=\"2,2\"/>\n";
        }
    }
    o << "<text x=\"" << left << "\" y=\"" << 40
      << "\">box: executing; solid tick: release; dotted: deadline; red: deadline missed</text>\n";
    o << "</svg>\n";
    return o.str();
}

} // namespace tte::rtos
