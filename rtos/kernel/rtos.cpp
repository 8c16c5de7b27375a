#include "rtos/kernel/rtos.h"

#include <algorithm>
#include <limits>

#include "rtos/kernel/edf_policy.h"
#include "rtos/kernel/fixed_priority_policy.h"
#include "rtos/kernel/rate_monotonic.h"

namespace tte::rtos {

namespace {
constexpr const char* msg_config = "ttesim/rtos/config";
constexpr const char* msg_irq = "ttesim/rtos/irq";
constexpr const char* msg_publish = "ttesim/rtos/publish";
constexpr const char* msg_state = "ttesim/rtos/state";

std::shared_ptr<const scheduling_policy> make_policy(const rtos_params& p) {
    if (p.policy) return p.policy;
    if (p.scheduler == scheduler_kind::edf) return std::make_shared<edf_policy>();
    return std::make_shared<fixed_priority_policy>();
}
} // namespace

rtos::rtos(sc_core::sc_module_name name, const rtos_params& p, pe_clock clock)
    : sc_core::sc_module(name), hal_port("hal_port"), irq_in("irq_in"), params_(p), clock_(clock),
      policy_(make_policy(p)) {
    const std::vector<std::string> errors = validate(params_);
    if (!errors.empty()) SC_REPORT_ERROR(msg_config, (std::string(this->name()) + ": " + errors.front()).c_str());
    if (params_.scheduler == scheduler_kind::rate_monotonic && !params_.policy) assign_rate_monotonic(params_.tasks);

    const std::string pe = this->name();
    slots_.reserve(params_.tasks.size() + params_.isrs.size());
    std::vector<schedule_entry> table;
    for (const task_params& t : params_.tasks) {
        const auto index = static_cast<std::uint16_t>(slots_.size());
        slots_.emplace_back(task_info{pe, t.name, index, false, t.period, t.relative_deadline()}, t.priority, t.body,
                            execution_time(t.execution, t.bcet, t.wcet, params_.seed, pe + "/" + t.name));
        table.push_back({index, t.period, t.offset});
    }
    for (const isr_params& r : params_.isrs) {
        const auto index = static_cast<std::uint16_t>(slots_.size());
        slots_.emplace_back(task_info{pe, r.name, index, true, 0, 0}, r.priority, r.body,
                            execution_time(execution_model::wcet, r.wcet, r.wcet, params_.seed, pe + "/" + r.name));
        isr_lines_.emplace_back(r.irq, index);
    }
    std::sort(isr_lines_.begin(), isr_lines_.end());
    activator_ = tt_activator(std::move(table));

    services_.memory = &memory_;
    services_.clock = &clock_;
    services_.pe = this->name();
    irq_in.bind(*this);

    SC_METHOD(kernel);
    sensitive << exec_done_ << phase_done_ << release_due_ << deadline_due_ << settle_;
    dont_initialize();
}

void rtos::end_of_elaboration() { services_.hal = hal_port.size() > 0 ? hal_port.operator->() : nullptr; }

void rtos::start_of_simulation() {
    activator_.start(clock_.local_at(now_ps()));
    arm_timers(now_ps());
}

std::optional<std::uint16_t> rtos::find(std::string_view name) const {
    for (const slot& s : slots_)
        if (s.info.name == name) return s.info.index;
    return std::nullopt;
}

// --- the kernel process ------------------------------------------------------------------

void rtos::kernel() {
    ++stats_.kernel_activations;
    const ps_t now = now_ps();
    bool invoke = false;

    // 1. The current job has consumed its execution time.
    if (cpu_ == cpu_phase::executing && now - slice_start_ >= slots_[current_].remaining) {
        slots_[current_].remaining = 0;
        const int done = current_;
        current_ = none;
        cpu_ = cpu_phase::idle;
        finish(done, now);
        invoke = true;
    }
    // 2. Deadlines, after completions: a job finishing at its deadline is in time.
    if (now >= next_deadline_) invoke |= check_deadlines(now);
    // 3. TT releases due on the PE clock.
    activator_.release_due(clock_.local_at(now), [&](std::uint16_t task, ps_t at, std::uint64_t missed) {
        invoke |= release(task, now, at, missed);
    });
    // 4. Latched IRQs whose ISR is idle (also right after it finished).
    if (irqs_latched_ > 0)
        for (const auto& [line, i] : isr_lines_) {
            slot& s = slots_[static_cast<std::size_t>(i)];
            if (!s.irq_latched || is_active(s.state)) continue;
            s.irq_latched = false;
            --irqs_latched_;
            invoke |= release(i, now, clock_.local_at(now), 0);
        }
    // 5. The scheduler is needed.
    if (invoke) request_scheduler(now);
    // 6. Kernel phases that end now.
    if (cpu_ == cpu_phase::scheduling && now >= phase_end_) {
        if (!settling_) settle();
        else if (sc_core::sc_delta_count() != settle_delta_) {
            settling_ = false;
            end_scheduling(now);
        }
    } else if (cpu_ == cpu_phase::switching && now >= phase_end_) {
        end_switch(now);
    }
    arm_timers(now);
}

void rtos::settle() {
    settling_ = true;
    settle_delta_ = sc_core::sc_delta_count();
    settle_.notify(sc_core::SC_ZERO_TIME);
}

void rtos::request_scheduler(ps_t now) {
    switch (cpu_) {
    case cpu_phase::executing: pause(now); begin_scheduling(now); break;
    case cpu_phase::idle: begin_scheduling(now); break;
    case cpu_phase::scheduling: break;   // the decision at the end of the phase sees it
    case cpu_phase::switching: latched_ = true; break;
    }
}

void rtos::begin_scheduling(ps_t now) {
    ++stats_.scheduler_runs;
    cpu_ = cpu_phase::scheduling;
    phase_begin_ = now;
    phase_end_ = now + params_.scheduling_overhead;
    if (params_.scheduling_overhead > 0) phase_done_.notify(to_sc(params_.scheduling_overhead));
    else settle();
}

void rtos::end_scheduling(ps_t now) {
    if (observer_ && now > phase_begin_) observer_->on_kernel(name(), kernel_phase::scheduling, phase_begin_, now);
    const int best = pick();
    if (current_ != none) {
        if (best == none || !strictly_before(best, current_)) {
            execute(now);   // the current job continues
            return;
        }
        slot& s = slots_[static_cast<std::size_t>(current_)];
        transition(s, task_transition::preempt);
        ++stats_.preemptions;
        emit(s, task_event_kind::preempt, now);
        current_ = none;
    }
    if (best == none) {
        cpu_ = cpu_phase::idle;
        return;
    }
    begin_switch(best, now);
}

void rtos::begin_switch(int next, ps_t now) {
    ++stats_.context_switches;
    incoming_ = next;
    cpu_ = cpu_phase::switching;
    phase_begin_ = now;
    phase_end_ = now + params_.context_switch;
    if (params_.context_switch > 0) phase_done_.notify(to_sc(params_.context_switch));
    else end_switch(now);
}

void rtos::end_switch(ps_t now) {
    if (observer_ && now > phase_begin_) observer_->on_kernel(name(), kernel_phase::context_switch, phase_begin_, now);
    const int next = incoming_;
    incoming_ = none;
    if (!is_active(slots_[static_cast<std::size_t>(next)].state)) {   // aborted during the switch
        latched_ = false;
        begin_scheduling(now);
        return;
    }
    current_ = next;
    dispatch(next, now);
    execute(now);
    if (latched_) {
        latched_ = false;
        pause(now);
        begin_scheduling(now);
    }
}

void rtos::dispatch(int i, ps_t now) {
    slot& s = slots_[static_cast<std::size_t>(i)];
    if (s.state == task_state::preempted) {
        transition(s, task_transition::resume);
        emit(s, task_event_kind::resume, now);
        return;
    }
    transition(s, task_transition::dispatch);
    // The software layer: the body runs in zero time; its outputs wait for the finish.
    if (s.body) {
        job_context ctx(services_, s.info.name, s.count, s.release, s.deadline == never ? -1 : s.deadline, s.out);
        s.body(ctx);
    }
    emit(s, task_event_kind::start, now);
}

// The current job executes: wait on the execution event for what remains of its demand.
void rtos::execute(ps_t now) {
    cpu_ = cpu_phase::executing;
    slice_start_ = now;
    exec_done_.notify(to_sc(slots_[static_cast<std::size_t>(current_)].remaining));
}

// The kernel takes the CPU from the current job: cancel its notification, keep the rest.
void rtos::pause(ps_t now) {
    slots_[static_cast<std::size_t>(current_)].remaining -= now - slice_start_;
    exec_done_.cancel();
}

// --- jobs ----------------------------------------------------------------------------------

bool rtos::release(int i, ps_t now, ps_t release_local, std::uint64_t missed) {
    slot& s = slots_[static_cast<std::size_t>(i)];
    stats_.missed_activations += missed;
    if (is_active(s.state)) {
        ++stats_.skipped_releases;
        emit(s, task_event_kind::release_skipped, now);
        return false;
    }
    ++s.count;
    ++stats_.releases;
    transition(s, task_transition::activate);
    s.release = now;
    s.release_local = release_local;
    if (s.info.isr) {
        s.deadline_local = s.deadline = never;
    } else {
        s.deadline_local = release_local + s.info.relative_deadline;
        s.deadline = clock_.sim_at(s.deadline_local);
    }
    s.missed = false;
    s.demand = s.remaining = s.exec.draw();
    s.out.clear();
    emit(s, task_event_kind::release, now);
    return true;
}

void rtos::finish(int i, ps_t now) {
    slot& s = slots_[static_cast<std::size_t>(i)];
    transition(s, task_transition::terminate);
    ++stats_.completions;
    publish(s, now);
    emit(s, task_event_kind::finish, now);
}

void rtos::publish(slot& s, ps_t now) {
    for (const output_buffer::item& it : s.out.items()) {
        switch (it.what) {
        case output_buffer::kind::variable: memory_.set(static_cast<var_id>(it.key), it.value, now); break;
        case output_buffer::kind::message:
            if (!services_.messages) {
                SC_REPORT_ERROR(msg_publish, (std::string(name()) + "." + s.info.name + ": no message port").c_str());
                break;
            }
            services_.messages->send(static_cast<message_id>(it.key), s.out.bytes(it), it.size);
            break;
        case output_buffer::kind::device:
            if (!services_.hal) {
                SC_REPORT_ERROR(msg_publish, (std::string(name()) + "." + s.info.name + ": no HAL bound").c_str());
                break;
            }
            if (!services_.hal->write(it.key, s.out.bytes(it), it.size).ok())
                SC_REPORT_WARNING(msg_publish, (std::string(name()) + "." + s.info.name + ": device write at 0x" +
                                                std::to_string(it.key) + " failed")
                                                   .c_str());
            break;
        }
    }
    s.out.clear();
}

bool rtos::check_deadlines(ps_t now) {
    bool invoke = false;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        slot& s = slots_[i];
        if (!is_active(s.state) || s.missed || s.deadline > now) continue;
        s.missed = true;
        ++s.misses;
        ++stats_.deadline_misses;
        emit(s, task_event_kind::deadline_miss, now);
        if (params_.overrun == overrun_policy::abort_at_deadline) invoke |= abort(static_cast<int>(i), now);
    }
    return invoke;
}

