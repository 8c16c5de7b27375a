#include "cosim/scenario/scenario.h"

#include <cstdio>

#include "cosim/scenario/units.h"

namespace tte::cosim {

const device_config* scenario::find_device(const std::string& n) const {
    const int i = device_index(n);
    return i < 0 ? nullptr : &network.devices[static_cast<std::size_t>(i)];
}

int scenario::device_index(const std::string& n) const {
    const auto fresh = [&](int i) {
        return i >= 0 && static_cast<std::size_t>(i) < network.devices.size() &&
               network.devices[static_cast<std::size_t>(i)].name == n;
    };
    if (device_names_.size() == network.devices.size()) {
        const auto it = device_names_.find(n);
        if (it != device_names_.end() && fresh(it->second)) return it->second;
    }
    // Missing or stale: rebuild (the first of duplicate names wins, as a linear search would).
    device_names_.clear();
    for (std::size_t i = network.devices.size(); i-- > 0;) device_names_[network.devices[i].name] = static_cast<int>(i);
    if (device_names_.size() != network.devices.size()) {
        // Duplicate names (a file the loader is about to reject): search linearly.
        for (std::size_t i = 0; i < network.devices.size(); ++i)
            if (network.devices[i].name == n) return static_cast<int>(i);
        return -1;
    }
    const auto it = device_names_.find(n);
    return it == device_names_.end() ? -1 : it->second;
}

std::string fault_config::describe() const {
    const std::string link = a + "-" + b;
    switch (what) {
    case kind::fail_silent: return device + " fail-silent";
    case kind::restart: return device + " restart";
    case kind::link_down: return "link " + link + " down";
    case kind::babble: return device + " babbles VL " + std::to_string(vl) + " every " + format_time(interval);
    case kind::sync_fault: {
        std::string d = device + " faulty SM";
        if (replace_membership) {
            char hex[16];
            std::snprintf(hex, sizeof hex, "0x%x", membership);
            d += std::string(" membership ") + hex;
        }
        if (offset != 0) d += std::string(" PCFs ") + (offset > 0 ? "late " : "early ") + format_time(offset > 0 ? offset : -offset);
        return d;
    }
    case kind::drift: return device + " drift " + format_ppm(static_cast<double>(drift_ppb) / 1000.0);
    case kind::corrupt:
        if (every == 0) {
            char pct[32];
            std::snprintf(pct, sizeof pct, "%g %%", static_cast<double>(probability_ppm) / 1e4);
            return "link " + link + " corrupts frames with probability " + pct;
        }
        return "link " + link + " corrupts 1 frame in " + std::to_string(every);
    }
    return "fault";
}

} // namespace tte::cosim
