# acc_10ms — the ACC case study of the paper (§5.2, Figs. 8-11) as on its HIL simulator: the RT
# target's computation is NOT synchronised with the TTEthernet time base (paper: "Our HIL simulator
# has an implementation limitation that does not allow the computation on the RT-Target to be
# synchronized with the TTEthernet communication"). Everything else as acc_10ms_sync.yaml.
#
# The RT target (rt) runs its RTOS, sensors and actuators on its own crystal: 35 ppm fast, and at
# power-on its local time is 5 ms ahead of the network's (an arbitrary phase of a free-running
# target; half a period). Its end system is still synchronised (SM). Per period, local times:
#     0      rt samples (its clock), 200 us InputHandler -> waits for VL 0x10's slot at 500 us global
#   ...      the chain on ecu1..ecu3 as in acc_10ms_sync (global time)
#     4 ms   OutputHandler (rt clock) reads the last VL 0x13 value
# With the 5 ms phase, a sample waits ~5.3 ms for its slot and the actuator command ~5.5 ms for the
# OutputHandler: control delay ~14 ms instead of 4 ms, and it moves by 35 us per second (3.5 ms over
# the run) as the two clocks slide past each other.
name: acc_10ms
duration: 100 s
seed: 1

network:
  rate: 100 Mbit/s
  integration_cycle: 1 ms
  cluster_cycle: 10 ms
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
    - { id: 0x10, class: TT, from: rt, to: [ecu1, ecu2, ecu3], size: 100 B, period: 10 ms, offset: 500 us,
        signals: [v_host, a_host, radar_target, radar_gap, radar_rel_speed] }
    - { id: 0x11, class: TT, from: ecu1, to: [ecu2], size: 64 B, period: 10 ms, offset: 1500 us,
        signals: [set_speed, time_gap] }
    - { id: 0x12, class: TT, from: ecu2, to: [ecu1, ecu3], size: 64 B, period: 10 ms, offset: 2500 us,
        signals: [a_des, mode] }
    - { id: 0x13, class: TT, from: ecu3, to: [rt, ecu1], size: 64 B, period: 10 ms, offset: 3500 us,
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
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: independent,
            drift: 35 ppm, phase: 5 ms }
    bus: { latency: 100 ns }
    sensors:
      - { name: speed,        variable: v_host,          period: 10 ms, irq: 1, signal: v_host, noise: 0.05 km/h }
      - { name: accel,        variable: a_host,          period: 10 ms, irq: 1, signal: a_host, noise: 0.02 m/s^2 }
      - { name: radar_target, variable: radar_target,    period: 10 ms, irq: 2 }
      - { name: radar_gap,    variable: radar_gap,       period: 10 ms, irq: 2, noise: 0.1 m }
      - { name: radar_speed,  variable: radar_rel_speed, period: 10 ms, irq: 2, signal: radar_rel_speed, noise: 0.1 m/s }
    actuators:
      - { name: throttle, variable: throttle, signal: throttle_cmd }
      - { name: brake,    variable: brake,    signal: brake_cmd }
    isrs:
      - { name: SpeedIsr, irq: 1, wcet: 5 us, priority: 2, samples: [speed, accel] }
      - { name: RadarIsr, irq: 2, wcet: 8 us, priority: 1, samples: [radar_target, radar_gap, radar_speed] }
    tasks:
      - { name: InputHandler,  period: 10 ms, offset: 200 us, wcet: 50 us, priority: 2, sends: [0x10] }
      - { name: OutputHandler, period: 10 ms, offset: 4 ms, wcet: 50 us, priority: 1, reads: [0x13],
          actuates: [throttle, brake] }
  ecu1:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    sensors:
      - { name: set_speed_switch, variable: driver_set_speed, period: 10 ms, signal: driver_set_speed }
      - { name: time_gap_switch,  variable: driver_time_gap,  period: 10 ms, signal: driver_time_gap }
    tasks:
      - { name: InstrClstrSens, component: acc.cluster_sens, period: 10 ms, offset: 1 ms, wcet: 100 us, priority: 2,
          samples: [set_speed_switch, time_gap_switch], sends: [0x11] }
      - { name: InstrClstrAct, component: acc.cluster_act, period: 10 ms, offset: 4 ms, wcet: 100 us, priority: 1,
          reads: [0x10, 0x12, 0x13] }
  ecu2:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: UpperLevelController, component: acc.upper, period: 10 ms, offset: 2 ms, wcet: 150 us,
          reads: [0x10, 0x11], sends: [0x12] }
  ecu3:
    rtos: { scheduler: fixed_priority, context_switch: 5 us, scheduling_overhead: 2 us, clock: synchronized }
    tasks:
      - { name: LowLevelController, component: acc.lower, params: { accel_feedback_gain: 12 }, period: 10 ms,
          offset: 3 ms, wcet: 100 us, reads: [0x10, 0x12], sends: [0x13] }

traces:
  pcap: [rt.sw]          # the RT target's link: sensor and actuator messages, PCFs
  snaplen: 128 B         # whole TT frames and PCFs, headers of the 1518 B cross-traffic: every port of
                         # acc_5ms for 100 s is 1.6 GB instead of 15 GB
  sync: false            # sync.csv would be ~57 MB for 100 s; the summary keeps the sync figures
  signals: [plant.v_host, plant.v_lead, plant.gap, ecu2.a_des, plant.throttle, plant.brake, ecu2.mode]
  timing: [1 s, 1020 ms]  # two periods in steady state (the global time base forms at ~6.5 ms)
