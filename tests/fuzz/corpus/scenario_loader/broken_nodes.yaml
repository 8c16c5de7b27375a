# Node problems: an unknown end system, a switch as node, bad rtos values, drift on a
# synchronized PE, an unknown component, a period that does not divide the cluster cycle, a
# sent VL that starts elsewhere, a read VL not delivered here, an unknown VL, offset/bcet/
# deadline out of range, utilisation > 1, a duplicate task name.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 38:3: nodes.ghost: unknown end system 'ghost': a node is keyed by the name of its end system
# expect: 40:3: nodes.sw: 'sw' is a switch: only end systems carry a processing element
# expect: 43:24: nodes.a.rtos.scheduler: unknown value 'round_robin' (expected fixed_priority | rate_monotonic | edf)
# expect: 43:80: nodes.a.rtos.drift: 'drift' applies to clock: independent only (a synchronized PE runs on its end system's clock)
# expect: 45:32: nodes.a.tasks[0].component: unknown component 'pid' (built in: counter,
# expect: 46:29: nodes.a.tasks[1].period: period 3 ms does not divide the cluster cycle 10 ms
# expect: 47:69: nodes.a.tasks[2].sends[0]: virtual link 11 starts at 'b' (line 36), not at this node 'a': a task sends only VLs of its own end system
# expect: 47:82: nodes.a.tasks[2].reads[0]: virtual link 10 is not delivered to 'a' (line 35): add it to the VL's 'to' or read another VL
# expect: 47:86: nodes.a.tasks[2].reads[1]: unknown virtual link 99
# expect: 48:43: nodes.a.tasks[3].offset: offset 1 ms must be less than the period 1 ms
# expect: 48:68: nodes.a.tasks[3].bcet: bcet 30 us must not exceed the wcet 20 us
# expect: 48:85: nodes.a.tasks[3].deadline: deadline 2 ms must not exceed the period 1 ms
# expect: 52:7: nodes.b.tasks: the tasks of node 'b' need a utilisation of 1.050 (sum of wcet / period) > 1: the PE cannot run them
# expect: 57:9: nodes.c.tasks[1]: duplicate task name 't' on node 'c' (first at line 56)

name: nodes
duration: 10 ms
network:
  cluster_cycle: 10 ms
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [c, sw], length: 1 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: [b], size: 64 B, period: 1 ms, offset: 500 us }
    - { id: 11, class: RC, from: b, to: [a], size: 64 B, bag: 1 ms }
nodes:
  ghost:
    tasks: [ { name: t, period: 1 ms, wcet: 10 us, priority: 1 } ]
  sw:
    tasks: [ { name: t, period: 1 ms, wcet: 10 us, priority: 1 } ]
  a:
    rtos: { scheduler: round_robin, context_switch: 5 us, clock: synchronized, drift: 20 ppm }
    tasks:
      - { name: t1, component: pid, period: 1 ms, wcet: 10 us, priority: 1 }
      - { name: t2, period: 3 ms, wcet: 10 us, priority: 1 }
      - { name: t3, period: 1 ms, wcet: 10 us, priority: 1, sends: [11], reads: [10, 99] }
      - { name: t4, period: 1 ms, offset: 1 ms, wcet: 20 us, bcet: 30 us, deadline: 2 ms, priority: 1 }
  b:
    rtos: { scheduler: edf, clock: independent, drift: 20 ppm }
    tasks:
      - { name: t1, period: 1 ms, wcet: 600 us, priority: 1, reads: [10], sends: [11] }
      - { name: t2, period: 2 ms, wcet: 900 us, priority: 2 }
  c:
    tasks:
      - { name: t, period: 1 ms, wcet: 10 us, priority: 1 }
      - { name: t, period: 1 ms, wcet: 10 us, priority: 1 }

