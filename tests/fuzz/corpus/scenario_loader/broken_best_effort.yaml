# Best-effort flow problems: from == to, a switch endpoint, unknown device, load 0 % and 150 %,
# uniform(a, b) with a > b, both/neither of interval and load, malformed uniform, zero interval,
# unreachable destination, duplicate name with a bad size, a bad unit inside uniform().
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 34:22: network.best_effort[0].to: a flow from 'a' to itself
# expect: 35:15: network.best_effort[1].from: best-effort flows run between end systems,
# expect: 36:22: network.best_effort[2].to: unknown device 'x'
# expect: 37:43: network.best_effort[3].load: load must be in (0, 100] %, got '0 %'
# expect: 38:43: network.best_effort[4].load: load must be in (0, 100] %, got '150 %'
# expect: 39:47: network.best_effort[5].interval: uniform(a, b) needs a <= b, got 'uniform(500
# expect: 40:53: network.best_effort[6].load: give either 'interval' or 'load', not both
# expect: 41:7: network.best_effort[7]: missing 'interval' (e.g. 1 ms or uniform(200
# expect: 42:47: network.best_effort[8].interval: expected 'uniform(a, b)' with two times, got
# expect: 43:47: network.best_effort[9].interval: the interval must be greater than 0, got '0 s'
# expect: 44:22: network.best_effort[10].to: destination 'e' is unreachable from 'a'
# expect: 46:15: network.best_effort[12].name: duplicate best-effort flow name 'f'
# expect: 46:40: network.best_effort[12].size: frame size must be 64..1518 B (including FCS),
# expect: 47:47: network.best_effort[13].interval: in 'uniform(0 us, 2 xs)': unknown unit 'xs' in

name: best_effort
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
    - { name: e, kind: end_system }
    - { name: sw2, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
    - { ends: [e, sw2], length: 1 m }
  best_effort:
    - { from: a, to: a, size: 64 B, load: 10 % }
    - { from: sw, to: b, size: 64 B, load: 10 % }
    - { from: a, to: x, size: 64 B, load: 10 % }
    - { from: a, to: b, size: 64 B, load: 0 % }
    - { from: a, to: b, size: 64 B, load: 150 % }
    - { from: a, to: b, size: 64 B, interval: "uniform(500 us, 200 us)" }
    - { from: a, to: b, size: 64 B, interval: 1 ms, load: 10 % }
    - { from: a, to: b, size: 64 B }
    - { from: a, to: b, size: 64 B, interval: "uniform(1 us)" }
    - { from: a, to: b, size: 64 B, interval: 0 s }
    - { from: a, to: e, size: 64 B, load: 10 % }
    - { name: f, from: a, to: b, size: 64 B, load: 10 % }
    - { name: f, from: b, to: a, size: 10 B, load: 10 % }
    - { from: a, to: b, size: 64 B, interval: "uniform(0 us, 2 xs)" }
