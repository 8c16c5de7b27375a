# An RC application producing a frame every nanosecond.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:76: network.virtual_links[0].interval: 1 ns is shorter than 672 ns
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
    - { id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, interval: 1 ns }
