# The reference suite: published figures the model must reproduce from its parameters.
title: published reference figures (CoRE4INET small_network, 80 ns per byte at 100 Mbit/s)
cases:
  # CoRE4INET small_network (topologies/star.yaml; as6802.md 6.2, reference-scenarios.md):
  # node1 sends VL 100 at 1000 us, switch1 sends it at its scheduled 1024.96 us.
  - { name: star_vl100_send_to_send_min, scenario: ../../topologies/star.yaml, duration: 50 ms,
      measure: pcap_delay, from: node1, to: switch1.node2, class: TT, vl: 100, stat: min,
      expected: 24.96 us, tolerance: 0 ps, source: "CoRE4INET small_network, as6802.md 6.2" }
  - { name: star_vl100_send_to_send_max, scenario: ../../topologies/star.yaml, duration: 50 ms,
      measure: pcap_delay, from: node1, to: switch1.node2, class: TT, vl: 100, stat: max,
      expected: 24.96 us, tolerance: 0 ps, source: "CoRE4INET small_network, as6802.md 6.2" }
  - { name: star_vl102_send_to_send, scenario: ../../topologies/star.yaml, duration: 50 ms,
      measure: pcap_delay, from: node1, to: switch1.node2, class: TT, vl: 102, stat: max,
      expected: 24.96 us, tolerance: 0 ps, source: "CoRE4INET small_network: 2025 -> 2049.96 us" }
  # Latency to delivery at node2: 24.96 us + 5.76 us + 10 m (50 ns).
  - { name: star_vl100_latency_node2, scenario: ../../topologies/star.yaml,
      measure: latency, class: TT, vl: 100, destination: node2, stat: max,
      expected: 30.77 us, tolerance: 0 ps, source: "reference-scenarios.md: 1024.96 + 5.76 + 0.05 us" }
  - { name: star_vl100_latency_node2_min, scenario: ../../topologies/star.yaml,
      measure: latency, class: TT, vl: 100, destination: node2, stat: min,
      expected: 30.77 us, tolerance: 0 ps, source: "constant TT latency" }
  # Frame counts in 100 s (reference-scenarios.md "What a run of 100 simulated seconds produces").
  - { name: star_100s_tt_vl100_node2, scenario: ../../topologies/star.yaml,
      measure: latency, class: TT, vl: 100, destination: node2, stat: count,
      expected: 20000, tolerance: 0, source: "CoRE4INET small_network, 100 s" }
  - { name: star_100s_tt_vl100_node3, scenario: ../../topologies/star.yaml,
      measure: latency, class: TT, vl: 100, destination: node3, stat: count,
      expected: 20000, tolerance: 0, source: "CoRE4INET small_network, 100 s" }
  - { name: star_100s_tt_vl102_node2, scenario: ../../topologies/star.yaml,
      measure: latency, class: TT, vl: 102, destination: node2, stat: count,
      expected: 10000, tolerance: 0, source: "CoRE4INET small_network, 100 s" }
  - { name: star_100s_rc_vl101_node3, scenario: ../../topologies/star.yaml,
      measure: latency, class: RC, vl: 101, destination: node3, stat: count,
      expected: 100000, tolerance: 0, source: "CoRE4INET small_network, 100 s" }
  # 80 ns per byte at 100 Mbit/s: one switch serialises the frame twice, so 1000 B more cost
  # 2 x 80 ns x 1000 = 160 us (topologies/delay_vs_size.yaml, under full BE load).
  - { name: slope_100M_1064B_minus_64B, scenario: ../../topologies/delay_vs_size.yaml, duration: 20 ms,
      set: ["network.virtual_links.10.size=1064 B"], minus: { set: ["network.virtual_links.10.size=64 B"] },
      measure: latency, class: TT, vl: 10, destination: receiver, stat: mean,
      expected: 160 us, tolerance: 0 ps, source: "80 ns/byte at 100 Mbit/s, x 2 serialisations" }
  - { name: slope_100M_1518B_minus_1064B, scenario: ../../topologies/delay_vs_size.yaml, duration: 20 ms,
      set: ["network.virtual_links.10.size=1518 B"], minus: { set: ["network.virtual_links.10.size=1064 B"] },
      measure: latency, class: TT, vl: 10, destination: receiver, stat: mean,
      expected: 72.64 us, tolerance: 0 ps, source: "2 x 80 ns x 454 B" }
