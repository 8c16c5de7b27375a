# A duration of 2^63 ps, one more than a 64-bit picosecond count holds.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 5:11: duration: '9223372036854775808 ps' is too large
name: hostile
duration: 9223372036854775808 ps
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
