# An RC virtual link with a BAG of 1 ps (10^12 frames per second).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:60: network.virtual_links[0].bag: 1 ps is shorter than 672 ns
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
    - { id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ps }
