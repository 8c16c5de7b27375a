# acc_5ms — the design alternative of paper §5.3 (Fig. 14): a hardware TTEthernet at 1 Gbit/s lets the
# sampling period drop to 5 ms; every node synchronised; the lower level's acceleration feedback is
# retuned for the shorter period (4 instead of 2). Same tasks, messages and plant as
# acc_10ms_sync.yaml, every offset halved:
#     0 sample, 100 us InputHandler, 250 us VL 0x10, 500 us InstrClstrSens, 750 us VL 0x11,
#     1 ms Upper, 1.25 ms VL 0x12, 1.5 ms Lower, 1.75 ms VL 0x13, 2 ms OutputHandler / InstrClstrAct.
# Control delay: sample at 0 -> actuators written at ~2.04 ms.
name: acc_5ms
duration: 100 s
seed: 1

network:
  rate: 1 Gbit/s
  integration_cycle: 1 ms
  cluster_cycle: 5 ms
  precision: 1 us
  clock: { min_ppm: 5 ppm, max_ppm: 50 ppm }
  sync: {}

  devices:
    - { name: sw,   kind: switch,     sync: CM, forwarding: static }
    - { name: ecu1, kind: end_system, sync: SM }
    - { name: ecu2, kind: end_system, sync: SM }
    - { name: ecu3, kind: end_system, sync: SM }
    - { name: rt,   kind: end_system, sync: SM }

  links:
    - { ends: [ecu1, sw], length: 5 m }
    - { ends: [ecu2, sw], length: 5 m }
    - { ends: [ecu3, sw], length: 5 m }
    - { ends: [rt, sw],   length: 5 m }

  virtual_links:
    - { id: 0x10, class: TT, from: rt, to: [ecu1, ecu2, ecu3], size: 100 B, period: 5 ms, offset: 250 us,
        signals: [v_host, a_host, radar_target, radar_gap, radar_rel_speed] }
    - { id: 0x11, class: TT, from: ecu1, to: [ecu2], size: 64 B, period: 5 ms, offset: 750 us,
        signals: [set_speed, time_gap] }
    - { id: 0x12, class: TT, from: ecu2, to: [ecu1, ecu3], size: 64 B, period: 5 ms, offset: 1250 us,
        signals: [a_des, mode] }
    - { id: 0x13, class: TT, from: ecu3, to: [rt, ecu1], size: 64 B, period: 5 ms, offset: 1750 us,
        signals: [throttle_cmd, brake_cmd] }

  best_effort:
    - { name: cross, from: ecu1, to: ecu3, size: 1518 B, load: 30 % }

# Sensor specifications (noise as one standard deviation): wheel-speed 0.05 km/h, accelerometer
# 0.02 m/s^2, radar range 0.1 m and range rate 0.1 m/s. The noise is what keeps the loop moving
# in steady following; how much of it reaches the speed depends on the period and the delay.
plant:
  model: vehicle_pair
  vehicle: ode
  step: 1 ms
  host: { speed: 65 km/h, position: 0 m }
  # Lead: 60 km/h, speeds up past the set speed (90 km/h), then slows down (50 km/h).
  lead: { position: 130 m, profile: [[0 s, 60 km/h], [50 s, 60 km/h], [60 s, 90 km/h], [75 s, 90 km/h],
                                     [85 s, 50 km/h]] }
  radar: { range: 100 m }
  driver: { set_speed: 80 km/h, time_gap: 1.5 s }
  metrics: { window: [25 s, 45 s], standstill: 5 m }

nodes:
  rt:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    bus: { latency: 100 ns }
    sensors:
      - { name: speed,        variable: v_host,          period: 5 ms, irq: 1, signal: v_host, noise: 0.05 km/h }
      - { name: accel,        variable: a_host,          period: 5 ms, irq: 1, signal: a_host, noise: 0.02 m/s^2 }
      - { name: radar_target, variable: radar_target,    period: 5 ms, irq: 2 }
      - { name: radar_gap,    variable: radar_gap,       period: 5 ms, irq: 2, noise: 0.1 m }
      - { name: radar_speed,  variable: radar_rel_speed, period: 5 ms, irq: 2, signal: radar_rel_speed, noise: 0.1 m/s }
    actuators:
      - { name: throttle, variable: throttle, signal: throttle_cmd }
      - { name: brake,    variable: brake,    signal: brake_cmd }
    isrs:
      - { name: SpeedIsr, irq: 1, wcet: 5 us, priority: 2, samples: [speed, accel] }
      - { name: RadarIsr, irq: 2, wcet: 8 us, priority: 1, samples: [radar_target, radar_gap, radar_speed] }
    tasks:
      - { name: InputHandler,  period: 5 ms, offset: 100 us, wcet: 50 us, priority: 2, sends: [0x10] }
      - { name: OutputHandler, period: 5 ms, offset: 2 ms, wcet: 50 us, priority: 1, reads: [0x13],
          actuates: [throttle, brake] }
  ecu1:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    sensors:
      - { name: set_speed_switch, variable: driver_set_speed, period: 5 ms, signal: driver_set_speed }
      - { name: time_gap_switch,  variable: driver_time_gap,  period: 5 ms, signal: driver_time_gap }
    tasks:
      - { name: InstrClstrSens, component: acc.cluster_sens, period: 5 ms, offset: 500 us, wcet: 100 us, priority: 2,
          samples: [set_speed_switch, time_gap_switch], sends: [0x11] }
      - { name: InstrClstrAct, component: acc.cluster_act, period: 5 ms, offset: 2 ms, wcet: 100 us, priority: 1,
          reads: [0x10, 0x12, 0x13] }
  ecu2:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: UpperLevelController, component: acc.upper, period: 5 ms, offset: 1 ms, wcet: 150 us,
          reads: [0x10, 0x11], sends: [0x12] }
  ecu3:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: LowLevelController, component: acc.lower, params: { accel_feedback_gain: 12 }, period: 5 ms,
          offset: 1500 us, wcet: 100 us, reads: [0x10, 0x12], sends: [0x13] }

traces:
  pcap: [rt.sw]          # the RT target's link: sensor and actuator messages, PCFs
  snaplen: 128 B         # whole TT frames and PCFs, headers of the 1518 B cross-traffic: every port of
                         # acc_5ms for 100 s is 1.6 GB instead of 15 GB
  sync: false            # sync.csv would be ~57 MB for 100 s; the summary keeps the sync figures
  signals: [plant.v_host, plant.v_lead, plant.gap, ecu2.a_des, plant.throttle, plant.brake, ecu2.mode]
  timing: [1 s, 1010 ms]  # two periods in steady state (the global time base forms at ~6.5 ms)
