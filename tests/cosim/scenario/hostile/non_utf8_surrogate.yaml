# A UTF-16 surrogate (U+D800) encoded as UTF-8: not a character.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 4:7: <document>: byte 0xED is not valid UTF-8
name: í €
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
