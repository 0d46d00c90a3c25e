# yaml-language-server: $schema=../imm_ident/profile/schema.json
# Reference machine demo-servo-01: a 100-tonne class servo-pump injection unit of the
# paper's type (seeds/001, Sec. 3), 40 mm screw, two injection cylinders, 200 bar
# hydraulics, fixed-displacement internal gear pump on a servo motor; polymer PP;
# molds A and B shaped like the paper's Fig. 6. These are the true values the bundled
# datasets are simulated with (datasets/demo-servo-01/truth.yaml is this file).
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
friction:
  # cylinder seal friction of a 100 t unit: 1.5 kN breakaway, about 2.3 kN at 150 mm/s
  d_v: {value: 4000.0, unit: N s/m, source: given}
  d_q: {value: 8000.0, unit: N s^2/m^2, source: given}
  d_c: {value: 1500.0, unit: N, source: given}
  v_t0: {value: 0.008, unit: m/s, source: given}
pump:
  # internal gear pump data sheet shape: 98 % at no load, 93 % at 200 bar
  eta_vol0: {value: 0.98, unit: '1', source: given}
  eta_voln: {value: 0.93, unit: '1', source: given}
  p_voln: {value: 2.01325e+7, unit: Pa, source: given}
  eta_hm:
    x: [0.0, 2.0e+6, 5.0e+6, 1.0e+7, 1.5e+7, 2.0e+7]
    y: [0.70, 0.80, 0.86, 0.90, 0.91, 0.915]
    x_unit: Pa
    y_unit: '1'
    interpolation: pchip
    source: given
  # servo motor (about 30 kW) plus pump rotor
  inertia: {value: 0.02, unit: kg m^2, source: given}
  d_c_mot: {value: 1.5, unit: N m, source: given}
  d_v_mot: {value: 0.03, unit: N m s, source: given}
  # inverter speed loop: bus cycle plus set-point interpolation
  dead_time: {value: 0.004, unit: s, source: given}
oil:
  # HLP 46 mineral oil
  density: {value: 870.0, unit: kg/m^3, source: given}
  cylinder:
    # steel cylinder: close to the oil's own isentropic modulus, rising with pressure
    beta0: {value: 1.2e+9, unit: Pa, source: given}
    beta1: {value: 6.0, unit: '1', source: given}
    beta2: {value: -2.0e-8, unit: 1/Pa, source: given}
  supply_line:
    # flexible hoses lower the effective modulus (paper, Remark 2)
    beta0: {value: 6.0e+8, unit: Pa, source: given}
    beta1: {value: 4.0, unit: '1', source: given}
    beta2: {value: 0.0, unit: 1/Pa, source: given}
  vapour_pressure_upper: {value: 2.0e+4, unit: Pa, source: given}
  vapour_pressure_lower: {value: 2.0e+3, unit: Pa, source: given}
polymers:
  PP:
    # PP melt at 230 degC: Tait B/C about 1.0 GPa at low pressure, dK/dp about 10
    flow_index: {value: 0.35, unit: '1', source: given}
    bulk_modulus:
      beta0: {value: 1.0e+9, unit: Pa, source: given}
      beta1: {value: 10.0, unit: '1', source: given}
      beta2: {value: -5.0e-9, unit: 1/Pa, source: given}
    # screw and non-return valve compliance, about 1 mm at 2000 bar
    screw_stiffness: {value: 5.0e-12, unit: m/Pa, source: given}
    # melt film between flights and barrel: about 200 N at 0.1 m/s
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
molds:
  A:
    # paper Fig. 6a: sprue and runner, a step at the gate, a wall-thickness change
    # half way, then the steep rise when the cavity is nearly full; 40 cm^3 part
    polymer: PP
    fill_start: {value: 0.055, unit: m, source: given}
    fill_end: {value: 0.0232, unit: m, source: given}
    r_no_x:
      x: [0.0232, 0.0240, 0.0260, 0.0300, 0.0340, 0.0360, 0.0380, 0.0440, 0.0480, 0.0500, 0.0530, 0.0550]
      y: [1.2e+8, 6.0e+7, 3.6e+7, 3.3e+7, 3.1e+7, 2.2e+7, 1.9e+7, 1.8e+7, 1.7e+7, 8.0e+6, 6.0e+6, 5.0e+6]
      x_unit: m
      y_unit: Pa s^n m^-n
      interpolation: pchip
      source: given
    r_fz: {value: 1.0e+8, unit: Pa s^n m^-n, source: given}
    t_fz1: {value: 0.05, unit: s, source: given}
    t_fz2: {value: 0.10, unit: s, source: given}
  B:
    # paper Fig. 6a: constant wall thickness, steep rise only close to the fill end;
    # a longer, narrower 30 cm^3 part
    polymer: PP
    fill_start: {value: 0.050, unit: m, source: given}
    fill_end: {value: 0.0261, unit: m, source: given}
    r_no_x:
      x: [0.0261, 0.0268, 0.0280, 0.0300, 0.0340, 0.0380, 0.0420, 0.0460, 0.0500]
      y: [1.5e+8, 7.0e+7, 3.8e+7, 2.9e+7, 2.5e+7, 2.2e+7, 1.9e+7, 1.6e+7, 1.4e+7]
      x_unit: m
      y_unit: Pa s^n m^-n
      interpolation: pchip
      source: given
    r_fz: {value: 8.0e+7, unit: Pa s^n m^-n, source: given}
    t_fz1: {value: 0.08, unit: s, source: given}
    t_fz2: {value: 0.15, unit: s, source: given}
fits: []
