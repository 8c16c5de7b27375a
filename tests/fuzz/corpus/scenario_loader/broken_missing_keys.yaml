# Required keys missing at every level (positions are those of the enclosing map).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 17:1: name: missing required key 'name'
# expect: 17:1: duration: missing required key 'duration'
# expect: 22:7: network.devices[3].kind: missing required key 'kind'
# expect: 26:7: network.links[2].ends: missing required key 'ends'
# expect: 28:7: network.virtual_links[0].id: missing required key 'id'
# expect: 29:7: network.virtual_links[1].class: missing required key 'class'
# expect: 30:7: network.virtual_links[2].size: missing required key 'size'
# expect: 30:7: network.virtual_links[2].period: missing required key 'period'
# expect: 31:7: network.virtual_links[3].bag: missing required key 'bag'
# expect: 32:7: network.virtual_links[4].from: missing required key 'from'
# expect: 32:7: network.virtual_links[4].to: missing required key 'to'
# expect: 34:7: network.best_effort[0].from: missing required key 'from'
# expect: 34:7: network.best_effort[0].size: missing required key 'size'

network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
    - { name: sw2 }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { length: 1 m }
  virtual_links:
    - { class: TT, from: a, to: b, size: 64 B, period: 1 ms }
    - { id: 2, from: a, to: b, size: 64 B }
    - { id: 3, class: TT, from: a, to: b }
    - { id: 4, class: RC, from: a, to: b, size: 64 B }
    - { id: 5, class: RC, size: 64 B, bag: 1 ms }
  best_effort:
    - { to: b, load: 10 % }
