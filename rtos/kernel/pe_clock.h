#pragma once
// The clock a processing element (or a sensor) runs its time-triggered actions on (paper
// §3.1.1, "Clock synchronization"):
//  - synchronised: it IS a reference clock, typically the one of the node's TTEthernet
//    controller, which the synchronisation service corrects; all activations are then on
//    the network's global time base;
//  - independent: the PE's own local_clock with its own drift, never corrected.
// Either way it is a mapping between simulation time and local time (local_clock); nothing
// ticks. Only release instants go through the clock: execution times and overheads are
// durations in simulation time (a property of the processor, not of its oscillator).
#include "ttethernet/clock/local_clock.h"

namespace tte::rtos {

class pe_clock {
  public:
    // An independent, perfect clock.
    pe_clock() = default;
    static pe_clock synchronised(const local_clock& reference) {
        pe_clock c;
        c.reference_ = &reference;
        return c;
    }
    static pe_clock independent(local_clock own) {
        pe_clock c;
        c.own_ = own;
        return c;
    }

    bool is_synchronised() const { return reference_ != nullptr; }
    // The clock in use: the reference, or the own clock. A sensor "synchronised with the PE"
    // is built with pe_clock::synchronised(pe.clock().base()).
    const local_clock& base() const { return reference_ ? *reference_ : own_; }
    // The own clock of an independent PE, e.g. to step it in a test (not the reference).
    local_clock& own() { return own_; }

    ps_t local_at(ps_t sim) const { return base().local_at(sim); }
    ps_t sim_at(ps_t local) const { return base().sim_at(local); }
    ps_t local_now() const { return base().local_at(now_ps()); }

  private:
    local_clock own_;
    const local_clock* reference_ = nullptr;
};

// Arming an event for an instant of a clock that is corrected while the event waits (the
// synchronisation service steps a synchronised clock every integration cycle). An event
// armed exactly must be cancelled and notified again at every correction, and a cancelled
// notification stays in the kernel's queue until its instant: a release 10 ms ahead would
// cost ten of them. Instead, on a synchronised clock, an instant more than
// 2 * clock_arm_margin ahead is armed clock_arm_margin early; a correction then only needs
// a re-arm if it moves the instant before the armed one, and the early wake-up, which finds
// nothing due, arms the exact instant. Corrections in synchronised operation are within the
// precision (about 1 us per cycle), far less than the margin.
inline constexpr ps_t clock_arm_margin = 50'000'000;   // 50 us

// When to arm for `due` (simulation time, >= now) on `clock`: early only on a synchronised
// one (an independent clock is never corrected; a test or a fault that steps it re-arms).
inline ps_t early_arm_instant(ps_t due, ps_t now, const pe_clock& clock) {
    return clock.is_synchronised() && due - now > 2 * clock_arm_margin ? due - clock_arm_margin : due;
}
// An event armed at `armed` (-1: none) fires in time for `due` — at it or before it — and
// has not fired yet at `now`.
inline bool armed_in_time(ps_t armed, ps_t due, ps_t now) { return armed > now && armed <= due; }

} // namespace tte::rtos
