# Integers beyond 64 bits: the seed (2^64) and a queue of 10^20 frames.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 7:7: seed: '18446744073709551616' is too large
# expect: 16:13: network.be_queue: '100000000000000000000' is too large
name: hostile
duration: 1 s
seed: 18446744073709551616
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  be_queue: 100000000000000000000
