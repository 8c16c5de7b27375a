# TT transmissions overlapping on one egress port: VL 100/102 on node1->switch1, and VL 200/201 on
# switch1->node2 where VL 200's frame runs past the end of the 10 ms cluster cycle (wrap-around).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 22:7: network.virtual_links[1]: TT VL 100 and VL 102 overlap on the egress
# expect: 25:7: network.virtual_links[3]: TT VL 200 and VL 201 overlap on the egress

name: tt_conflict
duration: 1 s
network:
  cluster_cycle: 10 ms
  devices:
    - { name: node1, kind: end_system }
    - { name: node2, kind: end_system }
    - { name: node3, kind: end_system }
    - { name: switch1, kind: switch }
  links:
    - { ends: [node1, switch1], length: 20 m }
    - { ends: [node2, switch1], length: 10 m }
    - { ends: [node3, switch1], length: 5 m }
  virtual_links:
    - { id: 100, class: TT, from: node1, to: node2, size: 64 B, period: 5 ms, offset: 1000 us }
    - { id: 102, class: TT, from: node1, to: node3, size: 64 B, period: 10 ms, offset: 1003 us }
    - { id: 200, class: TT, from: node3, to: node2, size: 64 B, period: 10 ms, offset: 9980 us,
        schedule: { switch1: { send: 9998 us } } }
    - { id: 201, class: TT, from: node3, to: node2, size: 1518 B, period: 10 ms, offset: 5000 us,
        schedule: { switch1: { send: 10002 us } } }
