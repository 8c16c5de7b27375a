# measured/equivalent — the simulator's model of the live network of live.sh (README.md).
#
#     sender ---- bridge ---- receiver        100 Mbit/s
#     local  -------'
#
# sender   host A: the TT sender and BE flood 1 (to the receiver);
# bridge   the Linux bridge, a switch forwarding on arrival (store and forward);
# local    BE flood 2, sent by the bridge's namespace onto the port towards host B: modelled
#          as a second end system at the switch, so that port is overloaded as in the live net;
# receiver host B, whose capture is the measurement point.
#
# The live "TT" frames go through the Linux bridge without a schedule: it forwards them on
# arrival, ahead of best effort, after the frame in transmission — which is what the model does
# with RC frames. So every frame size is an RC VL here (id = size in bytes, as the live
# sender's CT-IDs), produced at the live sender's slots; ttesim validate replaces the VL list
# below with one VL per swept size. The sender's host stack is software_latency (default
# classes RC and BE); its base is what ttesim validate calibrates from one size.
#
# BE flood 1 uses random gaps (uniform 123.04 .. 160 us; the live flood is saturating): with
# exactly back-to-back floods on both hops the simulated ports would stay in lock-step, the
# wait at the second hop would be a fixed function of the frame size, and the curve would be a
# sawtooth; on the live machine timer jitter decorrelates them. The lower load on the first
# hop changes the mean wait there by a constant, which the calibration absorbs.
name: measured_equivalent
duration: 2 s
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 2 us          # a Linux bridge forwards in microseconds; the calibration takes the rest
  be_queue: 64                  # host A's BE FIFO (live.sh: pfifo limit 64)

  devices:
    - { name: sender, kind: end_system, software_latency: { base: 0 us } }
    - { name: bridge, kind: switch, be_queue: 64, forwarding: static }   # live.sh: pfifo limit 64 to host B
    - { name: receiver, kind: end_system }
    - { name: local, kind: end_system }

  links:
    - { ends: [sender, bridge], delay: 10 ns }    # veth: no cable
    - { ends: [bridge, receiver], delay: 10 ns }
    - { ends: [local, bridge], delay: 10 ns }

  virtual_links:
    # bag = interval / 2 and jitter = bag / 2: neither shaping nor policing ever acts on these.
    - { id: 64, class: RC, from: sender, to: receiver, size: 64 B, bag: 500 us, jitter: 250 us, interval: 1 ms, start: 100 us }

  best_effort:
    - { name: flood, from: sender, to: receiver, size: 1518 B, interval: "uniform(123.04 us, 160 us)" }
    - { name: local_flood, from: local, to: receiver, size: 1518 B, interval: 100 us }

traces:
  pcap: [receiver]
  snaplen: 64 B
  stats: true
