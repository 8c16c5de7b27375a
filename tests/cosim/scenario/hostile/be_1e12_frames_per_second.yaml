# A best-effort flow of 10^12 frames per second (every picosecond).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:47: network.best_effort[0].interval: '1 ps': 1 ps is shorter than 672 ns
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
  best_effort:
    - { from: a, to: b, size: 64 B, interval: 1 ps }
