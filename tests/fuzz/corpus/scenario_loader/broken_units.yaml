# Missing units, unknown units, values finer than the resolution, negative and out-of-range values.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 15:11: duration: missing unit in '100' (expected ps, ns, us,
# expect: 17:9: network.rate: unknown unit 'Mb/s' in '100 Mb/s' (expected
# expect: 18:14: network.ct_marker: must be in 0..4294967295, got '0x1FFFFFFFF'
# expect: 19:19: network.switch_latency: unknown unit 'usec' in '8 usec' (expected ps,
# expect: 20:14: network.precision: '0.5 ps' is finer than 1 ps
# expect: 26:32: network.links[0].length: missing unit in '20' (expected mm, cm, m, km)
# expect: 27:31: network.links[1].delay: negative time '-5 ns' is not allowed
# expect: 29:49: network.virtual_links[0].size: missing unit in '64' (expected B, byte, bytes)
# expect: 29:61: network.virtual_links[0].period: unknown unit 'mss' in '5 mss' (expected ps,
# expect: 31:43: network.best_effort[0].load: missing unit in '35' (expected %)

name: units
duration: 100
network:
  rate: 100 Mb/s
  ct_marker: 0x1FFFFFFFF
  switch_latency: 8 usec
  precision: 0.5 ps
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 20 }
    - { ends: [b, sw], delay: -5 ns }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64, period: 5 mss }
  best_effort:
    - { from: a, to: b, size: 64 B, load: 35 }
