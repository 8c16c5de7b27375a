#pragma once
// The task set of the hand-computed schedules (fixed priority, EDF, overheads):
//
//   task  priority  period  offset  WCET     (relative deadline = period)
//   T1    3         10 ms   2 ms    1 ms
//   T2    2         10 ms   1 ms    3 ms
//   T3    1         20 ms   0       4 ms
//   ISR   (IRQ 7)   -       -       250 us   IRQs at 500 us and 2500 us
//
// Utilisation 0.1 + 0.3 + 0.2 = 0.6 (+ the ISR). The IRQ at 500 us preempts T3, the one at
// 2500 us preempts whatever runs then (T1 under fixed priority, T2 under EDF).
#include <memory>

#include "rtos/hal/hal.h"
#include "rtos/kernel/rtos.h"
#include "tests/rtos/rtos_test_support.h"

namespace tte::rtos::test {

constexpr std::uint32_t isr_line = 7;

inline rtos_params three_tasks(scheduler_kind k, ps_t scheduling = 0, ps_t context_switch = 0) {
    rtos_params p;
    p.scheduler = k;
    p.scheduling_overhead = scheduling;
    p.context_switch = context_switch;
    p.tasks = {
        {"T1", ms(10), ms(2), 0, ms(1), 0, execution_model::wcet, 3, {}},
        {"T2", ms(10), ms(1), 0, ms(3), 0, execution_model::wcet, 2, {}},
        {"T3", ms(20), 0, 0, ms(4), 0, execution_model::wcet, 1, {}},
    };
    p.isrs = {{"ISR", isr_line, us(250), 0, {}}};
    return p;
}

// One PE with its HAL and the IRQ stimulus, run for `duration`.
struct three_task_bench {
    task_recorder rec;
    rtos pe;
    hal h;
    irq_source irqs;

    explicit three_task_bench(const rtos_params& p)
        : pe("pe", p), h("hal"), irqs("irqs", isr_line, {us(500), us(2500)}) {
        pe.hal_port.bind(h);
        h.cpu.bind(pe.irq_in);
        irqs.irq.bind(h.irq_in);
        pe.set_observer(&rec);
    }
    void run(ps_t duration) { sc_core::sc_start(to_sc(duration)); }
};

} // namespace tte::rtos::test
