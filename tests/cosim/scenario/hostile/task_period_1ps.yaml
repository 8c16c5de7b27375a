# A task released every picosecond.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 17:28: nodes.a.tasks[0].period: 1 ps is shorter than 1 us
name: hostile
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
nodes:
  a:
    tasks:
      - { name: t, period: 1 ps, wcet: 1 ps }
