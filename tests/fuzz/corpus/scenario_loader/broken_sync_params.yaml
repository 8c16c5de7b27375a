# Bad network.sync values: out-of-range integers, unknown choices and states, times without a
# unit or zero, unknown and unreachable thresholds, a PCF CT-ID taken by a VL; a misspelt
# precision that leaves synchronisation without one.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 24:3: network.sync: synchronisation needs a precision > 0: set network.sync.precision or
# expect: 25:5: network.sync.precission: unknown key 'precission' (did you mean 'precision'?);
# expect: 26:17: network.sync.faulty_sms: must be in 0..2, got '3'
# expect: 27:16: network.sync.integrity: unknown value 'medium' (expected standard | high)
# expect: 28:22: network.sync.five_input_rule: unknown value 'mean' (expected midpoint | median)
# expect: 29:18: network.sync.sync_domain: must be in 0..255, got '256'
# expect: 30:21: network.sync.listen_timeout: must be greater than 0
# expect: 31:16: network.sync.ca_offset: missing unit in '3400' (expected ps,
# expect: 32:32: network.sync.relative_clique_detection: expected true or false, got 'yes'
# expect: 33:16: network.sync.pcf_ct_id: PCF CT-ID 100 is also the CT-ID of virtual link 100 (line 44)
# expect: 34:33: network.sync.thresholds.sm_sync_sync: must be in 1..32, got '0'
# expect: 34:51: network.sync.thresholds.sm_sync_async: threshold 3 is more than the 2 SMs: a membership can
# expect: 34:54: network.sync.thresholds.cm_sync: unknown key 'cm_sync'; allowed: sm_integrate_to_sync,
# expect: 35:25: network.sync.tt_dispatch[1]: unknown sync state 'WAITING' (expected INIT | INTEGRATE |
# expect: 35:42: network.sync.tt_dispatch[3]: state SYNC is listed twice

name: sync_params
duration: 1 s
network:
  sync:
    precission: 1 us
    faulty_sms: 3
    integrity: medium
    five_input_rule: mean
    sync_domain: 256
    listen_timeout: 0 ms
    ca_offset: 3400
    relative_clique_detection: yes
    pcf_ct_id: 100
    thresholds: { sm_sync_sync: 0, sm_sync_async: 3, cm_sync: 1, sc_sync_sync: 2 }
    tt_dispatch: [sync, WAITING, Stable, SYNC]
  devices:
    - { name: a, kind: end_system, sync: SM }
    - { name: b, kind: end_system, sync: SM }
    - { name: sw, kind: switch, sync: CM }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links:
    - { id: 100, class: RC, from: a, to: b, size: 64 B, bag: 1 ms }
