# acc_ideal — the reference of paper Fig. 11(a) ("MATLAB/Simulink"): the same ACC control laws and
# plant as acc_10ms_sync.yaml, computed at the sampling instants with no platform or network delay.
# Both controller levels run as one task (component acc.ideal) on the RT target that owns the
# sensors and actuators: sample at 0, compute at 1 us (2 us of execution, no bus latency, no
# scheduling overhead), actuators written at 3 us, i.e. used from the next plant step — the plant's
# own zero-order hold is the only delay left. The network carries no messages (kept only so that the
# set-up is the same; no synchronisation).
name: acc_ideal
duration: 100 s
seed: 1

network:
  rate: 100 Mbit/s
  devices:
    - { name: sw,   kind: switch }
    - { name: rt,   kind: end_system }
  links:
    - { ends: [rt, sw], length: 5 m }

# Sensor specifications (noise as one standard deviation): wheel-speed 0.05 km/h, accelerometer
# 0.02 m/s^2, radar range 0.1 m and range rate 0.1 m/s. The noise is what keeps the loop moving
# in steady following; how much of it reaches the speed depends on the period and the delay.
plant:
  model: vehicle_pair
  vehicle: ode
  step: 1 ms
  host: { speed: 65 km/h, position: 0 m }
  lead: { position: 130 m, profile: [[0 s, 60 km/h], [50 s, 60 km/h], [60 s, 90 km/h], [75 s, 90 km/h],
                                     [85 s, 50 km/h]] }
  radar: { range: 100 m }
  driver: { set_speed: 80 km/h, time_gap: 1.5 s }
  metrics: { window: [25 s, 45 s], standstill: 5 m }

nodes:
  rt:
    rtos: { scheduler: fixed_priority }
    sensors:
      - { name: speed,            variable: v_host,           period: 10 ms, signal: v_host, noise: 0.05 km/h }
      - { name: accel,            variable: a_host,           period: 10 ms, signal: a_host, noise: 0.02 m/s^2 }
      - { name: radar_target,     variable: radar_target,     period: 10 ms }
      - { name: radar_gap,        variable: radar_gap,        period: 10 ms, noise: 0.1 m }
      - { name: radar_speed,      variable: radar_rel_speed,  period: 10 ms, signal: radar_rel_speed, noise: 0.1 m/s }
      - { name: set_speed_switch, variable: driver_set_speed, period: 10 ms, signal: driver_set_speed }
      - { name: time_gap_switch,  variable: driver_time_gap,  period: 10 ms, signal: driver_time_gap }
    actuators:
      - { name: throttle, variable: throttle, signal: throttle_cmd }
      - { name: brake,    variable: brake,    signal: brake_cmd }
    tasks:
      - { name: Controller, component: acc.ideal, params: { accel_feedback_gain: 12 }, period: 10 ms, offset: 1 us,
          wcet: 2 us, samples: [speed, accel, radar_target, radar_gap, radar_speed, set_speed_switch, time_gap_switch],
          actuates: [throttle, brake] }

traces:
  signals: [plant.v_host, plant.v_lead, plant.gap, rt.a_des, plant.throttle, plant.brake, rt.mode]
  timing: [0 ms, 20 ms]
