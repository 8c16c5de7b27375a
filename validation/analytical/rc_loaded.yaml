# analytical/rc_loaded — RC VL 20 (64 B, BAG 4 ms) from sender to receiver through switch1 while
# a best-effort flow of 1518 B frames loads the same path to 100 %. Non-preemptive: an RC
# frame may wait for at most one BE frame in progress (1526 B + 12 B IFG) at each of the two
# transmitting ports.
name: analytical_rc_loaded
duration: 2 s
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
    - { id: 20, class: RC, from: sender, to: receiver, size: 64 B, bag: 4 ms, jitter: 100 us, interval: 4300 us }

  best_effort:
    - { name: load, from: sender, to: receiver, size: 1518 B, load: 100 % }

traces:
  pcap: []
  stats: true
