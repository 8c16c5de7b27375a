# Routes that are not paths of links: wrong start, missing link, wrong end, an end system inside,
# a device twice, a destination without route, unreachable destinations, routes that do not form
# a tree, two routes to one destination, malformed routes. VL 13 is a valid multicast route.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 41:74: network.virtual_links[0].route[0]: the route starts at 's1', not at the source
# expect: 42:77: network.virtual_links[1].route[1]: no link between 'a' and 's2'
# expect: 43:85: network.virtual_links[2].route[3]: the route ends at 'c', which is not a
# expect: 44:85: network.virtual_links[3].route[3]: end system 'c' cannot forward: only switches
# expect: 44:88: network.virtual_links[3].route[4]: device 's2' appears twice in the route
# expect: 45:85: network.virtual_links[4].route[3]: device 's1' appears twice in the route
# expect: 46:78: network.virtual_links[5].route: destination 'c' has no route
# expect: 47:40: network.virtual_links[6].to: destination 'e' is unreachable from 'a'
# expect: 48:107: network.virtual_links[7].route[1][3]: 's2' is reached from both 's1' and 's3': the
# expect: 49:106: network.virtual_links[8].route[1][4]: a second route to 'b'
# expect: 50:74: network.virtual_links[9].route: expected a route: a list of device names, or a
# expect: 51:75: network.virtual_links[10].route[0]: a route needs at least the source and a
# expect: 52:82: network.virtual_links[11].route[2]: unknown device 'zz' in the route
# expect: 55:22: network.best_effort[0].to: destination 'e' is unreachable from 'a'

name: routes
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: e, kind: end_system }
    - { name: s1, kind: switch }
    - { name: s2, kind: switch }
    - { name: s3, kind: switch }
    - { name: s4, kind: switch }
  links:
    - { ends: [a, s1], length: 1 m }
    - { ends: [s1, s2], length: 1 m }
    - { ends: [s1, s3], length: 1 m }
    - { ends: [s3, s2], length: 1 m }
    - { ends: [s2, b], length: 1 m }
    - { ends: [s2, c], length: 1 m }
    - { ends: [e, s4], length: 1 m }
  virtual_links:
    - { id: 1, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [s1, s2, b] }
    - { id: 2, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [a, s2, b] }
    - { id: 3, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [a, s1, s2, c] }
    - { id: 4, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [a, s1, s2, c, s2, b] }
    - { id: 5, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [a, s1, s3, s1, s2, b] }
    - { id: 6, class: RC, from: a, to: [b, c], size: 64 B, bag: 1 ms, route: [a, s1, s2, b] }
    - { id: 7, class: RC, from: a, to: e, size: 64 B, bag: 1 ms }
    - { id: 8, class: RC, from: a, to: [b, c], size: 64 B, bag: 1 ms, route: [[a, s1, s2, b], [a, s1, s3, s2, c]] }
    - { id: 9, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [[a, s1, s2, b], [a, s1, s3, s2, b]] }
    - { id: 10, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: 5 }
    - { id: 11, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [[a]] }
    - { id: 12, class: RC, from: a, to: b, size: 64 B, bag: 1 ms, route: [a, s1, zz, b] }
    - { id: 13, class: RC, from: a, to: [b, c], size: 64 B, bag: 1 ms, route: [[a, s1, s2, b], [a, s1, s2, c]] }
  best_effort:
    - { from: a, to: e, size: 64 B, load: 1 % }
