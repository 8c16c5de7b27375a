#pragma once
// Fuzz entry point of the scenario loader, shared by the libFuzzer target
// (scenario_loader_fuzz.cpp) and the regression test of the normal suite
// (tests/cosim/scenario/fuzz_regression_test.cpp).
//
// One input is loaded as a scenario file; the function returns what went wrong ("" if
// nothing): the loader must never throw, an input is either accepted (a scenario, no
// errors) or rejected (errors, no scenario), every diagnostic is well formed, and an
// accepted scenario is self-consistent (every name it uses is a device). Crashes, hangs and
// sanitizer reports are findings as well; the fuzzer catches those itself.
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "cosim/scenario/loader.h"

namespace tte::fuzz {

inline std::string check_scenario_loader(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    cosim::load_result r;
    try {
        r = cosim::load_scenario_text(text, "fuzz.yaml");
    } catch (const std::exception& e) {
        return std::string("the loader threw: ") + e.what();
    } catch (...) {
        return "the loader threw a non-standard exception";
    }
    if (r.value.has_value() == !r.errors.empty()) return "accepted and rejected at once (or neither)";
    for (const cosim::diagnostic& d : r.errors) {
        if (d.file != "fuzz.yaml") return "a diagnostic names the file '" + d.file + "'";
        if (d.line < 0 || d.column < 0 || (d.line == 0 && d.column != 0))
            return "a diagnostic has the position " + std::to_string(d.line) + ":" + std::to_string(d.column);
        if (d.message.empty()) return "a diagnostic without a message: " + d.to_string();
    }
    if (!r.value) return "";
    const cosim::scenario& s = *r.value;
    if (s.duration <= 0) return "accepted a duration <= 0";
    if (s.network.devices.empty()) return "accepted a network without devices";
    std::set<std::string> names;
    for (const auto& dv : s.network.devices)
        if (!names.insert(dv.name).second) return "accepted the device name '" + dv.name + "' twice";
    const auto known = [&](const std::string& n) { return names.count(n) == 1; };
    for (const auto& l : s.network.links)
        if (!known(l.a) || !known(l.b) || l.a == l.b) return "accepted a link " + l.a + " - " + l.b;
    for (const auto& vl : s.network.virtual_links) {
        if (!known(vl.from) || vl.to.empty()) return "accepted VL " + std::to_string(vl.id) + " without devices";
        if (vl.size < 64 || vl.size > 1518) return "accepted VL " + std::to_string(vl.id) + " of " + std::to_string(vl.size) + " B";
        if (vl.routes.size() != vl.to.size()) return "VL " + std::to_string(vl.id) + " has no route per destination";
        for (const auto& route : vl.routes)
            for (const auto& hop : route)
                if (!known(hop)) return "VL " + std::to_string(vl.id) + " is routed over '" + hop + "'";
    }
    for (const auto& f : s.network.best_effort)
        if (!known(f.from) || !known(f.to) || f.interval.min <= 0 || f.interval.min > f.interval.max)
            return "accepted the best-effort flow '" + f.name + "'";
    for (const auto& f : s.faults)
        if (f.at < 0 || f.at >= s.duration) return "accepted a fault at " + std::to_string(f.at) + " ps";
    return "";
}

} // namespace tte::fuzz
