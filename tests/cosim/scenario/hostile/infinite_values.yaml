# Infinity as the duration and as the seed.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 6:11: duration: '.inf' is not a number with a unit
# expect: 7:7: seed: 'inf' is not an integer
name: hostile
duration: .inf
seed: inf
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
