# A file with nothing but comments is an empty document.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 1:1: <document>: the scenario is empty: expected a map with

