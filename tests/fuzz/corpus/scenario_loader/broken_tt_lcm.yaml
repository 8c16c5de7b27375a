# TT periods whose least common multiple (the default cluster cycle) overflows.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 18:63: network.virtual_links[2].period: the least common multiple of the TT periods is

name: tt_lcm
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
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 999983 us }
    - { id: 2, class: TT, from: a, to: b, size: 64 B, period: 999979 us, offset: 1 ms }
    - { id: 3, class: TT, from: a, to: b, size: 64 B, period: 999961 us, offset: 2 ms }
