#pragma once
// The task states of one RTOS as VCD signals (sc_trace), viewable in GTKWave: one integer
// per task, 0 idle, 1 ready, 2 running, 3 preempted (task_state), and one deadline-miss
// counter per task. Build it during elaboration (sc_trace must precede sc_start) on a trace
// file the caller created and closes. VCD is opt-in: the tracer compares every traced value
// at every time step.
#include <memory>
#include <string>
#include <vector>

#include <systemc>

#include "rtos/kernel/rtos.h"

namespace tte::rtos {

class task_trace_vcd final : public task_observer {
  public:
    task_trace_vcd(sc_core::sc_trace_file* file, const rtos& pe);
    void on_task_event(const task_info& task, const task_event& e) override;

  private:
    std::string pe_;   // events of other PEs (one hub feeds every tracer) are ignored
    std::unique_ptr<int[]> state_;
    std::unique_ptr<int[]> misses_;
};

// SystemC writes the wall-clock date into the VCD header ($date ... $end), which would make two
// runs of one scenario differ. This overwrites that date with blanks of the same length, in
// place (the file can be large). A file without a $date block is left alone. Throws
// std::runtime_error naming the file if it cannot be read or written.
void blank_vcd_date(const std::string& path);

} // namespace tte::rtos
