# Synchronisation roles in a network without network.sync; one of them also on the wrong kind
# of device (reported as such, not twice).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 13:44: network.devices[0].sync: sync role without network.sync: add a network.sync map
# expect: 14:44: network.devices[1].sync: sync role without network.sync: add a network.sync map
# expect: 15:44: network.devices[2].sync: sync role without network.sync: add a network.sync map
# expect: 16:44: network.devices[3].sync: sync role SM applies to end systems only, 'sw2' is a

name: sync_without_section
duration: 1 s
network:
  devices:
    - { name: a,   kind: end_system, sync: SM }
    - { name: b,   kind: end_system, sync: SC }
    - { name: sw,  kind: switch,     sync: CM }
    - { name: sw2, kind: switch,     sync: SM }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [sw, sw2], length: 1 m }
