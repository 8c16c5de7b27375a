# The plant section and the node devices: sensors, actuators, ISRs, components, signals.
# Each "expect" line is the start of one diagnostic (after "<file>:"); there are no others.
# expect: 42:18: network.virtual_links[1].signals: 6 signals need 48 B of payload but a 64 B frame carries 28 B (size - 
# expect: 44:12: plant.vehicle: unknown value 'tank' (expected ode | longitudinal)
# expect: 46:18: plant.host.speed: unknown unit 'mph' in '65 mph' (expected a speed (m/s, km/h))
# expect: 46:32: plant.host.mass: must be greater than 0, got '-3 kg'
# expect: 46:61: plant.host.driveline_efficiency: an efficiency cannot exceed 100 %
# expect: 46:68: plant.host.wings: unknown key 'wings'; allowed: speed, position, torque_map, mass, length, wheel_radius
# expect: 47:55: plant.lead.profile[1][0]: profile times must increase strictly (previous point at 0 s)
# expect: 47:76: plant.lead.profile[2][1]: 'nan km/h' is not a finite number
# expect: 48:19: plant.radar.range: must be greater than 0, got '0 m'
# expect: 52:50: nodes.a.sensors[0].period: sensing period 500 us is shorter than the plant step 1 ms: successive sample
# expect: 53:34: nodes.a.sensors[1].variable: the plant (vehicle_pair) has no output variable 'warp_factor'
# expect: 54:52: nodes.a.sensors[2].drift: 'drift' applies to clock: independent only
# expect: 56:37: nodes.a.actuators[0].variable: the plant (vehicle_pair) has no input variable 'v_host'
# expect: 58:28: nodes.a.isrs[0].irq: no sensor of node 'a' raises IRQ 7: the ISR would never run
# expect: 60:61: nodes.a.tasks[0].params.gain: unexpected unit 'm' in '2 m' (expected a bare number)
# expect: 60:66: nodes.a.tasks[0].params.offset: unknown key 'offset'; allowed: gain, bias
# expect: 61:28: nodes.a.tasks[0].samples[1]: node 'a' has no sensor 'lidar' (declare it under nodes.a.sensors)
# expect: 62:29: nodes.a.tasks[1].period: actuation period 500 us is shorter than the plant step 1 ms: writes within one
# expect: 63:49: nodes.a.tasks[2].params: 'params' needs a component with params (this task has none)
# expect: 64:54: nodes.a.tasks[3].params: component 'signal.limit': min must not exceed max
# expect: 65:59: nodes.a.tasks[4].bind.w: unknown key 'w' (did you mean 'u'?); allowed: u, y
# expect: 68:58: nodes.b.sensors[0].noise: a standard deviation cannot be negative, got '-1 m'
# expect: 69:58: nodes.b.sensors[1].noise: expected a standard deviation as a number or with a unit of speed, distance o
# expect: 73:27: traces.signals[1]: the plant (vehicle_pair) has no variable 'lift'
# expect: 73:39: traces.signals[2]: expected 'plant.<variable>' or '<node>.<signal>', got 'a'
# expect: 73:42: traces.signals[3]: 'ghost.x': no node 'ghost' (nodes are keyed by end-system name)
name: plant_nodes
duration: 1 s
network:
  devices:
    - { name: a, kind: end_system }
    - { name: b, kind: end_system }
    - { name: sw, kind: switch }
  links:
    - { ends: [a, sw], length: 1 m }
    - { ends: [b, sw], length: 1 m }
  virtual_links:
    - { id: 10, class: TT, from: a, to: [b], period: 10 ms, size: 64 B, signals: [x, y] }
    - { id: 11, class: TT, from: a, to: [b], period: 10 ms, offset: 1 ms, size: 64 B,
        signals: [s1, s2, s3, s4, s5, s6] }
plant:
  vehicle: tank
  step: 1 ms
  host: { speed: 65 mph, mass: -3 kg, driveline_efficiency: 120 %, wings: 2 }
  lead: { position: 130 m, profile: [[0 s, 60 km/h], [0 s, 70 km/h], [5 s, nan km/h]] }
  radar: { range: 0 m }
nodes:
  a:
    sensors:
      - { name: speed, variable: v_host, period: 500 us, irq: 1 }
      - { name: radar, variable: warp_factor, period: 10 ms }
      - { name: gap, variable: gap, period: 10 ms, drift: 3 ppm }
    actuators:
      - { name: throttle, variable: v_host }
    isrs:
      - { name: isr7, irq: 7, wcet: 5 us }
    tasks:
      - { name: t1, component: signal.gain, params: { gain: 2 m, offset: 1 }, period: 10 ms, wcet: 10 us,
          samples: [speed, lidar], sends: [10] }
      - { name: t2, period: 500 us, wcet: 10 us, actuates: [throttle] }
      - { name: t3, period: 10 ms, wcet: 10 us, params: { gain: 1 } }
      - { name: t4, component: signal.limit, params: { min: 2, max: 1 }, period: 10 ms, wcet: 10 us }
      - { name: t5, component: signal.gain, bind: { u: x, w: q }, period: 10 ms, wcet: 10 us }
  b:
    sensors:
      - { name: n1, variable: gap, period: 10 ms, noise: -1 m }
      - { name: n2, variable: gap, period: 10 ms, noise: 3 pc }
    tasks:
      - { name: g, component: signal.gain, period: 10 ms, wcet: 10 us, reads: [10] }
traces:
  signals: [plant.v_host, plant.lift, a, ghost.x]