bool rtos::abort(int i, ps_t now) {
    slot& s = slots_[static_cast<std::size_t>(i)];
    if (i == current_) {
        if (cpu_ == cpu_phase::executing) {
            pause(now);
            cpu_ = cpu_phase::idle;
        }
        current_ = none;
    }
    transition(s, task_transition::abort);
    s.out.clear();
    ++stats_.aborts;
    emit(s, task_event_kind::abort, now);
    return true;
}

void rtos::raise(std::uint32_t line) {
    ++stats_.irqs;
    const auto it = std::lower_bound(isr_lines_.begin(), isr_lines_.end(), std::make_pair(line, -1));
    if (it == isr_lines_.end() || it->first != line) {
        ++stats_.unhandled_irqs;
        SC_REPORT_WARNING(msg_irq, (std::string(name()) + ": no ISR for IRQ line " + std::to_string(line)).c_str());
        return;
    }
    slot& s = slots_[static_cast<std::size_t>(it->second)];
    if (s.irq_latched) {
        ++stats_.lost_irqs;
        return;
    }
    s.irq_latched = true;
    ++irqs_latched_;
    settle_.notify(sc_core::SC_ZERO_TIME);
}

// --- ordering --------------------------------------------------------------------------------

job_view rtos::view(int i) const {
    const slot& s = slots_[static_cast<std::size_t>(i)];
    return {s.info.index, s.priority, s.release, s.deadline_local, s.info.period};
}

