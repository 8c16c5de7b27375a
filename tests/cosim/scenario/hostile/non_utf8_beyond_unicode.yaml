# A four-byte sequence for U+110000, beyond the last code point.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 4:7: <document>: byte 0xF4 is not valid UTF-8
name: ÙêÄÄ
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
