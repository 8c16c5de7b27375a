# sync_medium — the CoRE4INET StandardIntegrity_medium synchronisation example (as6802.md §7):
# 6 synchronisation masters, 1 synchronisation client, 2 compression masters, standard
# integrity, every parameter as in CoRE4INET (times = ticks x 80 ns), plus one TT VL so that
# time-triggered dispatch on the synchronised time base is exercised.
#
#                                    +-------+
#                                    |  cm1  |  CM (switch), channel 1; pcap
#                                    +-------+
#            +-------+-------+-------+---+---+-------+-------+
#            |       |       |       |       |       |       |
#           sm1     sm2     sm3     sm4     sm5     sm6     sc1
#           SM      SM      SM      SM      SM      SM      SC
#          bit 0   bit 1   bit 2   bit 3   bit 4   bit 5
#            |       |       |       |       |       |       |
#            +-------+-------+-------+---+---+-------+-------+
#                                    +-------+
#                                    |  cm2  |  CM (switch), channel 2
#                                    +-------+
#
#   dual channel: every end system has two ports, one link to cm1 and one to cm2 (each bar
#   above is 7 separate point-to-point links); cm1 and cm2 are not linked to each other.
#   all links full duplex 100 Mbit/s with 240 ns cable delay, as in CoRE4INET.
#
# Differences from CoRE4INET: there the SMs hang off two linked stars (switch1: units 1, 3, 4,
# switch2: units 5, 6, 7) and each CM relays the other's PCFs; here each SM reaches both CMs
# directly. CoRE4INET's cluster cycle is 10^9 integration cycles (no wrap); here it is the 10 ms
# of the TT schedule. Its oscillators drift by up to 1000 ppm (80 ps per 80 ns tick); here
# drifts are drawn from 5..50 ppm and walk by up to 1 ppm per integration cycle.
#
# What should happen: all SMs listen for 1 ms, then coldstart (CS relayed by the CMs, CA
# compressed), enter TENTATIVE_SYNC / SYNC with all 6 membership bits and reach STABLE after
# 3 stable cycles (~6 ms); sc1 integrates on the first compressed IN with 6 bits. From then on,
# once per 1 ms: SMs dispatch IN at 0, the CMs compress at 694 ticks (55.52 us) and dispatch at
# 855 ticks (68.4 us), SMs and sc1 correct their clocks at 1625 ticks (130 us). Clock
# corrections stay far below the precision of 6.4 us. TT VL 10 leaves sm1 every 1 ms at 500 us
# once sm1 is SYNC or STABLE and is received by sc1 inside its window on every cycle.
name: sync_medium
duration: 2 s
seed: 1

network:
  rate: 100 Mbit/s
  integration_cycle: 1 ms      # 12500 ticks
  cluster_cycle: 10 ms         # 10 integration cycles
  precision: 6.4 us            # 80 ticks; also widens the TT receive windows

  clock:
    min_ppm: 5 ppm
    max_ppm: 50 ppm
    tick: 80 ns
    walk: { every: 1 ms, step: 1 ppm, max: 50 ppm }

  sync:
    # precision: the network's 6.4 us
    max_transmission_delay: 48.72 us   # 609 ticks (7 x 87-tick link traversals)
    observation_window: 6.4 us         # 80 ticks = P
    faulty_sms: 0                      # one observation window
    calculation_overhead: 400 ns       # 5 ticks
    cm_hardware_delay: 0 ns
    integrity: standard
    five_input_rule: midpoint          # CoRE4INET's (p2 + p4) / 2
    sync_domain: 2
    sync_priority: 4
    num_stable_cycles: 3
    num_unstable_cycles: 0
    relative_clique_detection: true
    listen_timeout: 1 ms               # 12500 ticks, SMs and CMs
    coldstart_timeout: 1 ms            # 12500 ticks
    restart_timeout: 1 ms              # 12500 ticks, every restart timeout
    cs_offset: 123.84 us               # 1548 ticks = 2 x 609 + 246 + 84
    ca_offset: 272 us                  # 3400 ticks (>= cm_ca_enabled_timeout)
    cm_ca_enabled_timeout: 247.36 us   # 3092 ticks = 2 x 609 + 1548 + 246 + 80
    cm_wait_4_in_timeout: 395.52 us    # 4944 ticks = 2 x 609 + 3400 + 246 + 80
    tick: 80 ns
    # Every threshold = max_pcf_membership = 6 (CoRE4INET's units and switches).
    thresholds:
      sm_integrate_to_sync: 6
      sm_integrate_to_wait: 6
      sm_unsync_to_sync: 6
      sm_unsync_to_tentative: 6
      sm_tentative_to_sync: 6
      sm_tentative_sync_sync: 6
      sm_tentative_sync_async: 6
      sm_sync_sync: 6
      sm_sync_async: 6
      sm_stable_sync: 6
      sm_stable_async: 6
      sm_wait_async: 6
      cm_integrate_to_sync: 6
      cm_integrate_to_wait: 6
      cm_unsync_to_sync: 6
      cm_unsync_to_tentative: 6
      cm_wait_sync: 6
      cm_tentative_to_sync: 6
      cm_tentative_sync_sync: 6
      cm_tentative_sync_async: 6
      cm_sync_sync: 6
      cm_sync_async: 6
      cm_stable_sync: 6
      cm_stable_async: 6
      sc_integrate_to_sync: 6
      sc_sync_sync: 6
      sc_sync_async: 6
      sc_stable_sync: 6
      sc_stable_async: 6
    tt_dispatch: [SYNC, STABLE]
    # Left to derive_sync_params: dispatch delay (161 ticks), compression master delay (246),
    # acceptance window (160), clock correction delay (161), the pits (cm_scheduled_pit 694,
    # smc_scheduled_receive_pit 1464, ...), ca_round_trip and ca_acceptance_window.

  devices:
    - { name: sm1, kind: end_system, sync: SM }
    - { name: sm2, kind: end_system, sync: SM }
    - { name: sm3, kind: end_system, sync: SM }
    - { name: sm4, kind: end_system, sync: SM }
    - { name: sm5, kind: end_system, sync: SM }
    - { name: sm6, kind: end_system, sync: SM }
    - { name: sc1, kind: end_system, sync: SC }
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
    - { ends: [sm6, cm1], delay: 240 ns }
    - { ends: [sm6, cm2], delay: 240 ns }
    - { ends: [sc1, cm1], delay: 240 ns }
    - { ends: [sc1, cm2], delay: 240 ns }

  virtual_links:
    # sm1 -> cm1 -> sc1 (the shortest path takes sm1's first link), clear of the PCF traffic
    # at 0..130 us of each integration cycle.
    - { id: 10, class: TT, from: sm1, to: sc1, size: 64 B, period: 1 ms, offset: 500 us }

traces:
  pcap: [cm1]
  stats: true
  sync: true
