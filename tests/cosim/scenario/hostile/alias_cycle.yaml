# A list that contains itself by an alias: a cycle, not a tree.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 14:89: network.virtual_links[0].route: an alias inside the node it refers to
name: hostile
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links: &v [ { id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: *v } ]
