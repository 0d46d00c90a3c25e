# Starting profile of demo-valve-01 for `imm-ident calibrate`: what a user knows before
# calibrating -- construction data, the oil's data sheet, and polymer data that are
# given rather than fitted. Everything else comes from the fits of the recipe.
schema: imm-ident/profile/1
machine:
  id: demo-valve-01
  drive: valve
constants:
  # constant supply pressure above the relief valve's top setting
  supply_pressure: {value: 1.9e+7, unit: Pa, source: given}
  # 15 ft (4.6 m) of 1/2 in line plus fittings and filter (thesis 6.3.2, Table 1)
  line_volume: {value: 6.0e-4, unit: m^3, source: given}
  # two cylinders together, about 50 mm bore each
  actuator_area: {value: 2.0e-3, unit: m^2, source: given}
  # 0.15 m stroke of A_a plus 0.1 l dead volume
  actuator_volume_at_zero: {value: 4.0e-4, unit: m^3, source: given}
  moving_mass: {value: 80.0, unit: kg, source: given}
  relief_pressure_max: {value: 1.75e+7, unit: Pa, source: given}
  ambient_pressure: {value: 101325.0, unit: Pa, source: given}
oil:
  density: {value: 870.0, unit: kg/m^3, source: given}
  bulk_modulus: {value: 1.0e+9, unit: Pa, source: given}
flow_valve:
  # with the ram fixed the orifice passes (nearly) no flow; the thesis reduced C_v
  # "until it was nearly zero" (4.1.4.2). No experiment here excites it: a default.
  orifice_coefficient_packing: {value: 2.0e-9, unit: m^3 s^-1 Pa^-0.5, source: default}
fits: []
