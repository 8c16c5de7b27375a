#pragma once
// The lead vehicle's speed over time: breakpoints (t, v) joined linearly, the first speed
// before the first breakpoint and the last after the last. Its position is the exact
// integral (piecewise quadratic), not a numerical one.
#include <string>
#include <vector>

namespace tte::plant {

struct speed_breakpoint {
    double t_s = 0;
    double v_mps = 0;
};

class lead_profile {
  public:
    // Every problem with `points` (at least one; times finite, >= 0 and strictly
    // increasing; speeds finite and >= 0), one message each; empty if valid.
    static std::vector<std::string> check(const std::vector<speed_breakpoint>& points);

    // Throws std::invalid_argument listing the problems of check(points).
    lead_profile(std::vector<speed_breakpoint> points, double x0_m);

    double speed(double t_s) const;
    double position(double t_s) const;
    double acceleration(double t_s) const;   // slope of the segment containing t (right-continuous)
    const std::vector<speed_breakpoint>& points() const { return points_; }

  private:
    std::size_t segment(double t_s) const;   // index i with points[i].t <= t < points[i+1].t

    std::vector<speed_breakpoint> points_;
    std::vector<double> x_at_;   // position at each breakpoint
    double x0_;
};

} // namespace tte::plant
