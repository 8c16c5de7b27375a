#include "cosim/elab/sync_roles.h"

#include <deque>

#include "ttethernet/sync/cm_hi_role.h"
#include "ttethernet/sync/cm_si_role.h"
#include "ttethernet/sync/sc_role.h"
#include "ttethernet/sync/sm_role.h"
#include "ttethernet/sync/sync_params.h"

namespace tte::cosim {
namespace {

// Worst-case PCF delay over the fewest-hops path from `from` to the nearest CM.
ps_t worst_pcf_delay_to_cm(const scenario& s, int from) {
    const auto& devs = s.network.devices;
    std::vector<ps_t> best(devs.size(), -1);
    std::deque<int> todo{from};
    best[static_cast<std::size_t>(from)] = 0;
    ps_t worst = 0;
    while (!todo.empty()) {
        const int u = todo.front();
        todo.pop_front();
        const device_config& du = devs[static_cast<std::size_t>(u)];
        if (u != from && du.sync == sync_role_kind::cm) {
            worst = std::max(worst, best[static_cast<std::size_t>(u)]);
            continue;
        }
        if (u != from && du.kind != device_kind::switch_device) continue;   // end systems do not relay
        for (const auto& l : s.network.links) {
            const int v = l.a == du.name ? s.device_index(l.b) : l.b == du.name ? s.device_index(l.a) : -1;
            if (v < 0 || best[static_cast<std::size_t>(v)] >= 0) continue;
            const ps_t hop = frame_slot_time(max_frame_bytes, l.rate_bps) + frame_wire_time(min_frame_bytes, l.rate_bps) +
                             l.propagation + (u != from ? du.technology_latency : 0);
            best[static_cast<std::size_t>(v)] = best[static_cast<std::size_t>(u)] + hop;
            todo.push_back(v);
        }
    }
    return worst;
}

template <typename Role>
std::unique_ptr<sync_role> make_role(const sync_params& p, sync_context& ctx, std::uint32_t) {
    return std::make_unique<Role>(p, ctx);
}
std::unique_ptr<sync_role> make_sm(const sync_params& p, sync_context& ctx, std::uint32_t bit) {
    return std::make_unique<sm_role>(p, ctx, bit);
}

} // namespace

sync_params derive_scenario_sync_params(const scenario& s) {
    sync_params p = s.network.sync.params;
    if (p.max_transmission_delay == 0) {
        for (std::size_t i = 0; i < s.network.devices.size(); ++i) {
            const auto role = s.network.devices[i].sync;
            if (role == sync_role_kind::sm || role == sync_role_kind::sc)
                p.max_transmission_delay =
                    std::max(p.max_transmission_delay, worst_pcf_delay_to_cm(s, static_cast<int>(i)));
        }
    }
    // Channels: the CMs an SM is linked to (dual-channel networks have two).
    std::uint32_t channels = 1;
    for (const auto& d : s.network.devices) {
        if (d.sync != sync_role_kind::sm) continue;
        std::uint32_t n = 0;
        for (const auto& l : s.network.links) {
            const std::string& peer = l.a == d.name ? l.b : l.b == d.name ? l.a : d.name;
            if (peer != d.name && s.find_device(peer)->sync == sync_role_kind::cm) ++n;
        }
        channels = std::max(channels, n);
    }
    return derive_sync_params(p, s.network.rate_bps, channels);
}

tte_device::role_factory role_factory_for(sync_role_kind kind, integrity mode) {
    switch (kind) {
    case sync_role_kind::sm: return &make_sm;
    case sync_role_kind::sc: return &make_role<sc_role>;
    case sync_role_kind::cm:
        return mode == integrity::high ? &make_role<cm_hi_role> : &make_role<cm_si_role>;
    case sync_role_kind::none: break;
    }
    return nullptr;
}

} // namespace tte::cosim
