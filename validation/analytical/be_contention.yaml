# analytical/be_contention — best effort through one switch, with and without contention.
#
#     sender ---- switch1 ---- receiver        100 Mbit/s, 10 m (50 ns) each
#     loader -------'
#
# Flow `probe`: 64 B BE frames from sender to receiver every 1 ms. Flow `load`: 1518 B frames
# from loader to receiver at 100 % of the loader's link, so switch1's port towards receiver
# is overloaded and its BE queue (be_queue: 4 frames) fills. A probe frame then waits behind
# at most one frame in transmission and three queued ones: four maximum frame slots
# (1518 + 8 + 12 B at 80 ns/B = 123.04 us each), or it is dropped when the queue is full.
# Without the loader (--set 'network.best_effort.load.start=1 s'), a probe crosses the
# switch in the store-and-forward time 2 x (5.76 us + 50 ns) + 8 us = 19.62 us.
name: analytical_be_contention
duration: 200 ms
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 8 us
  be_queue: 4

  devices:
    - { name: sender,   kind: end_system }
    - { name: loader,   kind: end_system }
    - { name: switch1,  kind: switch }
    - { name: receiver, kind: end_system }

  links:
    - { ends: [sender, switch1], length: 10 m }
    - { ends: [loader, switch1], length: 10 m }
    - { ends: [switch1, receiver], length: 10 m }

  best_effort:
    - { name: probe, from: sender, to: receiver, size: 64 B, interval: 1 ms, start: 50 us }
    - { name: load, from: loader, to: receiver, size: 1518 B, load: 100 % }

traces:
  pcap: []
  stats: true
