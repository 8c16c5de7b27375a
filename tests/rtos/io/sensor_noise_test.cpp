// Sensor measurement noise: zero-mean Gaussian of the configured standard deviation, from the
// sensor's own stream (seed, name). Checked statistically against the closed form: over n
// samples the mean is within 4 sigma / sqrt(n) of the true value and the sample standard
// deviation within 3 % of sigma (its own standard error is sigma / sqrt(2n) = 0.5 % here).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <systemc>

#include "rtos/io/map_plant_variables.h"
#include "rtos/io/sensor.h"

namespace tte::rtos {
namespace {

// Reads the sensors' latched values half-way between samples.
struct probe : sc_core::sc_module {
    SC_HAS_PROCESS(probe);
    probe(sc_core::sc_module_name n, std::vector<const sensor*> s) : sc_module(n), sensors(std::move(s)) {
        SC_METHOD(read);
        dont_initialize();
        first.notify(sc_core::sc_time(500, sc_core::SC_US));
        sensitive << first;
    }
    void read() {
        for (std::size_t i = 0; i < sensors.size(); ++i) values[i].push_back(sensors[i]->value());
        next_trigger(sc_core::sc_time(1, sc_core::SC_MS));
    }
    std::vector<const sensor*> sensors;
    std::vector<double> values[3];
    sc_core::sc_event first;
};

TEST(sensor_noise, gaussian_with_the_configured_deviation_and_independent_streams) {
    map_plant_variables plant;
    plant.define("x", 20.0);
    const double sigma = 0.1;
    sensor a("a", {"x", ps_per_ms, 0, 0, sigma, 7}, plant);
    sensor b("b", {"x", ps_per_ms, 0, 0, sigma, 7}, plant);
    sensor exact("exact", {"x", ps_per_ms, 0, 0, 0, 7}, plant);
    probe p("probe", {&a, &b, &exact});
    sc_core::sc_start(sc_core::sc_time(20, sc_core::SC_SEC));
    const std::size_t n = p.values[0].size();
    ASSERT_EQ(n, 20000u);
    for (int k = 0; k < 2; ++k) {
        double sum = 0, sq = 0;
        for (const double v : p.values[k]) sum += v;
        const double mean = sum / static_cast<double>(n);
        for (const double v : p.values[k]) sq += (v - mean) * (v - mean);
        const double sd = std::sqrt(sq / static_cast<double>(n - 1));
        EXPECT_NEAR(mean, 20.0, 4 * sigma / std::sqrt(static_cast<double>(n))) << k;
        EXPECT_NEAR(sd, sigma, 0.03 * sigma) << k;
    }
    // Two sensors on the same variable and seed draw from different streams (their names).
    std::size_t same = 0;
    for (std::size_t i = 0; i < n; ++i) same += p.values[0][i] == p.values[1][i] ? 1 : 0;
    EXPECT_EQ(same, 0u);
    for (const double v : p.values[2]) EXPECT_EQ(v, 20.0);
}

} // namespace
} // namespace tte::rtos
