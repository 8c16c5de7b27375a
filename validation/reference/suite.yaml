# The reference suite: published figures the model must reproduce from its parameters.
title: published reference figures (CoRE4INET small_network, TTTech switch bound, 80 ns/B, paper Fig. 6)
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
  # TTTech's switch latency bound (TTE-Switch A664 Lab v2.0 User Manual, TTTech document
  # D-A664Lab-G-05-001, section 2.3): at most 200 / 20 / 2 us port-to-port at 10 / 100 / 1000
  # Mbit/s for 1518 B best-effort frames. Measured first bit in to first bit out at switch1's
  # ports (tttech_switch.yaml): wire(1518 B) + the technology latency.
  - { name: tttech_bound_10M_1518B_default_latency, scenario: tttech_switch.yaml,
      set: ["network.rate=10 Mbit/s"], measure: pcap_delay, from: switch1.sender, to: switch1.receiver,
      class: BE, vl: 0, stat: max, check: at_most, expected: 1420.8 us, tolerance: 0 ps,
      source: "TTTech A664 Lab switch manual 2.3: 1220.8 us wire + 200 us bound" }
  - { name: tttech_bound_100M_1518B_default_latency, scenario: tttech_switch.yaml,
      set: ["network.rate=100 Mbit/s"], measure: pcap_delay, from: switch1.sender, to: switch1.receiver,
      class: BE, vl: 0, stat: max, check: at_most, expected: 142.08 us, tolerance: 0 ps,
      source: "TTTech A664 Lab switch manual 2.3: 122.08 us wire + 20 us bound" }
  - { name: tttech_switch_10M_1518B_at_bound, scenario: tttech_switch.yaml,
      set: ["network.rate=10 Mbit/s", "network.switch_latency=200 us"],
      measure: pcap_delay, from: switch1.sender, to: switch1.receiver,
      class: BE, vl: 0, stat: max, expected: 1420.8 us, tolerance: 0 ps,
      source: "the bound as the switch's latency: 1220.8 us + 200 us exactly" }
  - { name: tttech_switch_100M_1518B_at_bound, scenario: tttech_switch.yaml,
      set: ["network.rate=100 Mbit/s", "network.switch_latency=20 us"],
      measure: pcap_delay, from: switch1.sender, to: switch1.receiver,
      class: BE, vl: 0, stat: max, expected: 142.08 us, tolerance: 0 ps,
      source: "the bound as the switch's latency: 122.08 us + 20 us exactly" }
  - { name: tttech_switch_1G_1518B_at_bound, scenario: tttech_switch.yaml,
      set: ["network.rate=1 Gbit/s", "network.switch_latency=2 us"],
      measure: pcap_delay, from: switch1.sender, to: switch1.receiver,
      class: BE, vl: 0, stat: max, expected: 14.208 us, tolerance: 0 ps,
      source: "the bound as the switch's latency: 12.208 us + 2 us exactly" }
  # Paper Fig. 6 (fig6.yaml): a software end system, 40 us + 90 us above 123 B, on TT too.
  # Delay from the host's hand-over (the send stamp in the frame) to the first bit at the
  # receiver: latency(S) + wire(S) + 2 x 50 ns + 8 us, under 100 % BE load (timely block).
  - { name: fig6_64B, scenario: fig6.yaml, measure: send_stamp, to: receiver,
      class: TT, vl: 10, stat: mean, expected: 53.86 us, tolerance: 0 ps,
      source: "40 us + 5.76 us + 2 x 50 ns + 8 us" }
  - { name: fig6_124B_jitter, scenario: fig6.yaml, set: ["network.virtual_links.10.size=124 B"],
      measure: send_stamp, to: receiver, class: TT, vl: 10, stat: jitter, expected: 0 ps, tolerance: 0 ps,
      source: "timely block: constant TT delay also behind the software latency" }
  - { name: fig6_step_124B_minus_123B, scenario: fig6.yaml, set: ["network.virtual_links.10.size=124 B"],
      minus: { set: ["network.virtual_links.10.size=123 B"] },
      measure: send_stamp, to: receiver, class: TT, vl: 10, stat: mean, expected: 90.08 us, tolerance: 0 ps,
      source: "paper Fig. 6: the 90 us driver step, + 1 B x 80 ns" }
  - { name: fig6_123B_minus_64B, scenario: fig6.yaml, set: ["network.virtual_links.10.size=123 B"],
      minus: { set: ["network.virtual_links.10.size=64 B"] },
      measure: send_stamp, to: receiver, class: TT, vl: 10, stat: mean, expected: 4.72 us, tolerance: 0 ps,
      source: "no step below 124 B: 59 B x 80 ns" }
  - { name: fig6_slope_1518B_minus_124B, scenario: fig6.yaml, set: ["network.virtual_links.10.size=1518 B"],
      minus: { set: ["network.virtual_links.10.size=124 B"] },
      measure: send_stamp, to: receiver, class: TT, vl: 10, stat: mean, expected: 111.52 us, tolerance: 0 ps,
      source: "80 ns/B at 100 Mbit/s: 1394 B x 80 ns" }
  - { name: fig6_tt_not_delayed_by_default_classes, scenario: fig6.yaml,
      set: ["network.devices.sender.software_latency.classes=[RC, BE]"],
      measure: send_stamp, to: receiver, class: TT, vl: 10, stat: mean, expected: 13.86 us, tolerance: 0 ps,
      source: "default classes RC, BE: a TT controller sends from its schedule (5.76 + 0.1 + 8 us)" }
