#pragma once
// The task trace as CSV, one row per event, in the order the RTOS reports them:
//   time_ps,pe,task,event,job,deadline_ps,execution_ps
// Kernel phases (optional) are rows with task "(kernel)", event scheduling/context_switch,
// time = begin and execution_ps = duration. The caller owns the stream (models never open
// files).
#include <ostream>

#include "rtos/kernel/task_observer.h"

namespace tte::rtos {

class task_trace_csv final : public task_observer {
  public:
    explicit task_trace_csv(std::ostream& out, bool kernel_rows = true);
    void on_task_event(const task_info& task, const task_event& e) override;
    void on_kernel(const std::string& pe, kernel_phase phase, ps_t begin, ps_t end) override;

  private:
    std::ostream& out_;
    bool kernel_rows_;
};

} // namespace tte::rtos
