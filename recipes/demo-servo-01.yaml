# Calibration of the bundled servo-pump reference machine (the paper's type).
#   imm-ident calibrate recipes/demo-servo-01.yaml
machine: {id: demo-servo-01, drive: servo_pump}
constants: demo-servo-01.start.yaml
fit:
  friction: ['../datasets/demo-servo-01/dry_run_[1-6].mcap']
  pump: ['../datasets/demo-servo-01/dry_run_[1-6].mcap', ../datasets/demo-servo-01/melt_cushion_*.mcap]
  # the pump's eta_vol and the supply line's modulus (the start profile lacks it) are
  # one estimation: the dry runs' pressure builds against the stop and the melt
  # cushions separate them; it writes pump and oil.supply_line
  bulk-modulus: [../datasets/demo-servo-01/melt_cushion_*.mcap]      # -> polymers.PP
  flow-index: [../datasets/demo-servo-01/injection_A_slow.mcap, ../datasets/demo-servo-01/injection_A_fast.mcap]
  # filling: the slow and fast injections and the two packing tests (150 bar hydraulic
  # packing), which separate r_fz, t_fz1 and t_fz2 of (24)
  filling: [../datasets/demo-servo-01/injection_A_slow.mcap, ../datasets/demo-servo-01/injection_A_fast.mcap, ../datasets/demo-servo-01/injection_A_pack_slow.mcap, ../datasets/demo-servo-01/injection_A_pack_fast.mcap]
  filling@B: [../datasets/demo-servo-01/injection_B_slow.mcap, ../datasets/demo-servo-01/injection_B_fast.csv, ../datasets/demo-servo-01/injection_B_pack_slow.mcap, ../datasets/demo-servo-01/injection_B_pack_fast.mcap]
options:
  filling@B: {mold: B}
validate:
  # injections at a third speed that no fit saw
  logs: [../datasets/demo-servo-01/injection_A_mid.mcap, ../datasets/demo-servo-01/injection_B_mid.mcap]
  min_fit_percent: {cylinder_pressure: 95, screw_position: 95}
truth:
  profile: ../datasets/demo-servo-01/truth.yaml
  tolerances:
    friction.d_c: 3%
    friction.d_v: 3%
    friction.d_q: 10%
    friction.v_t0: 10%
    pump.dead_time: 0.001
    pump.eta_voln: 0.005
    pump.inertia: 10%
    polymers.PP.bulk_modulus.beta0: 3%
    polymers.PP.flow_index: 0.02
    molds.A.fill_start: 0.0005
    molds.A.fill_end: 0.0005
    molds.A.t_fz1: 10%
    molds.A.t_fz2: 10%
    molds.A.r_fz: 15%
    molds.B.fill_start: 0.0005
    molds.B.fill_end: 0.0005
    molds.B.t_fz1: 10%
    molds.B.t_fz2: 10%
    molds.B.r_fz: 15%
    # r_no,x at every fitted knot, the last 2 % of the filling stroke before the fill
    # end left out (issue 8): A fills 55.0 -> 23.2 mm, B 50.0 -> 26.1 mm
    molds.A.r_no_x[0.0239:]: 15%
    molds.B.r_no_x[0.0266:]: 15%
    pump.eta_vol0: 0.005
    oil.supply_line.beta0: 5%
output: ../out/demo-servo-01.yaml
