# Capture points naming unknown devices or unlinked ports, an empty name; stats not a boolean.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 20:20: traces.pcap[2]: unknown device 'nosuch' in the capture point
# expect: 20:28: traces.pcap[3]: unknown device 'nosuch' in the capture point
# expect: 20:39: traces.pcap[4]: no link between 'a' and 'b' (capture point
# expect: 20:44: traces.pcap[5]: expected a name, got an empty string
# expect: 21:10: traces.stats: expected true or false, got 'yes'

name: traces
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
traces:
  pcap: [sw, sw.a, nosuch, sw.nosuch, a.b, ""]
  stats: yes
