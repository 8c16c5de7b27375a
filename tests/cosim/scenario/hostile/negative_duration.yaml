# A negative duration.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 5:11: duration: negative time '-1 s' is not allowed
name: hostile
duration: -1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
