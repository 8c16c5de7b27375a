#pragma once
// Control-performance figures computed from a signal sampled at a fixed step (the plant
// step): the ACC summary of issue 5 and `ttesim compare`. Plain functions on vectors.
#include <cstddef>
#include <vector>

namespace tte::cosim {

// Centred moving average over `window` seconds of a signal sampled every `dt` seconds: the
// mean of the samples within +-window/2 of each sample (fewer at the ends).
std::vector<double> centred_moving_average(const std::vector<double>& x, double dt, double window);

// The oscillation amplitude of paper §5.2: half the peak-to-peak of (x - its centred
// `window`-second moving average) over the samples with time in [from, to] (sample i is at
// time (i + 1) * dt: the first sample is the first completed step). Units of x.
double oscillation_amplitude(const std::vector<double>& x, double dt, double from, double to, double window = 2.0);

} // namespace tte::cosim
