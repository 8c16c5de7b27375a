#include "cosim/elab/signal_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tte::cosim {

std::vector<double> centred_moving_average(const std::vector<double>& x, double dt, double window) {
    const std::size_t n = x.size();
    std::vector<double> out(n, 0.0);
    if (n == 0) return out;
    // Samples within +-half of the centre, i.e. +-h samples (a window of 2 s at 1 ms: 2001 samples).
    const auto h = static_cast<std::size_t>(std::llround(window / 2 / dt));
    // Prefix sums in long double: 100 000 samples of ~20 m/s lose nothing noticeable.
    std::vector<long double> prefix(n + 1, 0.0L);
    for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + x[i];
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t lo = i >= h ? i - h : 0;
        const std::size_t hi = std::min(n - 1, i + h);
        out[i] = static_cast<double>((prefix[hi + 1] - prefix[lo]) / static_cast<long double>(hi - lo + 1));
    }
    return out;
}

double oscillation_amplitude(const std::vector<double>& x, double dt, double from, double to, double window) {
    const std::vector<double> avg = centred_moving_average(x, dt, window);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double t = static_cast<double>(i + 1) * dt;
        if (t < from - dt / 2 || t > to + dt / 2) continue;
        const double d = x[i] - avg[i];
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    return hi >= lo ? (hi - lo) / 2 : 0.0;
}

} // namespace tte::cosim
