# "10^9 devices" written as a number instead of a list.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 7:12: network.devices: expected a list of devices, got '1000000000'
name: hostile
duration: 1 s
network:
  devices: 1000000000
  links: []
