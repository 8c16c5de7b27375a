# A Latin-1 byte (e9, "Ã©" in ISO 8859-1) in a value: scenario files are UTF-8.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 4:10: <document>: byte 0xE9 is not valid UTF-8
name: café
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
