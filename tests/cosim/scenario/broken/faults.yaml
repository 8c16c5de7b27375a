# Fault problems: unknown device or link, a link that does not exist, times after the end or
# out of order, a fault that is both or neither kind, keys of the other kind, bad values.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 30:26: faults[0].device: unknown device 'ghost'
# expect: 31:35: faults[1].fail: unknown value 'loud' (expected silent | restart)
# expect: 32:43: faults[2].until: 'until' does not apply to fail: silent
# expect: 33:11: faults[3].at: at 100 ms must be before the end of the simulation (duration 100 ms)
# expect: 34:28: faults[4].link[1]: unknown device 'nowhere'
# expect: 35:24: faults[5].link: no link between 'a' and 'b'
# expect: 36:24: faults[6].link: a link has exactly two ends, got 3
# expect: 37:25: faults[7].until: until 20 ms must be after at 20 ms
# expect: 38:25: faults[8].until: until 100 ms must be before the end of the simulation (duration 100 ms)
# expect: 39:39: faults[9].down: 'down: false' is no fault: a link fault takes the link down
# expect: 39:46: faults[9].fail: 'fail' applies to device faults only
# expect: 40:29: faults[10].link: give either 'device' (fail: silent) or 'link' (down: true), not both
# expect: 41:5: faults[11]: missing 'device' (e.g. device: sm3, fail: silent) or 'link' (e.g. link:
# expect: 42:5: faults[12].at: missing required key 'at'

name: faults
duration: 100 ms
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
faults:
  - { at: 10 ms, device: ghost, fail: silent }
  - { at: 10 ms, device: a, fail: loud }
  - { at: 10 ms, device: a, fail: silent, until: 20 ms }
  - { at: 100 ms, device: b, fail: silent }
  - { at: 10 ms, link: [a, nowhere], down: true }
  - { at: 10 ms, link: [a, b], down: true }
  - { at: 10 ms, link: [a, sw, b], down: true }
  - { at: 20 ms, until: 20 ms, link: [a, sw], down: true }
  - { at: 20 ms, until: 100 ms, link: [b, sw], down: true }
  - { at: 20 ms, link: [a, sw], down: false, fail: silent }
  - { at: 20 ms, device: a, link: [a, sw] }
  - { at: 20 ms }
  - { device: a, fail: silent }
  - { at: 10 ms, link: [b, sw], down: true }
  - { at: 5 ms, until: 95 ms, link: [sw, a], down: true }
  - { at: 0 ms, device: sw, fail: silent }
