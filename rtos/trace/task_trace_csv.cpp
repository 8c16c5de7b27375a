#include "rtos/trace/task_trace_csv.h"

namespace tte::rtos {

task_trace_csv::task_trace_csv(std::ostream& out, bool kernel_rows) : out_(out), kernel_rows_(kernel_rows) {
    out_ << "time_ps,pe,task,event,job,deadline_ps,execution_ps\n";
}

void task_trace_csv::on_task_event(const task_info& task, const task_event& e) {
    out_ << e.when << ',' << task.pe << ',' << task.name << ',' << to_string(e.kind) << ',' << e.job << ',';
    if (e.deadline >= 0) out_ << e.deadline;
    out_ << ',' << e.execution << '\n';
}

void task_trace_csv::on_kernel(const std::string& pe, kernel_phase phase, ps_t begin, ps_t end) {
    if (!kernel_rows_) return;
    out_ << begin << ',' << pe << ",(kernel)," << to_string(phase) << ",,," << (end - begin) << '\n';
}

} // namespace tte::rtos
