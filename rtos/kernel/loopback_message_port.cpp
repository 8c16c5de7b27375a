#include "rtos/kernel/loopback_message_port.h"

namespace tte::rtos {

namespace {
const local_clock perfect_clock;
}

void loopback_message_port::send_at(message_id id, const std::uint8_t* data, std::size_t size, ps_t when) {
    channel& c = channels_[id];
    ++c.sent;
    const loopback_route& r = c.route;
    ps_t slot = when;
    if (r.period > 0) {
        const local_clock& clk = r.clock ? *r.clock : perfect_clock;
        const ps_t local = clk.local_at(when);
        // The first offset + k * period >= local.
        ps_t k = local <= r.offset ? 0 : (local - r.offset + r.period - 1) / r.period;
        slot = clk.sim_at(r.offset + k * r.period);
        if (!c.queue.empty() && c.queue.back().slot == slot) {   // same slot: the later value goes
            c.queue.back().bytes.assign(data, data + size);
            ++c.overwritten;
            return;
        }
    }
    std::vector<std::uint8_t> bytes;
    if (!c.spare.empty()) {
        bytes.swap(c.spare.back());
        c.spare.pop_back();
    }
    bytes.assign(data, data + size);
    c.queue.push_back({slot + r.latency, slot, std::move(bytes)});
}

message_view loopback_message_port::latest_at(message_id id, ps_t when) {
    channel& c = channels_[id];
    std::size_t n = 0;
    while (n < c.queue.size() && c.queue[n].readable <= when) {
        c.value.swap(c.queue[n].bytes);
        c.spare.push_back(std::move(c.queue[n].bytes));   // the previous value's buffer
        c.received = c.queue[n].readable;
        ++c.count;
        ++n;
    }
    if (n > 0) c.queue.erase(c.queue.begin(), c.queue.begin() + static_cast<std::ptrdiff_t>(n));
    if (c.count == 0) return {};
    return {c.value.data(), c.value.size(), c.received, c.count};
}

std::uint64_t loopback_message_port::sent(message_id id) const {
    const auto it = channels_.find(id);
    return it == channels_.end() ? 0 : it->second.sent;
}

std::uint64_t loopback_message_port::overwritten(message_id id) const {
    const auto it = channels_.find(id);
    return it == channels_.end() ? 0 : it->second.overwritten;
}

} // namespace tte::rtos
