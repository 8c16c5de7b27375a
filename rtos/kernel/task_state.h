#pragma once
// The states of a task and the transitions between them (paper Fig. 3, "TT task state
// transitions"), as one table.
//
//            activate              dispatch
//   idle ─────────────► ready ─────────────► running ──terminate──► idle
//                                             │   ▲
//                                     preempt │   │ resume
//                                             ▼   │
//                                           preempted
//
// The TT activator moves a task from idle to ready at its release; the scheduler dispatches
// it; a more urgent job (another task or an ISR) preempts it, which puts it back into the
// ready queue as `preempted` (it keeps the execution time it has already consumed); it
// terminates when its execution time is consumed. There is deliberately no blocked/waiting
// state: a TT task never blocks on an event (paper §3.1.1), it reads state messages and
// shared memory that always hold a value. `abort` is our one addition: the optional overrun
// policy that stops a job at its missed deadline (rtos_params::overrun).
#include <array>
#include <cstdint>
#include <optional>

namespace tte::rtos {

enum class task_state : std::uint8_t { idle, ready, running, preempted };
enum class task_transition : std::uint8_t { activate, dispatch, preempt, resume, terminate, abort };

const char* to_string(task_state s);
const char* to_string(task_transition t);

struct task_state_edge {
    task_state from;
    task_transition on;
    task_state to;
};

inline constexpr std::array<task_state_edge, 8> task_state_table{{
    {task_state::idle, task_transition::activate, task_state::ready},
    {task_state::ready, task_transition::dispatch, task_state::running},
    {task_state::running, task_transition::preempt, task_state::preempted},
    {task_state::preempted, task_transition::resume, task_state::running},
    {task_state::running, task_transition::terminate, task_state::idle},
    {task_state::ready, task_transition::abort, task_state::idle},
    {task_state::running, task_transition::abort, task_state::idle},
    {task_state::preempted, task_transition::abort, task_state::idle},
}};

// The state after `t` in state `s`, or nullopt when the table has no such edge.
constexpr std::optional<task_state> next_state(task_state s, task_transition t) {
    for (const task_state_edge& e : task_state_table)
        if (e.from == s && e.on == t) return e.to;
    return std::nullopt;
}

// A job exists (released and not yet finished) in these states.
constexpr bool is_active(task_state s) { return s != task_state::idle; }

} // namespace tte::rtos
