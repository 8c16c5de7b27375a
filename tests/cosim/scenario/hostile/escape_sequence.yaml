# A terminal escape sequence (ESC [ 31 m) in a name: it would reach the terminal in messages.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 4:8: <document>: character U+001B is not allowed in a YAML file
name: "[31mred"
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
