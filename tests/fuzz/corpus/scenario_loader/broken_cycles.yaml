# TT periods that do not divide the cluster cycle, and an integration cycle that does not.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 11:22: network.integration_cycle: the integration cycle 4 ms does not divide the
# expect: 21:63: network.virtual_links[1].period: period 3 ms does not divide the cluster cycle
# expect: 22:63: network.virtual_links[2].period: period 20 ms does not divide the cluster cycle

name: cycles
duration: 1 s
network:
  cluster_cycle: 10 ms
  integration_cycle: 4 ms
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 5 ms }
    - { id: 2, class: TT, from: a, to: b, size: 64 B, period: 3 ms, offset: 1 ms }
    - { id: 3, class: TT, from: a, to: b, size: 64 B, period: 20 ms, offset: 2 ms }
