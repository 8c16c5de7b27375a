#include "rtos/kernel/task_state.h"

namespace tte::rtos {

const char* to_string(task_state s) {
    switch (s) {
    case task_state::idle: return "idle";
    case task_state::ready: return "ready";
    case task_state::running: return "running";
    case task_state::preempted: return "preempted";
    }
    return "?";
}

const char* to_string(task_transition t) {
    switch (t) {
    case task_transition::activate: return "activate";
    case task_transition::dispatch: return "dispatch";
    case task_transition::preempt: return "preempt";
    case task_transition::resume: return "resume";
    case task_transition::terminate: return "terminate";
    case task_transition::abort: return "abort";
    }
    return "?";
}

} // namespace tte::rtos
