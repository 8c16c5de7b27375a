# A load of 10^30 %.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:43: network.best_effort[0].load: unknown unit 'e30 %'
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
    - { from: a, to: b, size: 64 B, load: 1e30 % }
