#pragma once
// Measures the precision of the synchronised time base: several times per integration cycle
// (simulation time) it reads the local clock of every device whose role is in SYNC or STABLE
// and reports the largest difference between them (modulo the cluster cycle, which is what
// their clocks agree on). A harness component: it reads device clocks, models never see it.
#include <functional>
#include <string>
#include <vector>

#include <systemc>

#include "ttethernet/device/tte_device.h"
#include "ttethernet/link/link.h"
#include "traces/sync_trace.h"

namespace tte::cosim {

class sync_monitor : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(sync_monitor);
    sync_monitor(sc_core::sc_module_name name, std::vector<tte_device*> devices, ps_t cluster_cycle,
                 ps_t sample_interval, traces::sync_trace& trace);
    // The spread of the given local clock readings on a circle of length `cycle`.
    static ps_t circular_spread(const std::vector<ps_t>& readings, ps_t cycle);

  private:
    void sample();
    std::vector<tte_device*> devices_;
    ps_t cycle_;
    ps_t interval_;
    traces::sync_trace& trace_;
    std::vector<ps_t> readings_;
};

// Scripted faults at their simulation instants (scenario `faults:`): each step acts on a
// device or link and is announced to the marker sink (the sync trace) as the start or end
// of its fault.
class fault_injector : public sc_core::sc_module {
  public:
    SC_HAS_PROCESS(fault_injector);
    struct step {
        ps_t at = 0;
        std::function<void()> act;
        std::string target;        // device name or "a-b" for a link
        std::string description;   // the fault (fault_config::describe)
        bool start = true;         // start or end of the fault
    };
    using marker_sink = std::function<void(ps_t when, const std::string& target, bool start, const std::string& what)>;
    fault_injector(sc_core::sc_module_name name, std::vector<step> steps);
    void set_marker_sink(marker_sink s) { sink_ = std::move(s); }

  private:
    void run();
    marker_sink sink_;
    std::vector<step> steps_;   // sorted by time
    std::size_t next_ = 0;
    sc_core::sc_event due_;
};

} // namespace tte::cosim
