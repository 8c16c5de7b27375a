# faults/cm_silent — one of two compression masters fails silent.
#
#              +-------+                           5 SMs (end systems), 2 CMs (switches),
#              |  cm1  |  channel 1                dual channel: every SM has one link to
#              +-------+                           cm1 and one to cm2; 100 Mbit/s, 240 ns.
#        +------+--+--+------+------+              f = 1 (two observation windows),
#       sm1    sm2   sm3    sm4    sm5             thresholds derived (N - f = 4, f + 1 = 2).
#        +------+--+--+------+------+              TT VL 10 sm1 -> sm5 (1 ms, offset 500 us).
#              +-------+
#              |  cm2  |  channel 2
#              +-------+
#
# Fault: cm2 fails silent at 50.3 ms. See README.md (row cm_silent_*).
name: faults_cm_silent
duration: 200 ms
seed: 1

network:
  rate: 100 Mbit/s
  integration_cycle: 1 ms
  cluster_cycle: 10 ms
  precision: 6.4 us
  clock: { min_ppm: 5 ppm, max_ppm: 50 ppm, tick: 80 ns }
  sync:
    max_transmission_delay: 48.72 us
    observation_window: 6.4 us
    faulty_sms: 1
    calculation_overhead: 400 ns
    num_stable_cycles: 3
    listen_timeout: 1 ms
    coldstart_timeout: 1 ms
    restart_timeout: 1 ms
  devices:
    - { name: sm1, kind: end_system, sync: SM }
    - { name: sm2, kind: end_system, sync: SM }
    - { name: sm3, kind: end_system, sync: SM }
    - { name: sm4, kind: end_system, sync: SM }
    - { name: sm5, kind: end_system, sync: SM }
    - { name: cm1, kind: switch, sync: CM }
    - { name: cm2, kind: switch, sync: CM }
  links:
    - { ends: [sm1, cm1], delay: 240 ns }
    - { ends: [sm1, cm2], delay: 240 ns }
    - { ends: [sm2, cm1], delay: 240 ns }
    - { ends: [sm2, cm2], delay: 240 ns }
    - { ends: [sm3, cm1], delay: 240 ns }
    - { ends: [sm3, cm2], delay: 240 ns }
    - { ends: [sm4, cm1], delay: 240 ns }
    - { ends: [sm4, cm2], delay: 240 ns }
    - { ends: [sm5, cm1], delay: 240 ns }
    - { ends: [sm5, cm2], delay: 240 ns }
  virtual_links:
    - { id: 10, class: TT, from: sm1, to: sm5, size: 64 B, period: 1 ms, offset: 500 us, route: [sm1, cm1, sm5] }

faults:
  - { at: 50.3 ms, device: cm2, fail: silent }

traces:
  pcap: []
  sync: true
  stats: true