bool rtos::strictly_before(int a, int b) const {
    const slot& x = slots_[static_cast<std::size_t>(a)];
    const slot& y = slots_[static_cast<std::size_t>(b)];
    if (x.info.isr != y.info.isr) return x.info.isr;
    if (x.info.isr) return x.priority > y.priority;
    return policy_->before(view(a), view(b));
}

bool rtos::outranks(int a, int b) const {
    if (strictly_before(a, b)) return true;
    if (strictly_before(b, a)) return false;
    const slot& x = slots_[static_cast<std::size_t>(a)];
    const slot& y = slots_[static_cast<std::size_t>(b)];
    if (x.release != y.release) return x.release < y.release;
    return a < b;
}

int rtos::pick() const {
    int best = none;
    for (std::size_t i = 0; i < slots_.size(); ++i) {
        const task_state st = slots_[i].state;
        if (st != task_state::ready && st != task_state::preempted) continue;
        if (best == none || outranks(static_cast<int>(i), best)) best = static_cast<int>(i);
    }
    return best;
}

// --- timers ------------------------------------------------------------------------------------

namespace {
constexpr ps_t nothing_due = std::numeric_limits<ps_t>::max();   // rtos::never

// An event armed at `armed` (-1: none) for `due` (nothing_due: none) can stay as it is: it
// fires in time (an event armed early, early_arm_instant, or for an instant that a clock
// correction has moved later, wakes the kernel, which finds nothing due and arms again), or
// nothing is due and it is not pending.
bool stays_armed(ps_t armed, ps_t due, ps_t now) {
    return due == nothing_due ? armed <= now : armed_in_time(armed, due, now);
}

// Arm `e` for `due` unless it can stay as it is; `armed` follows.
void arm_for(sc_core::sc_event& e, ps_t& armed, ps_t due, ps_t now, const pe_clock& clock) {
    if (stays_armed(armed, due, now)) {
        if (armed <= now) armed = -1;   // it has fired, or was not armed
        return;
    }
    e.cancel();
    if (due == nothing_due) {
        armed = -1;
        return;
    }
    armed = early_arm_instant(due, now, clock);
    e.notify(to_sc(armed - now));
}
} // namespace

