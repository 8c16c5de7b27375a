#pragma once
// The TT activator of the RTOS (paper §3.1.1, "TT computation"): it releases tasks at the
// instants of an off-line schedule table, in the PE's local time.
//
// Plain C++ without the kernel: it only answers "when, in local time, is the next release"
// and "which releases are due at local time L". The RTOS converts the next release to
// simulation time through its clock, sleeps until then, and asks again; after a clock
// correction it simply asks again (releases stay at their local times, as in design.md
// "Time"). If the local time jumps over several releases of an entry (a forward clock
// step), the entry is released once, at its latest due instant, and the others are
// reported as missed.
#include <cstdint>
#include <limits>
#include <vector>

#include "ttethernet/core/time.h"

namespace tte::rtos {

// One line of the schedule table: task `task` is released at offset + k * period.
struct schedule_entry {
    std::uint16_t task = 0;
    ps_t period = 0;   // > 0
    ps_t offset = 0;   // >= 0
};

class tt_activator {
  public:
    static constexpr ps_t never = std::numeric_limits<ps_t>::max();

    explicit tt_activator(std::vector<schedule_entry> table = {});

    // Arm every entry at its first release at or after local time `from`.
    void start(ps_t from);
    // Earliest pending release in local time, or `never`.
    ps_t next_release() const { return next_; }

    // Calls release(task, release_local, missed) for each entry due at `local_now`, in table
    // order, and advances it; `missed` counts releases jumped over (normally 0).
    template <typename F>
    void release_due(ps_t local_now, F&& release) {
        if (local_now < next_) return;
        for (entry& e : entries_) {
            if (e.next > local_now) continue;
            const ps_t missed = (local_now - e.next) / e.cfg.period;
            const ps_t at = e.next + missed * e.cfg.period;
            e.next = at + e.cfg.period;
            release(e.cfg.task, at, static_cast<std::uint64_t>(missed));
        }
        update_next();
    }

    const std::vector<schedule_entry>& table() const { return table_; }

  private:
    struct entry {
        schedule_entry cfg;
        ps_t next = never;
    };
    void update_next();
    std::vector<schedule_entry> table_;
    std::vector<entry> entries_;
    ps_t next_ = never;
};

} // namespace tte::rtos
