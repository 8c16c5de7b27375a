# analytical/be_line_rate — back-to-back best effort at line rate, no other traffic.
#
#     sender ---- switch1 ---- receiver        100 Mbit/s, 10 m (50 ns) each
#
# 1518 B frames produced every 100 us, faster than the link takes them: they queue at the
# sender and leave back to back, one frame slot apart, (1518 + 8 preamble/SFD + 12 IFG) B x
# 80 ns = 123.04 us (the BE queue of 256 frames does not fill in 50 ms). Frame k (from 0,
# sent at k x 123.04 us) is delivered at
# k x 123.04 us + 2 x (122.08 us + 50 ns) + 8 us = k x 123.04 + 252.26 us, so 405 frames
# (k <= 404.32) arrive in 50 ms. The count depends on the inter-frame gap: without it the
# slot would be 122.08 us and 408 frames would arrive (tests/e2e/validate_test.cpp).
name: analytical_be_line_rate
duration: 50 ms
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 8 us

  devices:
    - { name: sender,   kind: end_system }
    - { name: switch1,  kind: switch }
    - { name: receiver, kind: end_system }

  links:
    - { ends: [sender, switch1], length: 10 m }
    - { ends: [switch1, receiver], length: 10 m }

  best_effort:
    - { name: line, from: sender, to: receiver, size: 1518 B, interval: 100 us }

traces:
  pcap: []
  stats: true
