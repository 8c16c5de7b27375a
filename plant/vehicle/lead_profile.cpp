#include "plant/vehicle/lead_profile.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "plant/vehicle/vehicle_params.h"

namespace tte::plant {

std::vector<std::string> lead_profile::check(const std::vector<speed_breakpoint>& points) {
    std::vector<std::string> out;
    if (points.empty()) out.push_back("lead profile needs at least one breakpoint");
    for (std::size_t i = 0; i < points.size(); ++i) {
        std::ostringstream at;
        at << "lead profile point " << i << " (t " << points[i].t_s << " s, v " << points[i].v_mps << " m/s): ";
        if (!(std::isfinite(points[i].t_s) && points[i].t_s >= 0)) out.push_back(at.str() + "time must be >= 0");
        if (!(std::isfinite(points[i].v_mps) && points[i].v_mps >= 0)) out.push_back(at.str() + "speed must be >= 0");
        if (i > 0 && !(points[i].t_s > points[i - 1].t_s))
            out.push_back(at.str() + "time must be greater than the previous point's");
    }
    return out;
}

lead_profile::lead_profile(std::vector<speed_breakpoint> points, double x0_m) : points_(std::move(points)), x0_(x0_m) {
    auto problems = check(points_);
    if (!std::isfinite(x0_m)) problems.push_back("lead initial position must be finite");
    require_valid(problems, "lead_profile");
    // Position at each breakpoint: constant speed before the first, trapezoids after.
    x_at_.resize(points_.size());
    x_at_[0] = x0_ + points_[0].v_mps * points_[0].t_s;
    for (std::size_t i = 1; i < points_.size(); ++i)
        x_at_[i] = x_at_[i - 1] + 0.5 * (points_[i - 1].v_mps + points_[i].v_mps) * (points_[i].t_s - points_[i - 1].t_s);
}

std::size_t lead_profile::segment(double t) const {
    const auto it = std::upper_bound(points_.begin(), points_.end(), t,
                                     [](double x, const speed_breakpoint& p) { return x < p.t_s; });
    return it == points_.begin() ? 0 : static_cast<std::size_t>(it - points_.begin()) - 1;
}

double lead_profile::acceleration(double t) const {
    if (t < points_.front().t_s) return 0;
    const std::size_t i = segment(t);
    if (i + 1 >= points_.size()) return 0;
    return (points_[i + 1].v_mps - points_[i].v_mps) / (points_[i + 1].t_s - points_[i].t_s);
}

double lead_profile::speed(double t) const {
    if (t < points_.front().t_s) return points_.front().v_mps;
    const std::size_t i = segment(t);
    return points_[i].v_mps + acceleration(t) * (t - points_[i].t_s);
}

double lead_profile::position(double t) const {
    if (t < points_.front().t_s) return x0_ + points_.front().v_mps * t;
    const std::size_t i = segment(t);
    const double s = t - points_[i].t_s;
    return x_at_[i] + points_[i].v_mps * s + 0.5 * acceleration(t) * s * s;
}

} // namespace tte::plant
