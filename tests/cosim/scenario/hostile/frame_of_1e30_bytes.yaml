# A frame of 10^30 bytes.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:47: network.best_effort[0].size: '1000000000000000000000000000000 B' is too large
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
    - { from: a, to: b, interval: 1 ms, size: 1000000000000000000000000000000 B }
