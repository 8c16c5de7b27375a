# Values of the wrong YAML shape: maps, lists and scalars where something else is expected.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 17:7: name: expected a name, got a map
# expect: 18:11: duration: expected a time with a unit, e.g. '10 ms', got
# expect: 19:7: seed: '1.5' is not an integer (decimal, or
# expect: 21:14: network.precision: expected a time with a unit, e.g. '10 ms', got
# expect: 22:11: network.policy: expected timely_block | shuffling |
# expect: 27:7: network.devices[3]: expected a device map, e.g. { name: node1,
# expect: 31:15: network.links[2].ends: expected a list of the two device names [a,
# expect: 33:40: network.virtual_links[0].to: expected a device name or a list of names, got
# expect: 34:33: network.virtual_links[1].from: expected a name, got a list
# expect: 34:81: network.virtual_links[1].schedule: expected a map from device name to { window:
# expect: 35:16: network.best_effort: expected a list of best-effort flows, got '3'
# expect: 37:9: traces.pcap: expected a device name or a list of names, got
# expect: 38:10: traces.stats: expected true or false, got a list

name: { a: 1 }
duration: [1 s]
seed: 1.5
network:
  precision: [1 ns]
  policy: { a: 1 }
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
    - just_a_name
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: sw, length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: { b: 1 }, size: 64 B, period: 1 ms }
    - { id: 2, class: TT, from: [a], to: b, size: 64 B, period: 1 ms, schedule: [sw] }
  best_effort: 3
traces:
  pcap: { sw: 1 }
  stats: [true]
