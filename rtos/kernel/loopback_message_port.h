#pragma once
// A stand-in network for tests: messages sent through it become readable through it, after
// a fixed latency and, optionally, only at TT slots.
//
// Per message: with period 0 a message is readable `latency` after it was sent. With a
// period, it is carried by the next slot at offset + k * period of `clock` (at or after
// the send; a perfect clock if none is given) and readable `latency` after the slot: the
// behaviour of a TT virtual link, including its state semantics (two sends before one slot:
// the slot carries the later value). One object can serve as the message port of several
// RTOSes: then it joins them like a network.
#include <cstdint>
#include <map>
#include <vector>

#include "rtos/kernel/message_port.h"
#include "ttethernet/clock/local_clock.h"

namespace tte::rtos {

struct loopback_route {
    ps_t latency = 0;
    ps_t period = 0;   // 0: no slots
    ps_t offset = 0;
    const local_clock* clock = nullptr;   // the network's clock for the slots
};

class loopback_message_port final : public message_port {
  public:
    void configure(message_id id, const loopback_route& r) { channels_[id].route = r; }

    void send(message_id id, const std::uint8_t* data, std::size_t size) override {
        send_at(id, data, size, now_ps());
    }
    message_view latest(message_id id) override { return latest_at(id, now_ps()); }

    // With an explicit time: a network interface on a bus applies a write at now + delay.
    void send_at(message_id id, const std::uint8_t* data, std::size_t size, ps_t when);
    message_view latest_at(message_id id, ps_t when);

    std::uint64_t sent(message_id id) const;
    std::uint64_t overwritten(message_id id) const;   // replaced in the buffer before their slot

  private:
    struct pending {
        ps_t readable = 0;
        ps_t slot = 0;
        std::vector<std::uint8_t> bytes;
    };
    struct channel {
        loopback_route route;
        std::vector<pending> queue;   // readable times non-decreasing
        std::vector<std::uint8_t> value;
        ps_t received = -1;
        std::uint64_t count = 0, sent = 0, overwritten = 0;
        std::vector<std::vector<std::uint8_t>> spare;   // buffers to reuse: no allocation once warm
    };
    std::map<message_id, channel> channels_;
};

} // namespace tte::rtos
