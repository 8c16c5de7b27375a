# A clock whose drift changes every picosecond.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 14:44: network.clock.walk.every: 1 ps is shorter than 1 us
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
  clock: { max_ppm: 10 ppm, walk: { every: 1 ps, step: 1 ppm } }
