# analytical/one_hop — the smallest path: sender -> switch1 -> receiver, 10 m (50 ns) per link.
# TT VL 10 (schedule derived: the switch forwards at the earliest instant) and RC VL 20, no other
# traffic. The suite sweeps network.rate and the sizes with --set.
name: analytical_one_hop
duration: 50 ms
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
    - { id: 10, class: TT, from: sender, to: receiver, size: 64 B, period: 10 ms, offset: 100 us }
    - { id: 20, class: RC, from: sender, to: receiver, size: 64 B, bag: 4 ms, jitter: 100 us, interval: 5 ms }

traces:
  pcap: []
  stats: true
