# TT schedule overrides: a switch send before window end + latency, window start > end,
# entries for unknown/off-route/source devices, 'send' on an end system, a 3-value window,
# an empty entry, a window as long as the period, a period shorter than the frame.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 38:59: network.virtual_links[0].schedule.switch1.send: send 1016 us is earlier than the end of the
# expect: 47:26: network.virtual_links[1].schedule.node2.window: the window starts (1040 us) after it ends
# expect: 56:9: network.virtual_links[2].schedule.nodeX: unknown device 'nodeX' in the schedule
# expect: 57:9: network.virtual_links[2].schedule.node3: 'node3' is not on the route of this virtual
# expect: 58:18: network.virtual_links[2].schedule.node2.send: 'send' applies to switches only ('node2' is an
# expect: 59:9: network.virtual_links[2].schedule.node1: 'node1' is the source: its send time is the
# expect: 68:28: network.virtual_links[3].schedule.switch1.window: a window is [start, end], got 3 values
# expect: 69:16: network.virtual_links[3].schedule.node2: expected 'window' and/or 'send'
# expect: 78:26: network.virtual_links[4].schedule.node2.window: the receive window at 'node2' (0 us to 1000
# expect: 79:73: network.virtual_links[5].period: period 5 us is shorter than one 64 B frame

name: tt_schedule
duration: 1 s
network:
  cluster_cycle: 10 ms
  devices:
    - { name: node1, kind: end_system }
    - { name: node2, kind: end_system }
    - { name: node3, kind: end_system }
    - { name: switch1, kind: switch, latency: 8 us }
  links:
    - { ends: [node1, switch1], length: 20 m }
    - { ends: [node2, switch1], length: 10 m }
    - { ends: [node3, switch1], length: 5 m }
  virtual_links:
    - id: 100
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 5 ms
      offset: 1000 us
      schedule:
        switch1: { window: [995.12 us, 1015.12 us], send: 1016 us }
    - id: 99
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 5 ms
      offset: 4000 us
      schedule:
        node2: { window: [1040 us, 1020 us] }
    - id: 101
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 5 ms
      offset: 2000 us
      schedule:
        nodeX: { window: [1 us, 2 us] }
        node3: { window: [1 us, 2 us] }
        node2: { send: 2100 us }
        node1: { window: [1 us, 2 us] }
    - id: 102
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 1 ms
      offset: 300 us
      schedule:
        switch1: { window: [1 us, 2 us, 3 us] }
        node2: {}
    - id: 103
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 1 ms
      offset: 600 us
      schedule:
        node2: { window: [0 us, 1000 us] }
    - { id: 104, class: TT, from: node2, to: node3, size: 64 B, period: 5 us }
