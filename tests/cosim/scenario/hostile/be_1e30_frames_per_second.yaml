# A best-effort flow of 10^30 frames per second, in exponent notation (no unit allows it).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:47: network.best_effort[0].interval: unknown unit 'e-30 s'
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
    - { from: a, to: b, size: 64 B, interval: 1e-30 s }
