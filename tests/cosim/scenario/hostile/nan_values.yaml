# NaN as a time, a drift and a percentage, in the spellings YAML and C use.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 10:43: network.devices[0].drift: 'nan ppm' is not a number with a unit
# expect: 16:14: network.precision: '.nan' is not a number with a unit
# expect: 18:43: network.best_effort[0].load: 'NaN %' is not a number with a unit
name: hostile
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system, drift: nan ppm }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  precision: .nan
  best_effort:
    - { from: a, to: b, size: 64 B, load: NaN % }
