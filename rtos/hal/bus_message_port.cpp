#include "rtos/hal/bus_message_port.h"

#include <algorithm>
#include <string>

namespace tte::rtos {

namespace {
constexpr const char* msg_type = "ttesim/rtos/message";
}

bus_message_port::bus_message_port(hal_if& hal, std::uint64_t nic_address, std::vector<nic_route> routes)
    : hal_(hal), address_(nic_address) {
    for (const nic_route& r : routes) routes_.push_back({r, std::vector<std::uint8_t>(r.max_size)});
    std::sort(routes_.begin(), routes_.end(),
              [](const route_state& a, const route_state& b) { return a.route.id < b.route.id; });
}

bus_message_port::route_state& bus_message_port::find(message_id id) {
    auto it = std::lower_bound(routes_.begin(), routes_.end(), id,
                               [](const route_state& r, message_id v) { return r.route.id < v; });
    if (it == routes_.end() || it->route.id != id)
        SC_REPORT_ERROR(msg_type, ("message " + std::to_string(id) + " is mapped to no virtual link").c_str());
    return *it;
}

void bus_message_port::send(message_id id, const std::uint8_t* data, std::size_t size) {
    route_state& r = find(id);
    network_extension ext;
    ext.cls = r.route.cls;
    ext.vl = r.route.vl;
    if (!hal_.write(address_, data, static_cast<std::uint32_t>(size), &ext).ok())
        SC_REPORT_WARNING(msg_type, ("message " + std::to_string(id) + ": the network interface refused it").c_str());
}

message_view bus_message_port::latest(message_id id) {
    route_state& r = find(id);
    network_extension ext;
    ext.cls = r.route.cls;
    ext.vl = r.route.vl;
    if (!hal_.read(address_, r.buffer.data(), static_cast<std::uint32_t>(r.buffer.size()), &ext).ok() ||
        ext.count == 0)
        return {};
    return {r.buffer.data(), std::min<std::size_t>(ext.length, r.buffer.size()), ext.received, ext.count};
}

} // namespace tte::rtos
