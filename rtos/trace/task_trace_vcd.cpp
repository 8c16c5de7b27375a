#include "rtos/trace/task_trace_vcd.h"

namespace tte::rtos {

task_trace_vcd::task_trace_vcd(sc_core::sc_trace_file* file, const rtos& pe)
    : pe_(pe.name()),
      state_(new int[pe.task_count()]()), misses_(new int[pe.task_count()]()) {
    for (std::size_t i = 0; i < pe.task_count(); ++i) {
        const std::string base = std::string(pe.name()) + "." + pe.task(i).name;
        sc_core::sc_trace(file, state_[i], base + ".state");
        sc_core::sc_trace(file, misses_[i], base + ".deadline_misses");
    }
}

void task_trace_vcd::on_task_event(const task_info& task, const task_event& e) {
    if (task.pe != pe_) return;
    int& s = state_[task.index];
    switch (e.kind) {
    case task_event_kind::release: s = static_cast<int>(task_state::ready); break;
    case task_event_kind::start:
    case task_event_kind::resume: s = static_cast<int>(task_state::running); break;
    case task_event_kind::preempt: s = static_cast<int>(task_state::preempted); break;
    case task_event_kind::finish:
    case task_event_kind::abort: s = static_cast<int>(task_state::idle); break;
    case task_event_kind::deadline_miss: ++misses_[task.index]; break;
    case task_event_kind::release_skipped: break;
    }
}

} // namespace tte::rtos
