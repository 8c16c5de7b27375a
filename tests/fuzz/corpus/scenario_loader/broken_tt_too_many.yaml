# A TT schedule too large to check: 1 us period over a 100 s cluster cycle.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 9:18: network.cluster_cycle: the TT schedule has 200000000 transmissions

name: tt_too_many
duration: 1 s
network:
  rate: 1 Gbit/s
  cluster_cycle: 100 s
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 us }
