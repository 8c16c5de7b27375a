# Link problems: duplicate link, self link, both/neither of length and delay, unknown device,
# bad rate, three ends, an end system with five links (at most 4 ports) and one with none.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 21:15: network.devices[3].name: end system 'lonely' has no link
# expect: 28:15: network.links[1].ends: duplicate link between 'sw' and 'a' (first at
# expect: 29:15: network.links[2].ends: a link between 'sw' and itself
# expect: 30:37: network.links[3].delay: give either 'length' or 'delay', not both
# expect: 31:7: network.links[4]: missing 'length' (e.g. 20 m) or 'delay' (e.g.
# expect: 32:16: network.links[5].ends[0]: unknown device 'x'
# expect: 33:45: network.links[6].rate: link rate must be 10, 100 or 1000 Mbit/s, got
# expect: 34:15: network.links[7].ends: a link has exactly two ends, got 3
# expect: 38:15: network.links[11].ends: end system 'c' has more than 4 links (this one to 'b'; the first at line 31)

name: links
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: c, kind: end_system }
    - { name: lonely, kind: end_system }
    - { name: sw, kind: switch }
    - { name: sw2, kind: switch }
    - { name: sw3, kind: switch }
    - { name: sw4, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [sw, a], length: 2 m }
    - { ends: [sw, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m, delay: 5 ns }
    - { ends: [c, sw] }
    - { ends: [x, sw], length: 1 m }
    - { ends: [sw, sw2], length: 1 m, rate: 40 Mbit/s }
    - { ends: [a, sw2, b], length: 1 m }
    - { ends: [c, sw2], length: 1 m }
    - { ends: [c, sw3], length: 1 m }
    - { ends: [c, sw4], length: 1 m }
    - { ends: [c, b], length: 1 m }
