#include "rtos/hal/bus.h"

#include <algorithm>

namespace tte::rtos {

namespace {
constexpr const char* msg_type = "ttesim/rtos/bus";
}

bus::bus(sc_core::sc_module_name name, const bus_params& p)
    : sc_core::sc_module(name), in("in"), out("out"), params_(p) {
    in.register_b_transport(this, &bus::b_transport);
    in.register_transport_dbg(this, &bus::transport_dbg);
}

void bus::map(std::uint64_t base, std::uint64_t size, std::string label) {
    if (size == 0) SC_REPORT_ERROR(msg_type, (std::string(name()) + ": empty address range " + label).c_str());
    for (const range& r : map_)
        if (base < r.base + r.size && r.base < base + size)
            SC_REPORT_ERROR(msg_type, (std::string(name()) + ": range " + label + " overlaps " + r.label).c_str());
    map_.push_back({base, size, targets_++, std::move(label)});
    std::sort(map_.begin(), map_.end(), [](const range& a, const range& b) { return a.base < b.base; });
}

const bus::range* bus::decode(std::uint64_t address, std::uint64_t length) const {
    auto it = std::upper_bound(map_.begin(), map_.end(), address,
                               [](std::uint64_t a, const range& r) { return a < r.base; });
    if (it == map_.begin()) return nullptr;
    --it;
    if (address - it->base + length > it->size) return nullptr;
    return &*it;
}

void bus::b_transport(int /*from*/, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    ++transactions_;
    const ps_t now = now_ps();
    const ps_t start = std::max(now + static_cast<ps_t>(delay.value()), busy_until_);
    busy_until_ = start + params_.latency;
    delay = to_sc(busy_until_ - now);
    const std::uint64_t address = gp.get_address();
    const range* r = decode(address, gp.get_data_length());
    if (!r) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    gp.set_address(address - r->base);
    out[static_cast<int>(r->target)]->b_transport(gp, delay);
    gp.set_address(address);
}

unsigned int bus::transport_dbg(int /*from*/, tlm::tlm_generic_payload& gp) {
    const std::uint64_t address = gp.get_address();
    const range* r = decode(address, gp.get_data_length());
    if (!r) return 0;
    gp.set_address(address - r->base);
    const unsigned int n = out[static_cast<int>(r->target)]->transport_dbg(gp);
    gp.set_address(address);
    return n;
}

} // namespace tte::rtos
