# two_node_loop — a state message from a task on one node to a task on another, through a
# switch (issue 4, the two-node check; tests/cosim/elab/two_node_loop_test.cpp asserts it).
#
#      a ---- 20 m (100 ns) ---- sw ---- 10 m (50 ns) ---- b
#   100 Mbit/s full duplex, perfect clocks, no synchronisation, switch latency 8 us
#
# Node a: task `producer` (component counter: sends {job number, start time} on VL 200),
#   released at k ms; scheduling 2 us + context switch 5 us -> starts at k ms + 7 us, runs its
#   WCET 100 us -> finishes (publishes the value) at k ms + 107 us.
# VL 200: TT a -> sw -> b, 64 B, period 1 ms, offset 200 us (after the producer's finish):
#   a sends 200 us .. 205.76 us (64 B + 8 B preamble/SFD at 100 Mbit/s = 5.76 us), sw receives
#   the last bit at 205.86 us, sends at 205.86 + 8 = 213.86 us, b receives the last bit at
#   213.86 + 5.76 + 0.05 = 219.67 us.
# Node b: task `consumer` (component counter, reads VL 200) released at k ms + 300 us, starts
#   at k ms + 307 us and reads the value a wrote in the same period (job k+1 of both tasks).
name: two_node_loop
duration: 10 ms
seed: 1

network:
  rate: 100 Mbit/s
  cluster_cycle: 1 ms
  switch_latency: 8 us

  devices:
    - { name: a,  kind: end_system }
    - { name: b,  kind: end_system }
    - { name: sw, kind: switch }

  links:
    - { ends: [a, sw], length: 20 m }
    - { ends: [b, sw], length: 10 m }

  virtual_links:
    - { id: 200, class: TT, from: a, to: [b], size: 64 B, period: 1 ms, offset: 200 us }

nodes:
  a:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: producer, component: counter, period: 1 ms, offset: 0 us, wcet: 100 us, priority: 1, sends: [200] }
  b:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: consumer, component: counter, period: 1 ms, offset: 300 us, wcet: 50 us, priority: 1, reads: [200] }