ps_t rtos::release_due_at(ps_t now) const {
    const ps_t next_local = activator_.next_release();
    return next_local == tt_activator::never ? never : std::max(clock_.sim_at(next_local), now);
}

ps_t rtos::deadline_due_at(ps_t now) {
    next_deadline_ = never;
    for (const slot& s : slots_)
        if (is_active(s.state) && !s.missed && s.deadline < next_deadline_) next_deadline_ = s.deadline;
    return next_deadline_ == never ? never : std::max(next_deadline_, now);
}

void rtos::arm_timers(ps_t now) {
    arm_for(release_due_, armed_release_, release_due_at(now), now, clock_);
    arm_for(deadline_due_, armed_deadline_, deadline_due_at(now), now, clock_);
}

void rtos::update_deadlines() {
    for (slot& s : slots_)
        if (is_active(s.state) && !s.info.isr) s.deadline = clock_.sim_at(s.deadline_local);
}

bool rtos::follow_clock() {
    const ps_t now = now_ps();
    update_deadlines();
    return stays_armed(armed_release_, release_due_at(now), now) &&
           stays_armed(armed_deadline_, deadline_due_at(now), now);
}

void rtos::clock_changed() {
    update_deadlines();
    arm_timers(now_ps());
}

// --- states and observers ------------------------------------------------------------------------

void rtos::transition(slot& s, task_transition t) {
    const std::optional<task_state> next = next_state(s.state, t);
    if (!next) {
        SC_REPORT_ERROR(msg_state, (std::string(name()) + "." + s.info.name + ": no transition " + to_string(t) +
                                    " from " + to_string(s.state))
                                       .c_str());
        return;
    }
    s.state = *next;
}

void rtos::emit(const slot& s, task_event_kind k, ps_t when) const {
    if (!observer_) return;
    task_event e;
    e.kind = k;
    e.when = when;
    e.job = s.count;
    e.deadline = s.deadline == never ? -1 : s.deadline;
    e.execution = s.demand;
    observer_->on_task_event(s.info, e);
}

} // namespace tte::rtos
