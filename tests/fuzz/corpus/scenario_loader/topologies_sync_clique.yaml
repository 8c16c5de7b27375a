# sync_clique — a partition during startup: two cliques form, the partition heals, and
# asynchronous clique detection makes the smaller clique restart and reintegrate.
# Same network as sync_medium.yaml (6 SMs, 1 SC, 2 CMs, every end system on both CMs), with
# thresholds low enough for a clique of 2 SMs to run on its own.
#
#                                    +-------+
#                                    |  cm1  |  CM (switch), channel 1; pcap
#                                    +-------+
#            +-------+-------+-------+---+---+-------+-------+
#            |       |       |       |       x       x       |
#           sm1     sm2     sm3     sm4     sm5     sm6     sc1
#           SM      SM      SM      SM      SM      SM      SC
#            x       x       x       x       |       |       |
#            +-------+-------+-------+---+---+-------+-------+
#                                    +-------+
#                                    |  cm2  |  CM (switch), channel 2; pcap
#                                    +-------+
#
#   each bar is 7 separate point-to-point links, 100 Mbit/s, 240 ns; cm1 and cm2 are not linked.
#   x: link down from 0 to 30 ms (faults below): sm1..sm4 reach only cm1, sm5 and sm6 only cm2;
#   sc1 reaches both.
#
# What should happen:
#  0 ms     Partition A = {sm1, sm2, sm3, sm4, cm1} and B = {sm5, sm6, cm2}. Nobody sends IN;
#           the listen timeouts (1 ms) expire and each side coldstarts on its own (CS relayed
#           by its CM, CA compressed). B powers on 400 us after A, so its cycles run 400 us
#           out of phase with A's (with simultaneous power-on the two coldstarts would be
#           within ~100 ns of each other and simply merge when the links return).
#  ~6 ms    Both cliques SYNC then STABLE (sync membership 4 and 2, sync thresholds 2). sc1
#           hears both CMs but integrates only on a PCF with >= 3 bits (sc_integrate_to_sync),
#           i.e. into A; B's 2-bit PCFs are out of its schedule and below its async threshold 3.
#  30 ms    The links come back: every SM now also hears the other clique's CM.
#           - sm1..sm4 see B's compressed IN (2 bits) out of schedule: 2 < async threshold 3
#             and 2 < their own membership 4 (relative clique detection): they stay STABLE.
#           - sm5, sm6 see A's compressed IN (4 bits) out of schedule: 4 >= sm_stable_async 3
#             (and >= their membership 2): asynchronous clique detected -> restart, INTEGRATE.
#           - cm2 sees A's SMs' IN out of its schedule: compressed 4 bits >= cm_stable_async 3
#             -> restart, INTEGRATE. cm1 sees B's 2 bits: below its threshold, stays STABLE.
#  ~31 ms   sm5 and sm6 integrate on cm1's compressed IN (4 bits >= sm_integrate_to_sync 3),
#           cm2 on the compressed IN of A's SMs (>= cm_integrate_to_sync 3): everybody runs A's
#           cycle, memberships grow to 6 bits.
#  ~35 ms   After num_stable_cycles (3): all 6 SMs, both CMs and sc1 STABLE, with no further
#           restarts until the end. TT VL 10 (sm1 -> cm1 -> sc1, all in A) is delivered
#           throughout; the other CM's channel is redundant.
name: sync_clique
duration: 200 ms
seed: 1

network:
  rate: 100 Mbit/s
  integration_cycle: 1 ms
  cluster_cycle: 10 ms
  precision: 6.4 us

  clock: { min_ppm: 5 ppm, max_ppm: 50 ppm, tick: 80 ns }

  sync:
    max_transmission_delay: 48.72 us   # 609 ticks
    observation_window: 6.4 us
    calculation_overhead: 400 ns
    num_stable_cycles: 3
    num_unstable_cycles: 0
    relative_clique_detection: true
    listen_timeout: 1 ms
    coldstart_timeout: 1 ms
    restart_timeout: 1 ms
    cs_offset: 123.84 us
    ca_offset: 272 us
    cm_ca_enabled_timeout: 247.36 us
    cm_wait_4_in_timeout: 395.52 us
    # Staying synchronised needs 2 bits (so that B can run on its own), integrating into a
    # running cluster needs 3 (only A qualifies), and an out-of-schedule membership of 3 or
    # more is a clique (A's 4 bits are; B's 2 are not).
    thresholds:
      sm_integrate_to_sync: 3
      sm_integrate_to_wait: 3
      sm_unsync_to_sync: 3
      sm_unsync_to_tentative: 3
      sm_tentative_to_sync: 2
      sm_tentative_sync_sync: 2
      sm_tentative_sync_async: 3
      sm_sync_sync: 2
      sm_sync_async: 3
      sm_stable_sync: 2
      sm_stable_async: 3
      sm_wait_async: 3
      cm_integrate_to_sync: 3
      cm_integrate_to_wait: 3
      cm_unsync_to_sync: 3
      cm_unsync_to_tentative: 3
      cm_wait_sync: 2
      cm_tentative_to_sync: 2
      cm_tentative_sync_sync: 2
      cm_tentative_sync_async: 3
      cm_sync_sync: 2
      cm_sync_async: 3
      cm_stable_sync: 2
      cm_stable_async: 3
      sc_integrate_to_sync: 3
      sc_sync_sync: 2
      sc_sync_async: 3
      sc_stable_sync: 2
      sc_stable_async: 3

  devices:
    - { name: sm1, kind: end_system, sync: SM }
    - { name: sm2, kind: end_system, sync: SM }
    - { name: sm3, kind: end_system, sync: SM }
    - { name: sm4, kind: end_system, sync: SM }
    - { name: sm5, kind: end_system, sync: SM, power_on: 400 us }
    - { name: sm6, kind: end_system, sync: SM, power_on: 400 us }
    - { name: sc1, kind: end_system, sync: SC }
    - { name: cm1, kind: switch, sync: CM }
    - { name: cm2, kind: switch, sync: CM, power_on: 400 us }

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
    - { id: 10, class: TT, from: sm1, to: sc1, size: 64 B, period: 1 ms, offset: 500 us }

# The partition: group A's links to cm2 and group B's links to cm1, down during startup.
faults:
  - { at: 0 ms, until: 30 ms, link: [sm1, cm2], down: true }
  - { at: 0 ms, until: 30 ms, link: [sm2, cm2], down: true }
  - { at: 0 ms, until: 30 ms, link: [sm3, cm2], down: true }
  - { at: 0 ms, until: 30 ms, link: [sm4, cm2], down: true }
  - { at: 0 ms, until: 30 ms, link: [sm5, cm1], down: true }
  - { at: 0 ms, until: 30 ms, link: [sm6, cm1], down: true }

traces:
  pcap: [cm1, cm2]
  sync: true
