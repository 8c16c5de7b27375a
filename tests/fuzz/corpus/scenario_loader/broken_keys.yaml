# Unknown keys at every level (with did-you-mean hints), a duplicate key, a non-scalar key;
# a misspelt required key also reads as missing.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 20:1: plants: unknown key 'plants' (did you mean 'plant'?); allowed: name, duration,
# expect: 21:1: name: duplicate key 'name' (first at line 18)
# expect: 23:3: network.clocks: unknown key 'clocks' (did you mean 'clock'?); allowed: rate,
# expect: 25:36: network.devices[0].role: unknown key 'role'; allowed: name, kind, mac,
# expect: 29:7: network.links[0]: missing 'length' (e.g. 20 m) or 'delay' (e.g.
# expect: 29:24: network.links[0].lenght: unknown key 'lenght' (did you mean 'length'?);
# expect: 32:7: network.virtual_links[0].period: missing required key 'period'
# expect: 32:55: network.virtual_links[0].perod: unknown key 'perod' (did you mean 'period'?);
# expect: 41:13: network.virtual_links[1].schedule.sw: expected 'window' and/or 'send'
# expect: 41:15: network.virtual_links[1].schedule.sw.windows: unknown key 'windows' (did you mean
# expect: 43:25: network.best_effort[0].sizes: unknown key 'sizes' (did you mean 'size'?);
# expect: 44:3: <document>: a key must be a plain name, got a list
# expect: 47:3: traces.csv: unknown key 'csv'; allowed: pcap, snaplen, stats

name: keys
duration: 1 s
plants: {}
name: again
network:
  clocks: { min_ppm: 5 ppm }
  devices:
    - { name: a, kind: end_system, role: SM }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], lenght: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links:
    - { id: 1, class: TT, from: a, to: b, size: 64 B, perod: 1 ms }
    - id: 2
      class: TT
      from: a
      to: b
      size: 64 B
      period: 1 ms
      offset: 500 us
      schedule:
        sw: { windows: [0 us, 1 us] }
  best_effort:
    - { from: a, to: b, sizes: 64 B, size: 64 B, load: 10 % }
? [complex, key]
: 1
traces:
  csv: [x]
