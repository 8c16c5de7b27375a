#pragma once
// The software latency of an end system's host stack: the time from the host handing a frame
// over (the TT dispatch instant, the RC/BE production instant; frame.created) to the
// controller queueing it for transmission. Paper §5.1, Fig. 6: a software TTEthernet
// implementation shows a 90 µs jump between 123- and 124-byte frames, caused by the BE device
// driver, on top of a latency that may grow with the frame size.
//
//   latency(size) = base + per_byte × size + Σ add_i over the steps with size > above_i
//
// `classes` says which traffic it delays. The default is RC and BE only: a hardware
// TTEthernet controller sends TT frames from its own schedule, so the host's stack is not on
// their path (the paper: the gap "will not appear when using the TT communication"). A
// software implementation that sends TT frames through the same driver (the set-up of
// Fig. 6) lists TT as well; the TT schedule then plans the frame to leave at offset +
// latency(size), so the receive windows downstream still hold it (cosim/scenario/tt_plan.h).
#include <array>
#include <cstdint>
#include <vector>

#include "ttethernet/core/frame.h"
#include "ttethernet/core/time.h"

namespace tte {

struct software_latency {
    struct step {
        std::uint32_t above = 0;   // bytes: applies to frames strictly larger
        ps_t add = 0;
    };
    ps_t base = 0;
    ps_t per_byte = 0;
    std::vector<step> steps;
    // Indexed by traffic_class (TT, RC, BE); PCFs are the controller's own and never delayed.
    std::array<bool, 3> classes{false, true, true};

    bool configured() const { return base != 0 || per_byte != 0 || !steps.empty(); }
    bool applies(traffic_class c) const {
        const auto i = static_cast<std::size_t>(c);
        return configured() && i < classes.size() && classes[i];
    }
    ps_t for_size(std::uint32_t size) const {
        ps_t t = base + per_byte * static_cast<ps_t>(size);
        for (const step& s : steps)
            if (size > s.above) t += s.add;
        return t;
    }
    // The delay a frame of class c and `size` bytes gets (0 where the profile does not apply).
    ps_t delay(traffic_class c, std::uint32_t size) const { return applies(c) ? for_size(size) : 0; }
};

} // namespace tte
