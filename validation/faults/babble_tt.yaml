# faults/babble_tt — a babbling idiot on a TT VL: frames outside the VL's receive window.
#
#   es1 --+                 es1: TT VL 10 (period 1 ms, offset 100 us)
#         +-- sw1 -- es3    es2: TT VL 11 (period 1 ms, offset 400 us)
#   es2 --+                 all to es3; 64 B frames, 100 Mbit/s, 10 m links, perfect clocks
#
# Fault: from 20.025 ms to 40 ms es1 sends VL 10 every 50 us, i.e. at 25, 75, ..., 975 us of
# each millisecond: never inside sw1's window for VL 10 (around 100 us + 5.81 us). See
# README.md (row babble_tt_*).
name: faults_babble_tt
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
    - { id: 10, class: TT, from: es1, to: es3, size: 64 B, period: 1 ms, offset: 100 us }
    - { id: 11, class: TT, from: es2, to: es3, size: 64 B, period: 1 ms, offset: 400 us }

faults:
  - { at: 20.025 ms, until: 40 ms, device: es1, babble: { vl: 10, interval: 50 us } }

traces:
  pcap: []
  stats: true
