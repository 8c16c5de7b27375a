#include "tests/support/bench.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "ttethernet/core/calendar.h"

namespace tte::test {

std::vector<recorder::tx> recorder::sent_by(std::uint16_t dev, traffic_class cls, int vl) const {
    std::vector<tx> out;
    for (const auto& t : transmits)
        if (t.at.device == dev && t.cls == cls && (vl < 0 || t.vl == vl)) out.push_back(t);
    return out;
}

std::vector<recorder::rx> recorder::delivered_to(std::uint16_t dev, traffic_class cls, int vl) const {
    std::vector<rx> out;
    for (const auto& r : deliveries)
        if (r.device == dev && r.cls == cls && (vl < 0 || r.vl == vl)) out.push_back(r);
    return out;
}

bench::bench(const std::string& yaml, const cosim::load_options& options) {
    cosim::load_result r = cosim::load_scenario_text(yaml, "bench.yaml", options);
    if (!r.ok()) {
        std::string all;
        for (const auto& d : r.errors) all += d.to_string() + "\n";
        throw std::invalid_argument("bench scenario does not load:\n" + all);
    }
    scenario_ = std::move(*r.value);
    top_ = std::make_unique<cosim::network_top>("net", scenario_);
    stats = std::make_unique<traces::latency_stats>(top_->names());
    top_->attach(&rec);
    top_->attach(stats.get());
}

bench::~bench() = default;

void bench::run() { run_for(scenario_.duration); }
void bench::run_for(ps_t t) {
    // As simulation::run does: the network calendar may run ahead within this sc_start.
    if (calendar* cal = calendar::find()) cal->run_ahead_until(now_ps() + t);
    sc_core::sc_start(to_sc(t));
}

int bench::device(const std::string& name) const { return scenario_.device_index(name); }

} // namespace tte::test
