# A random interval that may be 0: infinitely many frames per second.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:47: network.best_effort[0].interval: the interval must be greater than 0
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
    - { from: a, to: b, size: 64 B, interval: "uniform(0 s, 1 ms)" }
