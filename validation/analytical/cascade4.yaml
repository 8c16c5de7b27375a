# analytical/cascade4 — four switches in a row: sender -> switch1 -> ... -> switch4 -> receiver,
# 10 m (50 ns) per link, TT VL 10 with a derived schedule, no other traffic.
name: analytical_cascade4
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
    - { name: switch2,  kind: switch }
    - { name: switch3,  kind: switch }
    - { name: switch4,  kind: switch }
    - { name: receiver, kind: end_system }

  links:
    - { ends: [sender, switch1], length: 10 m }
    - { ends: [switch1, switch2], length: 10 m }
    - { ends: [switch2, switch3], length: 10 m }
    - { ends: [switch3, switch4], length: 10 m }
    - { ends: [switch4, receiver], length: 10 m }

  virtual_links:
    - { id: 10, class: TT, from: sender, to: receiver, size: 64 B, period: 10 ms, offset: 100 us }

traces:
  pcap: []
  stats: true
