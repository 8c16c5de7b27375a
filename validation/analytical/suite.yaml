# The analytical suite: closed-form delays (see README.md for the formulas).
# wire(S) = (S + 8 B preamble/SFD) x 8 / rate; prop = 5 ns/m (10 m = 50 ns); switch latency 8 us.
title: closed-form store-and-forward delays (TT to the picosecond, RC and BE within their bounds)
cases:
  # --- TT, one switch: wire(S) + prop + 8 us + wire(S) + prop --------------------------------
  - { name: tt_1hop_10M_64B, scenario: one_hop.yaml, set: ["network.rate=10 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 123.3 us, tolerance: 0 ps, source: "2 x 57.6 us + 2 x 50 ns + 8 us" }
  - { name: tt_1hop_10M_1518B, scenario: one_hop.yaml,
      set: ["network.rate=10 Mbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 2449.7 us, tolerance: 0 ps, source: "2 x 1220.8 us + 2 x 50 ns + 8 us" }
  - { name: tt_1hop_100M_64B, scenario: one_hop.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 19.62 us, tolerance: 0 ps, source: "2 x 5.76 us + 2 x 50 ns + 8 us" }
  - { name: tt_1hop_100M_64B_jitter, scenario: one_hop.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: jitter,
      expected: 0 ps, tolerance: 0 ps, source: "TT latency is constant" }
  - { name: tt_1hop_100M_1518B, scenario: one_hop.yaml,
      set: ["network.rate=100 Mbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 252.26 us, tolerance: 0 ps, source: "2 x 122.08 us + 2 x 50 ns + 8 us" }
  - { name: tt_1hop_1G_64B, scenario: one_hop.yaml, set: ["network.rate=1 Gbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 9.252 us, tolerance: 0 ps, source: "2 x 0.576 us + 2 x 50 ns + 8 us" }
  - { name: tt_1hop_1G_1518B, scenario: one_hop.yaml,
      set: ["network.rate=1 Gbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 32.516 us, tolerance: 0 ps, source: "2 x 12.208 us + 2 x 50 ns + 8 us" }
  # --- TT, two switches in a row: 3 x (wire(S) + prop) + 2 x 8 us ----------------------------
  - { name: tt_2switch_10M_64B, scenario: cascade.yaml, set: ["network.rate=10 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 188.95 us, tolerance: 0 ps, source: "3 x 57.6 us + 3 x 50 ns + 2 x 8 us" }
  - { name: tt_2switch_100M_64B, scenario: cascade.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 33.43 us, tolerance: 0 ps, source: "3 x 5.76 us + 3 x 50 ns + 2 x 8 us" }
  - { name: tt_2switch_1G_1518B, scenario: cascade.yaml,
      set: ["network.rate=1 Gbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 52.774 us, tolerance: 0 ps, source: "3 x 12.208 us + 3 x 50 ns + 2 x 8 us" }
  # --- TT, three and four switches in a row: (k + 1) x (wire(S) + prop) + k x 8 us ----------
  - { name: tt_3switch_10M_1518B, scenario: cascade3.yaml,
      set: ["network.rate=10 Mbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 4907.4 us, tolerance: 0 ps, source: "4 x 1220.8 us + 4 x 50 ns + 3 x 8 us" }
  - { name: tt_3switch_100M_64B, scenario: cascade3.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 47.24 us, tolerance: 0 ps, source: "4 x 5.76 us + 4 x 50 ns + 3 x 8 us" }
  - { name: tt_3switch_1G_1518B, scenario: cascade3.yaml,
      set: ["network.rate=1 Gbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 73.032 us, tolerance: 0 ps, source: "4 x 12.208 us + 4 x 50 ns + 3 x 8 us" }
  - { name: tt_4switch_10M_64B, scenario: cascade4.yaml, set: ["network.rate=10 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 320.25 us, tolerance: 0 ps, source: "5 x 57.6 us + 5 x 50 ns + 4 x 8 us" }
  - { name: tt_4switch_100M_1518B, scenario: cascade4.yaml,
      set: ["network.rate=100 Mbit/s", "network.virtual_links.10.size=1518 B"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 642.65 us, tolerance: 0 ps, source: "5 x 122.08 us + 5 x 50 ns + 4 x 8 us" }
  - { name: tt_4switch_1G_64B, scenario: cascade4.yaml, set: ["network.rate=1 Gbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: max,
      expected: 35.13 us, tolerance: 0 ps, source: "5 x 0.576 us + 5 x 50 ns + 4 x 8 us" }
  - { name: tt_4switch_100M_64B_jitter, scenario: cascade4.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: TT, vl: 10, destination: receiver, stat: jitter,
      expected: 0 ps, tolerance: 0 ps, source: "TT latency is constant over every hop" }
  # --- RC, one switch, no other traffic: the same store-and-forward formula ------------------
  - { name: rc_1hop_100M_64B_unloaded, scenario: one_hop.yaml, set: ["network.rate=100 Mbit/s"],
      measure: latency, class: RC, vl: 20, destination: receiver, stat: max,
      expected: 19.62 us, tolerance: 0 ps, source: "2 x 5.76 us + 2 x 50 ns + 8 us" }
  - { name: rc_1hop_1G_1518B_unloaded, scenario: one_hop.yaml,
      set: ["network.rate=1 Gbit/s", "network.virtual_links.20.size=1518 B"],
      measure: latency, class: RC, vl: 20, destination: receiver, stat: max,
      expected: 32.516 us, tolerance: 0 ps, source: "2 x 12.208 us + 2 x 50 ns + 8 us" }
  # --- RC under 100 % BE load: at most one maximum BE frame slot (1538 B) per transmitting port
  - { name: rc_1hop_100M_64B_be_load_bound, scenario: rc_loaded.yaml,
      measure: latency, class: RC, vl: 20, destination: receiver, stat: max, check: at_most,
      expected: 265.70 us, tolerance: 0 ps, source: "19.62 us + 2 x 123.04 us (non-preemptive)" }
  # --- BE, one switch (be_contention.yaml): flow 0 = probe (sender), flow 1 = load (loader) ---
  - { name: be_1hop_100M_64B_unloaded, scenario: be_contention.yaml,
      set: ["network.best_effort.load.start=1 s"],
      measure: latency, class: BE, vl: 0, destination: receiver, stat: max,
      expected: 19.62 us, tolerance: 0 ps, source: "2 x 5.76 us + 2 x 50 ns + 8 us (nothing to wait for)" }
  - { name: be_1hop_1G_1518B_unloaded, scenario: be_contention.yaml,
      set: ["network.rate=1 Gbit/s", "network.best_effort.probe.size=1518 B", "network.best_effort.load.start=1 s"],
      measure: latency, class: BE, vl: 0, destination: receiver, stat: max,
      expected: 32.516 us, tolerance: 0 ps, source: "2 x 12.208 us + 2 x 50 ns + 8 us" }
  - { name: be_1hop_100M_64B_contention_bound, scenario: be_contention.yaml,
      measure: latency, class: BE, vl: 0, destination: receiver, stat: max, check: at_most,
      expected: 511.78 us, tolerance: 0 ps,
      source: "19.62 us + 4 x 123.04 us (one frame in transmission + 3 queued, be_queue 4)" }
  - { name: be_1hop_100M_64B_contention_delivered, scenario: be_contention.yaml,
      measure: latency, class: BE, vl: 0, destination: receiver, stat: count, check: at_most,
      expected: 200, tolerance: 0, source: "one probe per ms in 200 ms; a probe finding the queue full is dropped" }
  # --- BE at line rate (be_line_rate.yaml): the count depends on the inter-frame gap --------
  - { name: be_line_rate_100M_1518B_count_50ms, scenario: be_line_rate.yaml,
      measure: latency, class: BE, vl: 0, destination: receiver, stat: count,
      expected: 405, tolerance: 0, source: "frame k delivered at k x 123.04 + 252.26 us <= 50 ms: k <= 404" }
