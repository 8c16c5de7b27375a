# faults/corrupt — a link that corrupts every 4th frame (bad FCS at the receiver).
#
#   es1 --+                 es1: RC VL 20 (BAG 1 ms, jitter 5 us, one frame per 1 ms from 0)
#         |                 es2: TT VL 10 (period 1 ms, offset 300 us), RC VL 30 (BAG 2 ms)
#   es2 --+-- sw1 -- es3    all to es3; 64 B frames, 100 Mbit/s, 10 m links, perfect clocks
#
# Fault: from 20.5 ms to 60.5 ms every 4th frame that arrives over sw1 -> es3 (and es3 -> sw1,
# which carries nothing) has a bad FCS; es3 drops it (bad_fcs). es3 is captured (pcap) so
# that the corrupted records can be checked with tshark. See README.md (row corrupt_*).
name: faults_corrupt
duration: 100 ms
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 8 us
  devices:
    - { name: es1, kind: end_system }
    - { name: es2, kind: end_system }
    - { name: sw1, kind: switch }
    - { name: es3, kind: end_system }
  links:
    - { ends: [es1, sw1], length: 10 m }
    - { ends: [es2, sw1], length: 10 m }
    - { ends: [sw1, es3], length: 10 m }
  virtual_links:
    - { id: 10, class: TT, from: es2, to: es3, size: 64 B, period: 1 ms, offset: 300 us }
    - { id: 20, class: RC, from: es1, to: es3, size: 64 B, bag: 1 ms, jitter: 5 us, interval: 1 ms }
    - { id: 30, class: RC, from: es2, to: es3, size: 64 B, bag: 2 ms, jitter: 5 us, interval: 2 ms, start: 700 us }

faults:
  - { at: 20.5 ms, until: 60.5 ms, link: [sw1, es3], corrupt: { every: 4 } }

traces:
  pcap: []
  stats: true
