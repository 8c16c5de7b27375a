# network.sync without any SM or CM, and without a precision (neither network.precision nor
# network.sync.precision); an SC that therefore cannot be linked to a CM.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 12:3: network.sync: synchronisation needs a precision > 0: set network.sync.precision or
# expect: 12:3: network.sync: synchronisation needs at least one SM (a device with sync: SM)
# expect: 12:3: network.sync: synchronisation needs at least one CM (a switch with sync: CM)
# expect: 14:42: network.devices[0].sync: SC 'c' is not linked to a CM: an SM or SC must be

name: sync_missing_roles
duration: 1 s
network:
  sync: { max_transmission_delay: 10 us }
  devices:
    - { name: c, kind: end_system, sync: SC }
    - { name: sw, kind: switch }
  links:
    - { ends: [c, sw], length: 1 m }
