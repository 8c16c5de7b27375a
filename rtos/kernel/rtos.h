#pragma once
// The abstract RTOS of one processing element (paper §3.1.1) as a SystemC module: task
// management, the TT activator, a pluggable scheduler, interrupt handling, shared memory and
// inter-node messages, with one kernel process (an SC_METHOD state machine).
//
// Timing model (all integer ps):
//  - TT tasks are released at their schedule-table instants on the PE clock (pe_clock):
//    synchronised with the network's global time, or independent and drifting.
//  - The CPU is in one of four phases: idle, scheduling, switching (context switch) or
//    executing the current job. A scheduler invocation (a release, an IRQ, a finished or
//    aborted job) takes scheduling_overhead; its decision is taken at the end of that phase,
//    so everything that happens meanwhile is seen by it. Dispatching a job other than the
//    current one then takes context_switch. A new invocation during a context switch is
//    served right after it. Kernel phases are not preemptible; during them no job executes.
//  - A job advances its execution time by waiting on the CPU's execution event, notified
//    with the job's remaining time; an invocation of the scheduler cancels the notification
//    and subtracts the time actually executed, and the job is re-notified with what remains
//    when it gets the CPU back (the paper's method, after [21]). Integer arithmetic: the
//    time a job executes is exactly its demand, whatever the number of preemptions.
//  - Events of one instant are batched: a decision waits one delta cycle, so IRQs raised
//    by other processes at the same instant (irq_if calls) are part of it.
//  - Task states follow paper Fig. 3 (task_state.h): idle -> ready -> running ->
//    (preempted -> running)* -> idle. There is no blocked state; reads never wait.
//  - Deadlines are checked at their instant: a miss is counted and reported; see
//    overrun_policy for what happens to the late job.
//
// Wiring: bind hal_port to the node's HAL (optional: a PE without devices needs none), bind
// the HAL's cpu port to irq_in, set a message_port for inter-node messages, attach an
// observer for traces. Everything must be configured before sc_start.
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <systemc>

#include "rtos/hal/hal_if.h"
#include "rtos/hal/irq_if.h"
#include "rtos/kernel/execution_time.h"
#include "rtos/kernel/job_context.h"
#include "rtos/kernel/output_buffer.h"
#include "rtos/kernel/pe_clock.h"
#include "rtos/kernel/rtos_params.h"
#include "rtos/kernel/shared_memory.h"
#include "rtos/kernel/task_observer.h"
#include "rtos/kernel/task_state.h"
#include "rtos/kernel/tt_activator.h"

namespace tte::rtos {

class rtos : public sc_core::sc_module, public irq_if {
  public:
    SC_HAS_PROCESS(rtos);
    // To the node's HAL (paper: an sc_port parameterised with the HAL interface).
    sc_core::sc_port<hal_if, 1, sc_core::SC_ZERO_OR_MORE_BOUND> hal_port;
    // IRQs (from the HAL's cpu port, or anything else that raises lines).
    sc_core::sc_export<irq_if> irq_in;

    struct counters {
        std::uint64_t releases = 0;            // jobs released (tasks and ISRs)
        std::uint64_t completions = 0;
        std::uint64_t preemptions = 0;
        std::uint64_t deadline_misses = 0;
        std::uint64_t skipped_releases = 0;    // overruns: release found the job still active
        std::uint64_t missed_activations = 0;  // releases jumped over by a forward clock step
        std::uint64_t aborts = 0;
        std::uint64_t irqs = 0;
        std::uint64_t lost_irqs = 0;           // raised while already latched
        std::uint64_t unhandled_irqs = 0;      // no ISR on the line
        std::uint64_t scheduler_runs = 0;
        std::uint64_t context_switches = 0;
        std::uint64_t kernel_activations = 0;  // runs of the kernel process (cost accounting)
    };

    rtos(sc_core::sc_module_name name, const rtos_params& p, pe_clock clock = {});

    void set_message_port(message_port* port) { services_.messages = port; }
    void set_observer(task_observer* o) { observer_ = o; }
    shared_memory& memory() { return memory_; }
    const pe_clock& clock() const { return clock_; }
    // For an independent PE whose own clock a test or a fault steps; call clock_changed() after.
    pe_clock& clock() { return clock_; }
    // The PE clock was corrected (or its reference stepped by the synchronisation service):
    // re-arm the next release and deadline on the corrected clock.
    void clock_changed();
    // The same, for a caller that may be ahead of the kernel (a calendar callback: it must
    // not touch a SystemC event): takes the corrected deadlines and answers true if the
    // armed timers still fire in time; false: clock_changed() is needed, at the kernel's time.
    bool follow_clock();

