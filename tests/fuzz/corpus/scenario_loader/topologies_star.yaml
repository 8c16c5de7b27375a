# star — the CoRE4INET small_network "With_Crosstraffic" example (docs/reference-scenarios.md),
# expressed exactly, so that the same traffic can be simulated by CoRE4INET and by ttesim and
# the results compared side by side.
#
#                 node1  0A-00-00-00-00-01
#                   |    20 m (100 ns)
#                   |
#               +---------+
#               | switch1 |   store-and-forward, 8 us; timely block, margin 400 ns
#               +---------+
#            10 m /     \ 5 m
#         (50 ns)/       \(25 ns)
#            node2       node3
#   0A-00-00-00-00-02    0A-00-00-00-00-03
#
#   all links full duplex 100 Mbit/s; CT marker 0x03040506, mask 0xffffffff
#
# What it shows: TT, RC and BE sharing the switch ports.
#   TT VL 100  node1 -> switch1 -> node2, node3 (multicast), every 5 ms: node1 sends at 1000 us,
#              the frame (64 B + 8 B preamble/SFD = 5.76 us) is accepted by switch1 in
#              995.12..1015.12 us and re-sent at its scheduled 1024.96 us (24.96 us send to
#              send); the receivers accept it in 1020..1040 us.
#   TT VL 102  node1 -> switch1 -> node2, every 10 ms in CoRE4INET's "period 1", which starts
#              1 ms into the 10 ms cycle: node1 sends at 1025 us of period 1 = 2025 us; switch1
#              window 1020.12..1040.12 us and send 1049.96 us of period 1 (2020.12..2040.12 us
#              and 2049.96 us here); node2 window 1045..1065 us of period 1.
#   RC VL 101  node2 -> switch1 -> node3, produced every 1 ms, BAG 900 us, jitter 20 us
#              (policing accepts gaps >= 880 us), buffer 10 frames.
#   BE         node1->node2, node2->node3, node3->node1: 1518 B frames every uniform(200, 500) us
#              (~35 % of each link direction), delayed but never disturbing the TT schedule.
# In 100 s: 20,000 VL 100 frames to each receiver, 10,000 VL 102, 100,000 VL 101, ~285,600
# per BE flow.
name: star
duration: 100 s
seed: 1

network:
  rate: 100 Mbit/s
  ct_marker: 0x03040506
  ct_mask: 0xffffffff
  cluster_cycle: 10 ms        # period 0 = 5 ms, period 1 = 10 ms
  integration_cycle: 10 ms
  precision: 0 ns             # perfect clocks for an exact comparison (CoRE4INET's precision: 500 ns)
  switch_latency: 8 us
  policy: timely_block        # non-preemptive; RC/BE start only if they end 400 ns before the next TT send
  timely_block_margin: 400 ns
  rc_queue: 10

  devices:
    - { name: node1,   kind: end_system, mac: 0A-00-00-00-00-01 }
    - { name: node2,   kind: end_system, mac: 0A-00-00-00-00-02 }
    - { name: node3,   kind: end_system, mac: 0A-00-00-00-00-03 }
    - { name: switch1, kind: switch, mac: 0A-00-00-00-00-04, latency: 8 us }

  links:
    - { ends: [node1, switch1], length: 20 m }
    - { ends: [node2, switch1], length: 10 m }
    - { ends: [node3, switch1], length: 5 m }

  virtual_links:
    - id: 100
      class: TT
      from: node1
      to: [node2, node3]
      size: 64 B              # 46 B payload
      period: 5 ms
      offset: 1000 us
      schedule:
        switch1: { window: [995.12 us, 1015.12 us], send: 1024.96 us }
        node2:   { window: [1020 us, 1040 us] }
        node3:   { window: [1020 us, 1040 us] }

    - id: 102
      class: TT
      from: node1
      to: node2
      size: 64 B
      period: 10 ms
      offset: 2025 us         # 1025 us into period 1, which is offset by 1 ms
      schedule:
        switch1: { window: [2020.12 us, 2040.12 us], send: 2049.96 us }
        node2:   { window: [2045 us, 2065 us] }

    - id: 101
      class: RC
      from: node2
      to: node3
      size: 64 B
      bag: 900 us
      jitter: 20 us           # policing at 900 - 20 = 880 us
      interval: 1 ms

  best_effort:
    - { from: node1, to: node2, size: 1518 B, interval: "uniform(200 us, 500 us)" }
    - { from: node2, to: node3, size: 1518 B, interval: "uniform(200 us, 500 us)" }
    - { from: node3, to: node1, size: 1518 B, interval: "uniform(200 us, 500 us)" }

traces:
  pcap: [switch1, node1]
  snaplen: 128 B              # whole TT/RC frames, headers of BE frames: 100 s stay below 400 MB
  stats: true
