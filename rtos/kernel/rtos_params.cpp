#include "rtos/kernel/rtos_params.h"

#include <set>

#include "rtos/kernel/task_observer.h"

namespace tte::rtos {

const char* to_string(scheduler_kind k) {
    switch (k) {
    case scheduler_kind::fixed_priority: return "fixed_priority";
    case scheduler_kind::rate_monotonic: return "rate_monotonic";
    case scheduler_kind::edf: return "edf";
    }
    return "?";
}

const char* to_string(overrun_policy p) {
    switch (p) {
    case overrun_policy::skip_release: return "skip_release";
    case overrun_policy::abort_at_deadline: return "abort_at_deadline";
    }
    return "?";
}

const char* to_string(execution_model m) {
    switch (m) {
    case execution_model::wcet: return "wcet";
    case execution_model::uniform: return "uniform";
    }
    return "?";
}

const char* to_string(task_event_kind k) {
    switch (k) {
    case task_event_kind::release: return "release";
    case task_event_kind::start: return "start";
    case task_event_kind::preempt: return "preempt";
    case task_event_kind::resume: return "resume";
    case task_event_kind::finish: return "finish";
    case task_event_kind::deadline_miss: return "deadline_miss";
    case task_event_kind::release_skipped: return "release_skipped";
    case task_event_kind::abort: return "abort";
    }
    return "?";
}

const char* to_string(kernel_phase p) {
    switch (p) {
    case kernel_phase::scheduling: return "scheduling";
    case kernel_phase::context_switch: return "context_switch";
    }
    return "?";
}

double utilisation(const rtos_params& p) {
    double u = 0;
    for (const task_params& t : p.tasks)
        if (t.period > 0) u += static_cast<double>(t.wcet) / static_cast<double>(t.period);
    return u;
}

std::vector<std::string> validate(const rtos_params& p) {
    std::vector<std::string> errors;
    std::set<std::string> names;
    auto where = [](const char* list, std::size_t i, const std::string& name) {
        return std::string(list) + "[" + std::to_string(i) + "] (" + name + "): ";
    };
    for (std::size_t i = 0; i < p.tasks.size(); ++i) {
        const task_params& t = p.tasks[i];
        const std::string at = where("tasks", i, t.name);
        if (t.name.empty()) errors.push_back(at + "a task needs a name");
        if (!names.insert(t.name).second) errors.push_back(at + "duplicate name");
        if (t.period <= 0) errors.push_back(at + "period must be > 0");
        if (t.offset < 0) errors.push_back(at + "offset must be >= 0");
        if (t.deadline < 0) errors.push_back(at + "deadline must be >= 0");
        if (t.period > 0 && t.deadline > t.period) errors.push_back(at + "deadline must not exceed the period");
        if (t.wcet <= 0) errors.push_back(at + "wcet must be > 0");
        if (t.execution == execution_model::uniform && (t.bcet <= 0 || t.bcet > t.wcet))
            errors.push_back(at + "bcet must be in (0, wcet]");
    }
    std::set<std::uint32_t> lines;
    for (std::size_t i = 0; i < p.isrs.size(); ++i) {
        const isr_params& r = p.isrs[i];
        const std::string at = where("isrs", i, r.name);
        if (r.name.empty()) errors.push_back(at + "an ISR needs a name");
        if (!names.insert(r.name).second) errors.push_back(at + "duplicate name");
        if (r.wcet <= 0) errors.push_back(at + "wcet must be > 0");
        if (!lines.insert(r.irq).second) errors.push_back(at + "IRQ line " + std::to_string(r.irq) + " has two ISRs");
    }
    if (p.scheduling_overhead < 0) errors.push_back("scheduling_overhead must be >= 0");
    if (p.context_switch < 0) errors.push_back("context_switch must be >= 0");
    if (p.tasks.size() + p.isrs.size() > 65535) errors.push_back("too many tasks");
    return errors;
}

} // namespace tte::rtos
