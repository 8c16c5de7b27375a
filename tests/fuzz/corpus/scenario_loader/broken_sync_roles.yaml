# Synchronisation roles on the wrong kind of device, an unknown role, SMs and SCs not linked to
# a CM, a late or negative power-on.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 20:47: network.devices[1].sync: sync role CM applies to switches only, 'es_cm' is an end
# expect: 21:47: network.devices[2].sync: unknown value 'GM' (expected SM | CM | SC)
# expect: 22:47: network.devices[3].sync: SM 'far_sm' is not linked to a CM: an SM or SC must be
# expect: 23:47: network.devices[4].sync: SC 'far_sc' is not linked to a CM: an SM or SC must be
# expect: 24:51: network.devices[5].power_on: power_on 1 s must be before the end of the simulation
# expect: 25:51: network.devices[6].power_on: negative time '-1 ms' is not allowed
# expect: 26:46: network.devices[7].sync: sync role SM applies to end systems only, 'sw_sm' is a
# expect: 27:46: network.devices[8].sync: sync role SC applies to end systems only, 'sw_sc' is a

name: sync_roles
duration: 1 s
network:
  precision: 1 us
  sync: {}
  devices:
    - { name: sm1,    kind: end_system, sync: SM }
    - { name: es_cm,  kind: end_system, sync: CM }
    - { name: es_gm,  kind: end_system, sync: GM }
    - { name: far_sm, kind: end_system, sync: SM }
    - { name: far_sc, kind: end_system, sync: SC }
    - { name: late,   kind: end_system, power_on: 1 s }
    - { name: early,  kind: end_system, power_on: -1 ms }
    - { name: sw_sm, kind: switch,     sync: SM }
    - { name: sw_sc, kind: switch,     sync: SC }
    - { name: cm,    kind: switch,     sync: CM }
    - { name: plain, kind: switch }
  links:
    - { ends: [sm1, cm], delay: 240 ns }
    - { ends: [es_cm, cm], delay: 240 ns }
    - { ends: [es_gm, cm], delay: 240 ns }
    - { ends: [far_sm, plain], delay: 240 ns }
    - { ends: [far_sc, plain], delay: 240 ns }
    - { ends: [late, cm], delay: 240 ns }
    - { ends: [early, cm], delay: 240 ns }
    - { ends: [plain, cm], delay: 240 ns }
