# The DEL control character (7f).
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 4:8: <document>: character U+007F is not allowed in a YAML file
name: x
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
