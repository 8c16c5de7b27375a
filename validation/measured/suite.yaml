# The measured suite: a live network on this machine against the simulator (README.md).
title: live network (netns, veth, bridge, tbf+htb) against the simulator calibrated at one size
kind: measured
live: live.sh                 # builds the network, sends, captures (needs root and ip netns)
scenario: equivalent.yaml     # the simulator's model of it
sizes: [64 B, 100 B, 123 B, 124 B, 200 B, 300 B, 400 B, 600 B, 800 B, 1000 B, 1200 B, 1400 B, 1518 B]
frames_per_size: 1500         # 13 x 1500 slots of 1 ms: 19.5 s of live traffic
period: 1 ms                  # one TT frame per slot, the sizes taking turns
offset: 100 us
calibrate_at: 64 B            # the software-latency base comes from this size only
slope_tolerance: 5 %          # simulated slope against the measured one
mean_tolerance: 10 %          # simulated mean against the measured one, every size above 64 B
