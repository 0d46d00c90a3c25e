# yaml-language-server: $schema=../imm_ident/profile/schema.json
# Reference machine demo-valve-01: the thesis machine (seeds/000, Ch. 6), a constant
# supply pump with a proportional flow valve (dead zone below 1.71 V, wide open above
# 9.1 V, 6.1.3.1), about 15 ft of line, an orifice into two injection cylinders, and a
# proportional relief valve calibrated over 0.844-9.91 V for 1.07e+6-1.75e+7 Pa (6.1.4.1).
# These are the true values the bundled datasets are simulated with.
schema: imm-ident/profile/1
machine:
  id: demo-valve-01
  drive: valve
constants:
  # constant supply pressure above the relief valve's top setting
  supply_pressure: {value: 1.9e+7, unit: Pa, source: given}
  # 15 ft (4.6 m) of 1/2 in line plus fittings and filter (thesis 6.3.2, Table 1)
  line_volume: {value: 6.0e-4, unit: m^3, source: given}
  # two cylinders together, about 36 mm bore each
  actuator_area: {value: 2.0e-3, unit: m^2, source: given}
  # 0.15 m stroke of A_a plus 0.1 l dead volume
  actuator_volume_at_zero: {value: 4.0e-4, unit: m^3, source: given}
  moving_mass: {value: 80.0, unit: kg, source: given}
  relief_pressure_max: {value: 1.75e+7, unit: Pa, source: given}
  ambient_pressure: {value: 101325.0, unit: Pa, source: given}
flow_valve:
  # manufacturer's curve shape: dead zone below 1.71 V, about linear over 3-8 V,
  # wide open above 9.1 V; about 9 l/min at saturation into an open-air stroke
  dead_zone_voltage: {value: 1.71, unit: V, source: given}
  saturation_voltage: {value: 9.1, unit: V, source: given}
  flow_coefficient:
    x: [1.71, 2.5, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 8.6, 9.1]
    y: [0.0, 2.2e-9, 4.5e-9, 1.0e-8, 1.55e-8, 2.1e-8, 2.65e-8, 3.2e-8, 3.45e-8, 3.55e-8]
    x_unit: V
    y_unit: m^3 s^-1 Pa^-0.5
    interpolation: linear
    source: given
  # 15 ft of line (thesis 6.3.2)
  delay: {value: 0.03, unit: s, source: given}
  # about 10 bar across the connector at full flow
  orifice_coefficient: {value: 2.0e-7, unit: m^3 s^-1 Pa^-0.5, source: given}
  # reduced nearly to zero with the ram fixed (thesis 4.1.4.2)
  orifice_coefficient_packing: {value: 2.0e-9, unit: m^3 s^-1 Pa^-0.5, source: given}
  # seal leakage: 1 cm^3/s at 100 bar
  leakage_coefficient: {value: 1.0e-13, unit: m^3 s^-1 Pa^-1, source: given}
relief_valve:
  # two continuous lines through the manufacturer's range (thesis 6.1.4.1, Fig. 17)
  calibration:
    x: [0.844, 4.5, 9.91]
    y: [1.07e+6, 8.0e+6, 1.75e+7]
    x_unit: V
    y_unit: Pa
    interpolation: linear
    source: given
  # under-damped second-order response with delay (thesis 6.1.4.1)
  natural_frequency: {value: 60.0, unit: rad/s, source: given}
  damping_ratio: {value: 0.45, unit: '1', source: given}
  delay: {value: 0.02, unit: s, source: given}
friction:
  # viscous friction neglected (thesis 6.3.6, item 3)
  coulomb_force: {value: 800.0, unit: N, source: given}
  breakaway_velocity: {value: 0.002, unit: m/s, source: given}
oil:
  density: {value: 870.0, unit: kg/m^3, source: given}
  # effective modulus of oil in line and hoses
  bulk_modulus: {value: 1.0e+9, unit: Pa, source: given}
fits: []
