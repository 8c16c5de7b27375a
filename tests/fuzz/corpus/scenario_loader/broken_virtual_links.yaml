# Virtual link problems: duplicate and out-of-range CT-IDs, frame sizes, endpoints, RC keys on a
# TT VL and vice versa, offset >= period, BAG 0, jitter >= BAG, priority, unknown class.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 33:69: network.virtual_links[0].bag: 'bag' applies to RC virtual links only, this
# expect: 34:13: network.virtual_links[1].id: duplicate CT-ID 1 (first at line 33)
# expect: 35:13: network.virtual_links[2].id: must be in 0..65535, got '70000'
# expect: 36:49: network.virtual_links[3].size: frame size must be 64..1518 B (including FCS),
# expect: 36:77: network.virtual_links[3].offset: offset 1 ms must be less than the period 1 ms
# expect: 37:33: network.virtual_links[4].from: the source of a virtual link must be an end
# expect: 37:45: network.virtual_links[4].to[1]: unknown device 'x' in 'to'
# expect: 37:48: network.virtual_links[4].to[2]: destination 'b' is listed twice
# expect: 37:58: network.virtual_links[4].size: frame size must be 64..1518 B (including FCS),
# expect: 37:77: network.virtual_links[4].period: 'period' applies to TT virtual links only,
# expect: 38:41: network.virtual_links[5].to[0]: 'a' is the source of this virtual link
# expect: 38:44: network.virtual_links[5].to[1]: a destination must be an end system, 'sw' is a
# expect: 38:66: network.virtual_links[5].bag: must be greater than 0
# expect: 39:74: network.virtual_links[6].jitter: jitter 1 ms must be less than the BAG 1 ms
# expect: 39:90: network.virtual_links[6].priority: must be in 0..7, got '8'
# expect: 39:103: network.virtual_links[6].interval: must be greater than 0
# expect: 40:23: network.virtual_links[7].class: unknown value 'BE' (expected TT | RC)

name: virtual_links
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
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, bag: 1 ms }
    - { id: 1, class: TT, from: a, to: b, size: 64 B, period: 1 ms, offset: 100 us }
    - { id: 70000, class: TT, from: a, to: b, size: 64 B, period: 1 ms }
    - { id: 3, class: TT, from: a, to: b, size: 32 B, period: 1 ms, offset: 1 ms }
    - { id: 4, class: RC, from: sw, to: [b, x, b], size: 2000 B, bag: 1 ms, period: 1 ms }
    - { id: 5, class: RC, from: a, to: [a, sw], size: 64 B, bag: 0 ms, jitter: 1 ms }
    - { id: 6, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, jitter: 1 ms, priority: 8, interval: 0 s }
    - { id: 7, class: BE, from: a, to: b, size: 64 B }
