# tttech_switch — one store-and-forward switch forwarding best-effort 1518 B frames, no other
# traffic: the set-up of TTTech's published switch latency bound (validation/reference/README.md).
#
#     sender ---- switch1 ---- receiver        10 m (50 ns) each
#
# Measured at the switch's ports, as one would with a port tap: switch1.sender records the
# frame's first bit arriving, switch1.receiver its first bit leaving. Store-and-forward, so
# first bit in to first bit out = the frame's wire time (1518 + 8 B) + the switch's
# technology latency (last bit in to first bit out, the "port-to-port latency").
name: tttech_switch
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
    - { name: big, from: sender, to: receiver, size: 1518 B, interval: 10 ms, start: 1 ms }

traces:
  pcap: [switch1.sender, switch1.receiver]
  stats: true
