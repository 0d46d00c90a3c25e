# Nominal values `imm-ident plan` assumes where a profile lacks a fitted value (issue 16).
#
# A plan needs an operating point: the simulator runs each candidate experiment there and
# its output sensitivities give the experiment's information. Where the profile has a
# value, that value is the operating point; where it has none, the value below, and the
# plan lists every key it took from here. A value is either a number in SI (`value`) or a
# share of a quantity of the machine (`share` of `of`: `force` is the largest injection
# force 2 A_ci p_max [N], `speed` the largest screw speed [m/s], `displacement` the pump's
# displacement over 40 cm^3/rev). `prior` is the relative standard error the plan gives
# such a value before any log (a value without a standard error in the profile, given or
# fitted, gets the same), so that a parameter no experiment informs keeps it.
servo_pump:
  friction.d_c:
    share: 0.01
    of: force
    prior: 1.0
    source: Coulomb friction of injection cylinders 1-5 % of the largest injection force, a lab cylinder 2.8 % (shared/spec/machine-ranges.md, section 5); 1 % for a new unit
  friction.d_v:
    share: 0.02
    of: force_per_speed
    prior: 1.0
    source: viscous friction B v_max about 1-5 % of the largest force (machine-ranges.md, section 5)
  friction.d_q:
    share: 0.02
    of: force_per_speed_squared
    prior: 1.0
    source: engineering estimate, the quadratic term as large as the viscous one at the largest speed
  friction.v_t0:
    value: 0.005
    prior: 0.5
    source: Stribeck velocity 1-10 mm/s (machine-ranges.md, section 5; imm_ident/profile/defaults.yaml)
  pump.eta_vol0:
    value: 0.98
    prior: 0.02
    source: eta_vol of internal gear pumps 0.90-0.98 at rated pressure (machine-ranges.md, section 6); the top of the range without load
  pump.eta_voln:
    value: 0.94
    prior: 0.04
    source: eta_vol 0.90-0.98 at rated pressure (machine-ranges.md, section 6), the middle
  pump.eta_hm:
    value: 0.9
    prior: 0.06
    source: eta_hm 0.85-0.95 (machine-ranges.md, section 6), the middle, at every knot
  pump.inertia:
    share: 0.02
    of: displacement
    prior: 1.0
    source: engineering estimate, motor and pump rotor of a 40 cm^3/rev servo pump 0.02 kg m^2, in proportion to the displacement
  pump.d_c_mot:
    share: 1.5
    of: displacement
    prior: 1.0
    source: engineering estimate, friction torque 1.5 N m of a 40 cm^3/rev pump, in proportion to the displacement
  pump.d_v_mot:
    share: 0.03
    of: displacement
    prior: 1.0
    source: engineering estimate, viscous torque 0.03 N m s of a 40 cm^3/rev pump, in proportion to the displacement
  pump.dead_time:
    value: 0.0025
    prior: 0.6
    source: dead time 1-4 ms, 1-2 controller cycles and the drive (machine-ranges.md, section 6), the middle
  oil.supply_line.beta0:
    value: 7.5e+8
    prior: 0.5
    source: effective modulus with air and hoses 0.3-1.5 GPa above 50 bar, a lab 0.75 GPa (machine-ranges.md, section 7)
  oil.supply_line.beta1:
    value: 4.0
    prior: 1.0
    source: engineering estimate, the pressure slope of a hose line's modulus (the bundled machines' cards)
  oil.supply_line.beta2:
    value: 0.0
    prior: 0.0
    source: the quadratic term of eq. (20) left out, as the oil fit does by default
  polymers.*.flow_index:
    value: 0.3
    prior: 0.3
    source: flow index n 0.2-0.35 for most grades (machine-ranges.md, section 7)
  polymers.*.bulk_modulus.beta0:
    value: 1.0e+9
    prior: 0.3
    source: melt bulk modulus 0.7-1.3 GPa at 0 (machine-ranges.md, section 7), the middle
  polymers.*.bulk_modulus.beta1:
    value: 10.0
    prior: 0.5
    source: melt bulk modulus 1.7-2.3 GPa at 100 MPa (machine-ranges.md, section 7), a slope of 10
  polymers.*.bulk_modulus.beta2:
    value: 0.0
    prior: 0.0
    source: the quadratic term of eq. (20) left out
  polymers.*.screw_stiffness:
    value: 5.0e-12
    prior: 1.0
    source: engineering estimate, the compliance of screw and barrel of a 40 mm unit (datasets/demo-servo-01/README.md)
  molds.*.r_fz:
    share: 0.85
    of: r_no_end
    prior: 1.0
    source: the freezing resistance of eq. (24) 0.5-1.2 times r_no,x at the fill end (datagen/ranges.py, the zoo's range from the examples), the middle
  molds.*.t_fz1:
    value: 0.075
    prior: 1.0
    source: t_fz1 of eq. (24) 0.03-0.12 s (datagen/ranges.py, from the examples), the middle
  molds.*.t_fz2:
    value: 0.15
    prior: 1.0
    source: t_fz2 of eq. (24) 0.07-0.25 s (datagen/ranges.py, from the examples), the middle
  limits.pressure_max:
    value: 1.9e+7
    source: the controller's injection pressure limit (imm_ident/sim/controller.py, 190 bar), below the 200-250 bar of such platforms (machine-ranges.md, section 3)
  limits.pump_speed_max:
    value: 55.0
    source: the controller's pump speed limit, 3300 rpm (imm_ident/sim/controller.py; machine-ranges.md, section 3 - 2000-3000 rpm)
  limits.torque_max:
    value: 180.0
    source: the controller's drive torque limit (imm_ident/sim/controller.py)
  limits.stroke_share:
    value: 0.8
    source: engineering estimate, the usable stroke 80 % of cylinder_volume_at_zero / cylinder_area (the rest the chamber's dead volume)
  overhead.dry_run:
    value: 30.0
    source: engineering estimate, pulling the screw back and entering the next program between two recorded strokes
  overhead.melt_cushion:
    value: 90.0
    source: engineering estimate, plasticising a cushion with the nozzle shut and purging after it
  overhead.injection:
    value: 60.0
    source: engineering estimate, cooling, opening, ejecting and plasticising the next shot (a cycle of about a minute)
  molds.*.fill_start:
    prior: 0.05
    source: read off the --have injections of the mold (operating.guess_mold), a few millimetres uncertain
  molds.*.fill_end:
    prior: 0.05
    source: read off the --have injections of the mold (operating.guess_mold), a few millimetres uncertain
valve:
  flow_valve.dead_zone_voltage:
    value: 1.5
    prior: 0.3
    source: dead band of proportional valves, mode 10-20 % of the command (shared/spec/machine-ranges.md, section 8), 15 % of 10 V
  flow_valve.saturation_voltage:
    value: 9.0
    prior: 0.1
    source: engineering estimate, the flow saturating a little below the full 10 V command (the thesis' valve 9.1 V)
  flow_valve.flow_coefficient:
    share: 1.0
    of: k_max
    prior: 0.5
    source: engineering estimate, linear from the dead zone to the saturation, at full opening the ram at 0.1 m/s against the supply pressure
  flow_valve.delay:
    value: 0.03
    prior: 0.5
    source: a proportional valve without position feedback, 0-100 % in 30-100 ms (machine-ranges.md, section 8)
  flow_valve.orifice_coefficient:
    share: 5.0
    of: k_max
    prior: 1.0
    source: engineering estimate, the orifice between line and actuator five times the open valve's coefficient
  flow_valve.orifice_coefficient_packing:
    share: 0.01
    of: k_max
    prior: 0.0
    source: the packing orifice, not fitted (the valve fits do not see it)
  flow_valve.leakage_coefficient:
    share: 0.01
    of: leak
    prior: 1.0
    source: engineering estimate, a seal leak of 1 % of the open valve's flow at the supply pressure
  relief_valve.calibration:
    share: 1.0
    of: relief
    prior: 0.2
    source: engineering estimate, linear from 5 % of relief_pressure_max at 0.8 V to relief_pressure_max at 9.9 V
  relief_valve.natural_frequency:
    value: 60.0
    prior: 0.5
    source: imm_ident/profile/defaults.yaml (40-400 rad/s with the line, machine-ranges.md, section 8)
  relief_valve.damping_ratio:
    value: 0.3
    prior: 0.5
    source: imm_ident/profile/defaults.yaml (0.05-0.5, machine-ranges.md, section 8)
  relief_valve.delay:
    value: 0.02
    prior: 0.5
    source: imm_ident/profile/defaults.yaml (5-30 ms, machine-ranges.md, section 8)
  friction.coulomb_force:
    share: 0.025
    of: force
    prior: 1.0
    source: Coulomb friction 1-5 % of the largest force (machine-ranges.md, section 5)
  friction.breakaway_velocity:
    value: 0.002
    prior: 0.5
    source: imm_ident/profile/defaults.yaml (1-5 mm/s, machine-ranges.md, section 5)
  limits.flow_voltage_max:
    value: 10.0
    source: the 0-10 V command range of the flow valve (thesis 6.1.3)
  limits.relief_voltage_max:
    value: 9.91
    source: the relief valve amplifier's top command of the thesis' calibration (6.1.4.1)
  limits.stroke_share:
    value: 0.7
    source: engineering estimate, the usable stroke 70 % of actuator_volume_at_zero / actuator_area
  overhead.flow_valve_sweep:
    value: 60.0
    source: engineering estimate, the pull-backs between the plateaus' strokes and entering the program
  overhead.relief_valve_steps:
    value: 60.0
    source: engineering estimate, closing on the solid mold and entering the program
