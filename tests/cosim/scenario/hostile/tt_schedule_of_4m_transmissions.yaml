# Two TT periods of about 1 s whose least common multiple (the cluster cycle) is 11.6 days:
# 2 VLs x 2 hops x ~10^6 transmissions to check, over the limit of 1000000 (a fuzzing find).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 16:7: network.virtual_links[0]: the TT schedule has 3999880 transmissions per cluster cycle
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
    - { id: 2, class: TT, from: a, to: b, size: 64 B, period: 999979 us, offset: 1 ms }
    - { id: 3, class: TT, from: a, to: b, size: 64 B, period: 999961 us, offset: 2 ms }
