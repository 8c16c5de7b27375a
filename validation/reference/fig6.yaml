# fig6 — the paper's Fig. 6 set-up (§5.1): TT delay against frame size through one switch
# under a saturating best-effort load, from a software TTEthernet end system whose BE device
# driver adds 90 us to frames of 124 B and more.
#
#     sender ---- switch1 ---- receiver        100 Mbit/s, 10 m (50 ns) each
#
# The sender's host stack (software_latency) delays every frame from the host's hand-over
# (the TT dispatch at its offset) to the controller by 40 us, plus 90 us above 123 B; TT is
# listed because this software implementation sends TT frames through the same driver. The
# schedule plans the transmission at offset + latency(size), so timely block still keeps
# the TT latency constant. Sweep the size with --set network.virtual_links.10.size=124 B.
name: fig6
duration: 20 ms
seed: 1

network:
  rate: 100 Mbit/s
  switch_latency: 8 us
  policy: timely_block
  timely_block_margin: 400 ns

  devices:
    - { name: sender, kind: end_system,
        software_latency: { base: 40 us, per_byte: 0 ns, steps: [ { above: 123 B, add: 90 us } ],
                            classes: [TT, RC, BE] } }
    - { name: switch1, kind: switch }
    - { name: receiver, kind: end_system }

  links:
    - { ends: [sender, switch1], length: 10 m }
    - { ends: [switch1, receiver], length: 10 m }

  virtual_links:
    - { id: 10, class: TT, from: sender, to: receiver, size: 64 B, period: 1 ms, offset: 100 us }

  best_effort:
    - { name: load, from: sender, to: receiver, size: 1518 B, load: 100 % }

traces:
  pcap: [receiver]
  stats: true
