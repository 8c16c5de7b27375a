#include "ttethernet/core/frame.h"

#include <cstring>
#include <type_traits>

namespace tte {

const char* to_string(traffic_class c) {
    switch (c) {
    case traffic_class::tt: return "TT";
    case traffic_class::rc: return "RC";
    case traffic_class::be: return "BE";
    case traffic_class::pcf: return "PCF";
    }
    return "?";
}

namespace {
static_assert(std::is_trivially_copyable_v<frame>, "frame_pool::acquire copies the blank frame's bytes");
const frame blank_frame{};
} // namespace

frame_pool::~frame_pool() = default;

frame_ref frame_pool::acquire() {
    if (free_.empty()) {
        // Grow geometrically; frames are never moved, so handles stay valid.
        const std::size_t n = capacity_ < 64 ? 64 : capacity_;
        chunks_.emplace_back(new frame[n]);
        free_.reserve(capacity_ + n);
        for (std::size_t i = n; i-- > 0;) free_.push_back(&chunks_.back()[i]);
        capacity_ += n;
    }
    frame* f = free_.back();
    free_.pop_back();
    // A copy of the blank frame, whose bytes the compiler knows: twelve 16-byte stores.
    // (`*f = frame{}` built a temporary on the stack whose stores the copy's wide loads had to
    // wait for; `new (f) frame{}` zeroed the frame by `rep stos`, a microcoded loop with a
    // start-up cost and a mispredicted exit per frame.)
    std::memcpy(static_cast<void*>(f), &blank_frame, sizeof(frame));
    f->owner_ = this;
    ++live_;
    return frame_ref(f);
}

void frame_pool::release(frame* f) {
    --live_;
    free_.push_back(f);
}

} // namespace tte

#include "ttethernet/core/observer.h"

namespace tte {
const char* to_string(drop_reason r) {
    switch (r) {
    case drop_reason::unknown_ct_id: return "unknown_ct_id";
    case drop_reason::tt_outside_window: return "tt_outside_window";
    case drop_reason::tt_duplicate: return "tt_duplicate";
    case drop_reason::rc_policing: return "rc_policing";
    case drop_reason::queue_full: return "queue_full";
    case drop_reason::no_route: return "no_route";
    case drop_reason::not_addressed: return "not_addressed";
    case drop_reason::pcf_rejected: return "pcf_rejected";
    case drop_reason::not_synchronised: return "not_synchronised";
    case drop_reason::device_down: return "device_down";
    case drop_reason::link_down: return "link_down";
    case drop_reason::bad_fcs: return "bad_fcs";
    case drop_reason::count: break;
    }
    return "?";
}
} // namespace tte
