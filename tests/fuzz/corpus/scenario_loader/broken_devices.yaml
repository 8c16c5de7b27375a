# Device problems: duplicate or malformed names, unknown kind, bad/multicast/duplicate MACs,
# switch-only keys on an end system, bad policy and queue sizes.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 20:36: network.devices[0].latency: 'latency' applies to switches only
# expect: 20:51: network.devices[0].forwarding: 'forwarding' applies to switches only
# expect: 21:15: network.devices[1].name: duplicate device name 'a' (first at line 20)
# expect: 22:15: network.devices[2].name: device name 'b.1' may only contain letters,
# expect: 23:24: network.devices[3].kind: unknown value 'router' (expected end_system |
# expect: 24:41: network.devices[4].mac: '0A-00-00-00-00' is not a MAC address
# expect: 25:41: network.devices[5].mac: a device MAC must be unicast (bit 0 of the
# expect: 26:41: network.devices[6].mac: device 'f' has the same MAC 0A-00-00-00-00-01
# expect: 27:41: network.devices[7].policy: unknown value 'fastest' (expected timely_block
# expect: 27:60: network.devices[7].be_queue: must be in 1..4294967295, got '0'
# expect: 27:73: network.devices[7].rc_queue: negative integer '-1' is not allowed

name: devices
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system, latency: 1 us, forwarding: static }
    - { name: a, kind: end_system }
    - { name: b.1, kind: end_system }
    - { name: c, kind: router }
    - { name: d, kind: end_system, mac: 0A-00-00-00-00 }
    - { name: e, kind: end_system, mac: 01-00-5E-00-00-01 }
    - { name: f, kind: end_system, mac: 0A-00-00-00-00-01 }
    - { name: sw, kind: switch, policy: fastest, be_queue: 0, rc_queue: -1 }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [d, sw], length: 1 m }
    - { ends: [e, sw], length: 1 m }
    - { ends: [f, sw], length: 1 m }
