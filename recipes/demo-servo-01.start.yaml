# Starting profile of demo-servo-01 for `imm-ident calibrate`: what a user knows before
# calibrating -- construction data, the oil's data sheet, and polymer data that are
# given rather than fitted. Everything else comes from the fits of the recipe.
schema: imm-ident/profile/1
machine:
  id: demo-servo-01
  drive: servo_pump
constants:
  screw_diameter: {value: 0.040, unit: m, source: given}
  # two cylinders give 2*A_ci = 9.55*A_ac: 200 bar hydraulic -> about 1900 bar melt,
  # the usual intensification ratio of a 100 t unit; bore about 87 mm
  cylinder_area: {value: 6.0e-3, unit: m^2, source: given}
  # one chamber at x_s = 0: 0.20 m stroke of A_ci plus 0.2 l of dead volume
  cylinder_volume_at_zero: {value: 1.4e-3, unit: m^3, source: given}
  # pump outlet block, hose and valve manifold, about 1.5 l
  supply_line_volume: {value: 1.5e-3, unit: m^3, source: given}
  # 40 cm^3/rev internal gear pump: 50 rev/s gives about 160 mm/s screw speed
  pump_displacement: {value: 4.0e-5, unit: m^3/rev, source: given}
  # screw, pistons and crosshead
  moving_mass: {value: 120.0, unit: kg, source: given}
  end_stop_position: {value: 0.0, unit: m, source: given}
  # about 10 cm^3 of dead volume in front of the screw at x_s = 0 (screw tip, nozzle)
  screw_dead_length: {value: 0.008, unit: m, source: given}
  # wetted screw length at x_s = 0, 20 D
  wetted_length: {value: 0.80, unit: m, source: given}
  # 4 mm nozzle bore
  nozzle_area: {value: 1.2566e-5, unit: m^2, source: given}
  # sharp-edged spool land, typical 0.6..0.7
  valve_contraction: {value: 0.65, unit: '1', source: given}
  # fully open servo valve: about 5 bar drop at 110 l/min
  valve_area: {value: 8.0e-5, unit: m^2, source: given}
  ambient_pressure: {value: 101325.0, unit: Pa, source: given}
oil:
  # the cylinder's effective modulus: a steel chamber, nominal oil data (the paper,
  # Sec. 4). At the end stop only the sum with the supply line's is identifiable, so the
  # supply line's (hoses, Remark 2) is fitted against this one.
  cylinder:
    beta0: {value: 1.2e9, unit: Pa, source: given}
    beta1: {value: 6.0, unit: '1', source: given}
    beta2: {value: -2.0e-8, unit: 1/Pa, source: given}
  density: {value: 870.0, unit: kg/m^3, source: given}
  vapour_pressure_upper: {value: 2.0e+4, unit: Pa, source: given}
  vapour_pressure_lower: {value: 2.0e+3, unit: Pa, source: given}
pump:
  # the pump data sheet's reference pressure of the volumetric efficiency (eq. (8)):
  # eta_voln is quoted at 200 bar gauge
  p_voln: {value: 2.01325e+7, unit: Pa, source: given}
polymers:
  PP:
    screw_friction: {value: 5.0e+5, unit: N s^n m^-(n+3), source: given}
    melt_temperature: {value: 503.15, unit: K, source: given}
    tait:
      # a generic PP grade of the modified two-domain Tait form, melt domain
      b1: {value: 1.29e-3, unit: m^3/kg, source: given}
      b2: {value: 9.3e-7, unit: m^3 kg^-1 K^-1, source: given}
      b3: {value: 7.9e+7, unit: Pa, source: given}
      b4: {value: 4.7e-3, unit: 1/K, source: given}
      b5: {value: 410.0, unit: K, source: given}
      b6: {value: 1.5e-7, unit: K/Pa, source: given}
      b7: {value: 1.0e-4, unit: m^3/kg, source: given}
      b8: {value: 0.05, unit: 1/K, source: given}
      b9: {value: 1.0e-8, unit: 1/Pa, source: given}
      c1: {value: 0.0894, unit: '1', source: given}
fits: []
