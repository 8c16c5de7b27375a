# Invalid YAML (an unclosed flow list): one diagnostic at the parser's position.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 9:3: <document>: invalid YAML: end of sequence flow not found

name: syntax
duration: 1 s
network:
  devices: [ { name: a, kind: end_system }
  links: []
