# Calibration of the bundled valve-controlled reference machine (the thesis' type).
#   imm-ident calibrate recipes/demo-valve-01.yaml
machine: {id: demo-valve-01, drive: valve}
constants: demo-valve-01.start.yaml
fit:
  # two sweeps: the second's stall under pressure excites the leakage, and the two
  # together place the saturation voltage
  flow-valve: [../datasets/demo-valve-01/flow_valve_sweep_1.mcap, ../datasets/demo-valve-01/flow_valve_sweep_2.mcap]
  relief-valve: [../datasets/demo-valve-01/relief_valve_steps_2V.csv, ../datasets/demo-valve-01/relief_valve_steps_5V.mcap]
  friction: [../datasets/demo-valve-01/flow_valve_sweep_1.mcap, ../datasets/demo-valve-01/flow_valve_sweep_2.mcap]
validate:
  # a sweep the fits did not see (other plateau voltages); the true profile itself
  # reaches 99.9 / 90 / 82 % there: the pressures' noise is a good part of their signal
  logs: [../datasets/demo-valve-01/flow_valve_sweep_3.mcap]
  min_fit_percent: {screw_position: 95, line_pressure: 85, cylinder_pressure: 75}
truth:
  profile: ../datasets/demo-valve-01/truth.yaml
  tolerances:
    flow_valve.dead_zone_voltage: 0.05
    flow_valve.saturation_voltage: 0.1
    flow_valve.flow_coefficient[3:8]: 3%
    flow_valve.delay: 0.001
    relief_valve.calibration: 1%
    relief_valve.natural_frequency: 5%
    relief_valve.damping_ratio: 5%
    relief_valve.delay: 0.001
    friction.coulomb_force: 5%
output: ../out/demo-valve-01.yaml
