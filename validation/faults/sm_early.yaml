# faults/sm_early — a faulty SM sends its IN PCFs 3 us early (within the fault hypothesis f = 1).
#
#              +-------+
#              |  cm1  |  channel 1                5 SMs, 2 CMs (switches), dual channel:
#              +-------+                           every SM has a link to cm1 and one to cm2;
#        +------+--+--+------+------+              100 Mbit/s, 240 ns; f = 1 (two observation
#       sm1    sm2   sm3    sm4    sm5             windows), thresholds derived (N - f = 4,
#        +------+--+--+------+------+              f + 1 = 2); TT VL 10 sm1 -> cm1 -> sm5.
#              +-------+
#              |  cm2  |  channel 2
#              +-------+
#
# Fault: from 50.3 ms to 150.3 ms sm2's IN PCFs leave 3 us before their dispatch instant
# (the IN of the next round). See README.md (row sm_early_*).
name: faults_sm_early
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
  - { at: 50.3 ms, until: 150.3 ms, device: sm2, sync_fault: { offset: -3 us } }

traces:
  pcap: []
  sync: true
  stats: true
