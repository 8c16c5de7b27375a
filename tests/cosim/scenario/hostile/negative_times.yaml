# A negative send offset and a negative start.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 16:77: network.virtual_links[0].offset: negative time '-5 us' is not allowed
# expect: 18:60: network.best_effort[0].start: negative time '-1 ms' is not allowed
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
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, offset: -5 us }
  best_effort:
    - { from: a, to: b, size: 64 B, interval: 1 ms, start: -1 ms }
