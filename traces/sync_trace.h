#pragma once
// The synchronisation trace: every state transition, every clock step and a precision
// sample per integration cycle, as CSV rows in simulation order:
//   time_ps,device,event,from,to,value_ps,reason
// event = state (from/to = state names), clock (value = the step, local += value), or
// precision (device "*": value = largest difference between the local clocks of the
// devices in SYNC/STABLE at that instant, to = their count), or fault (a scripted fault
// starts or ends: device = its device or link "a-b", to = start|end, reason = the fault).
// It also keeps what the run summary prints: when each device first reached STABLE,
// restarts, worst precision. Rows are kept in a buffer and written in blocks of 64 KiB;
// close() (or the destructor) writes the rest and reports a failed write.
#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "ttethernet/core/observer.h"

namespace tte::traces {

class sync_trace final : public tte::network_observer {
  public:
    // `path` empty: no file, statistics only. Throws std::runtime_error naming the file.
    sync_trace(const std::string& path, const network_names& names);
    ~sync_trace() override;
    sync_trace(const sync_trace&) = delete;
    sync_trace& operator=(const sync_trace&) = delete;

    void on_sync_state(std::uint16_t device, sync_state from, sync_state to, const char* reason, ps_t when) override;
    void on_clock_step(std::uint16_t device, ps_t delta, const char* why, ps_t when) override;
    // From the precision monitor: `spread` over `devices` synchronised devices at `when`.
    void precision_sample(ps_t when, ps_t spread, std::size_t devices);
    // A scripted fault starts or ends (a marker row).
    void fault_marker(ps_t when, const std::string& target, bool start, const std::string& what);

    struct device_summary {
        sync_state state = sync_state::init;
        ps_t first_stable = -1;          // simulation time, -1 if never
        std::uint32_t restarts = 0;      // from a synchronised-ish state back to INTEGRATE/UNSYNC
        std::uint32_t transitions = 0;
        std::uint64_t clock_steps = 0;
        ps_t largest_step_in_sync = 0;   // |step| while SYNC/STABLE (the §3.7 corrections)
        ps_t synchronised_since = -1;    // entered SYNC/STABLE (the adoption step at that instant is no correction)
    };
    const device_summary* device(std::uint16_t d) const;
    ps_t worst_precision() const { return worst_precision_; }
    std::uint64_t precision_samples() const { return samples_; }
    void print_summary(std::ostream& out) const;
    void close();

  private:
    void row(ps_t when, const std::string& device, const char* event, const char* from, const char* to,
             long long value, const char* reason);

    void write_pending();
    // The summary of a device that has reported (a state or a clock step), created on its
    // first report.
    device_summary& summary(std::uint16_t device);

    std::string path_;
    const network_names& names_;
    std::FILE* file_ = nullptr;
    // Rows not yet written, handed to the file in blocks of about block_bytes.
    static constexpr std::size_t block_bytes = 64 * 1024;
    std::string pending_;
    // By device index, `reported_` telling which have reported: every device looks its
    // summary up at each clock step (each integration cycle), an index rather than a
    // search through a tree of a large network's thousand nodes.
    std::vector<device_summary> devices_;
    std::vector<bool> reported_;
    std::size_t reported_count_ = 0;
    ps_t worst_precision_ = 0;
    std::uint64_t samples_ = 0;
};

} // namespace tte::traces