    // irq_if: request the ISR on `line`.
    void raise(std::uint32_t line) override;

    // --- inspection (tasks first, then ISRs) ---
    std::size_t task_count() const { return slots_.size(); }
    const task_info& task(std::size_t i) const { return slots_[i].info; }
    std::optional<std::uint16_t> find(std::string_view name) const;
    task_state state(std::size_t i) const { return slots_[i].state; }
    std::uint32_t jobs(std::size_t i) const { return slots_[i].count; }
    std::uint64_t deadline_misses(std::size_t i) const { return slots_[i].misses; }
    int priority(std::size_t i) const { return slots_[i].priority; }
    const scheduling_policy& policy() const { return *policy_; }
    const tt_activator& activator() const { return activator_; }
    const counters& stats() const { return stats_; }

  private:
    static constexpr ps_t never = std::numeric_limits<ps_t>::max();
    static constexpr int none = -1;
    enum class cpu_phase : std::uint8_t { idle, scheduling, switching, executing };

    // The run-time state of one task or ISR and of its current job.
    struct slot {
        slot(task_info i, int prio, task_body b, execution_time e)
            : info(std::move(i)), priority(prio), body(std::move(b)), exec(e) {}
        task_info info;
        int priority = 0;
        task_body body;
        execution_time exec;
        task_state state = task_state::idle;
        std::uint32_t count = 0;   // jobs released so far
        ps_t release = 0;          // simulation time
        ps_t release_local = 0;
        ps_t deadline_local = never;
        ps_t deadline = never;     // simulation time
        bool missed = false;
        ps_t demand = 0;           // execution time of the current job
        ps_t remaining = 0;        // of it, not yet executed
        bool irq_latched = false;  // ISR: a request waiting for the ISR to be idle
        std::uint64_t misses = 0;
        output_buffer out;
    };

    void start_of_simulation() override;
    void end_of_elaboration() override;
    void kernel();

    bool release(int i, ps_t now, ps_t release_local, std::uint64_t missed);
    bool check_deadlines(ps_t now);
    bool abort(int i, ps_t now);
    void finish(int i, ps_t now);
    void publish(slot& s, ps_t now);

    void request_scheduler(ps_t now);
    void begin_scheduling(ps_t now);
    void end_scheduling(ps_t now);
    void begin_switch(int next, ps_t now);
    void end_switch(ps_t now);
    void dispatch(int i, ps_t now);
    void execute(ps_t now);
    void pause(ps_t now);
    void settle();
    void arm_timers(ps_t now);
    ps_t release_due_at(ps_t now) const;   // the next release's instant, or never
    ps_t deadline_due_at(ps_t now);        // the earliest deadline's (sets next_deadline_), or never
    void update_deadlines();               // simulation instants of the local deadlines

    int pick() const;
    bool strictly_before(int a, int b) const;   // by ISR band and policy only
    bool outranks(int a, int b) const;          // with the tie-breaks
    job_view view(int i) const;
    void transition(slot& s, task_transition t);
    void emit(const slot& s, task_event_kind k, ps_t when) const;

    rtos_params params_;
    pe_clock clock_;
    std::shared_ptr<const scheduling_policy> policy_;
    tt_activator activator_;
    std::vector<slot> slots_;
    std::vector<std::pair<std::uint32_t, int>> isr_lines_;   // (line, slot), sorted
    shared_memory memory_;
    job_services services_;
    task_observer* observer_ = nullptr;
    counters stats_;

    cpu_phase cpu_ = cpu_phase::idle;
    int current_ = none;     // job holding the CPU (running state)
    int incoming_ = none;    // job being switched in
    ps_t phase_begin_ = 0, phase_end_ = 0;
    ps_t slice_start_ = 0;   // when the current job last got the CPU
    bool latched_ = false;   // an invocation arrived during a context switch
    bool settling_ = false;  // the scheduling decision waits for the next delta
    sc_dt::uint64 settle_delta_ = 0;
    std::uint32_t irqs_latched_ = 0;
    ps_t armed_release_ = -1, armed_deadline_ = -1, next_deadline_ = never;

    sc_core::sc_event exec_done_;     // the current job has consumed its execution time
    sc_core::sc_event phase_done_;    // a kernel phase ends
    sc_core::sc_event release_due_;   // the TT activator's next release
    sc_core::sc_event deadline_due_;  // the earliest pending deadline
    sc_core::sc_event settle_;        // next delta: IRQs and batched decisions
};

} // namespace tte::rtos
