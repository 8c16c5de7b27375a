# delay_vs_size — TT latency against frame size, under a saturating best-effort load.
#
#     sender ---- switch1 ---- receiver        100 Mbit/s, 10 m (50 ns) each
#
# One TT VL (id 10) sends every 1 ms; a best-effort flow from the same sender loads the
# sender's link to 100 % (back-to-back 1518 B frames). With timely block the TT frame always
# leaves on schedule, so its latency is fixed by the schedule: wire time (size + 8 B
# preamble/SFD at 80 ns/byte) + propagation + switch latency. Sweep the size with
#
#   ttesim run topologies/delay_vs_size.yaml --set "network.virtual_links.10.size=1518 B"
#
# (64..1518 B) and the policy with --set network.policy=shuffling (the receive windows then
# widen by one maximum frame, 123.04 us).
name: delay_vs_size
duration: 1 s
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 8 us
  policy: timely_block
  timely_block_margin: 400 ns

  devices:
    - { name: sender,   kind: end_system }
    - { name: switch1,  kind: switch }
    - { name: receiver, kind: end_system }

  links:
    - { ends: [sender, switch1], length: 10 m }
    - { ends: [switch1, receiver], length: 10 m }

  virtual_links:
    - { id: 10, class: TT, from: sender, to: receiver, size: 64 B, period: 1 ms, offset: 100 us }

  best_effort:
    - { name: load, from: sender, to: receiver, size: 1518 B, load: 100 % }

traces:
  pcap: [switch1]
  stats: true
