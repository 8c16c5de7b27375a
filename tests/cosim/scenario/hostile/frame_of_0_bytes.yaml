# A TT frame of 0 bytes.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:49: network.virtual_links[0].size: frame size must be 64..1518 B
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
    - { id: 1, class: TT, from: a, to: b, size: 0 B, period: 1 ms }
