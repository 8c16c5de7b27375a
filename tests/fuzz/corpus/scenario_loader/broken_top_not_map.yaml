# The top level must be a map, not a list.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 5:1: <document>: expected a map of scenario keys, got a list

- name: list
- duration: 1 s
