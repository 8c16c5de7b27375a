# network.clock problems (min above max, a tick without a unit, a bad random walk) and bad
# fixed drifts of devices (no unit, unknown unit, too large).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 18:14: network.clock.min_ppm: min_ppm 60 ppm is greater than max_ppm 50 ppm
# expect: 20:11: network.clock.tick: missing unit in '80' (expected ps,
# expect: 21:11: network.clock.walk.step: missing required key 'step'
# expect: 21:20: network.clock.walk.every: must be greater than 0
# expect: 21:26: network.clock.walk.steps: unknown key 'steps' (did you mean 'step'?); allowed: every, step, max
# expect: 21:45: network.clock.walk.max: the walk's max 20 ppm is less than max_ppm 50 ppm
# expect: 23:43: network.devices[0].drift: missing unit in '40' (expected ppm)
# expect: 24:43: network.devices[1].drift: unknown unit 'ppb' in '5 ppb' (expected ppm)
# expect: 25:43: network.devices[2].drift: '-1000000 ppm' is too large (a drift must be less than 1000000 ppm)

name: sync_clock
duration: 1 s
network:
  clock:
    min_ppm: 60 ppm
    max_ppm: 50 ppm
    tick: 80
    walk: { every: 0 ms, steps: 1 ppm, max: 20 ppm }
  devices:
    - { name: a, kind: end_system, drift: 40 }
    - { name: b, kind: end_system, drift: 5 ppb }
    - { name: c, kind: end_system, drift: -1000000 ppm }
    - { name: sw, kind: switch, drift: -12.5 ppm }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [c, sw], length: 1 m }
