# A duration of 31 days: representable, but local clocks running up to twice as fast would
# leave 64-bit picoseconds; the longest run is 30 days.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 6:11: duration: duration 2678400 s is longer than the longest run, 30 days
name: hostile
duration: 2678400 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
