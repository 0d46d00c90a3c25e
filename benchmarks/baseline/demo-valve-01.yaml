schema: imm-ident/profile/1
machine:
  id: demo-valve-01
  drive: valve
constants:
  supply_pressure: {value: 1.9e+7, unit: Pa, source: given}
  line_volume: {value: 0.0006, unit: m^3, source: given}
  actuator_area: {value: 0.002, unit: m^2, source: given}
  actuator_volume_at_zero: {value: 0.0004, unit: m^3, source: given}
  moving_mass: {value: 80.0, unit: kg, source: given}
  relief_pressure_max: {value: 1.75e+7, unit: Pa, source: given}
  ambient_pressure: {value: 101325.0, unit: Pa, source: given}
oil:
  density: {value: 870.0, unit: kg/m^3, source: given}
  bulk_modulus: {value: 1.0e+9, unit: Pa, source: given}
flow_valve:
  orifice_coefficient_packing: {value: 2.0e-9, unit: m^3 s^-1 Pa^-0.5, source: default}
  dead_zone_voltage: {value: 1.709950048489884, unit: V, stderr: 0.04330127018922191, note: 'the dead zone is bracketed by the levels 1.6 V (no flow) and 1.75 V (flow); 1.71 V is where the linear opening (6.1) through the lowest rising levels meets zero; stderr 0.0433 V is the bracket''s (width / sqrt(12)), the model alone gives 9.5e-05', source: fit/flow_valve}
  saturation_voltage: {value: 9.1, unit: V, stderr: 0.028867513459481187, note: 'the saturation is bracketed by the levels 9 V (K_v still rising) and 9.1 V (saturated); 9.1 V is where the approach to wide open of least slope change reaches K_sat; stderr 0.0289 V is the bracket''s (width / sqrt(12)), the model alone gives 0.00074', source: fit/flow_valve}
  delay: {value: 0.029907020000045748, unit: s, stderr: 7.822964952506335e-5, source: fit/flow_valve}
  orifice_coefficient: {value: 2.0014295995110437e-7, unit: m^3 s^-1 Pa^-0.5, stderr: 8.512233814558477e-11, source: fit/flow_valve}
  leakage_coefficient: {value: 9.988773673167605e-14, unit: m^3 s^-1 Pa^-1, stderr: 1.582636655290658e-16, source: fit/flow_valve}
  flow_coefficient:
    x: [1.709950048489884, 1.75, 1.8, 1.85, 1.95, 2.0, 2.1, 2.3, 2.5, 2.7, 3.0, 3.25, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.3, 8.6, 8.8, 9.0, 9.1]
    y: [0.0, 1.1182183555538849e-10, 2.5063889153157675e-10, 3.8981679770378293e-10, 6.678212590542775e-10, 8.074760166808943e-10, 1.0860349340379951e-9, 1.6431535506284306e-9, 2.2000054359536335e-9, 3.1195009797599895e-9, 4.49967699478858e-9, 5.875332765803138e-9, 7.250378072452995e-9, 9.99965004027447e-9, 1.2749511799480357e-8, 1.549952320037469e-8, 1.8249889747174766e-8, 2.10000390659116e-8, 2.3750217090207408e-8, 2.6499703167050803e-8, 2.9250336618866923e-8, 3.20013196033943e-8, 3.325124658635699e-8, 3.450155692421309e-8, 3.490145204555674e-8, 3.5298877314192487e-8, 3.550038002008752e-8]
    x_unit: V
    y_unit: m^3 s^-1 Pa^-0.5
    y_stderr: [0.0, 3.5939348245718855e-13, 3.764871949920818e-13, 4.0500238079419915e-13, 4.873745510561375e-13, 5.376262864524691e-13, 6.487723899748582e-13, 8.950005822577244e-13, 1.1558735329015653e-12, 1.5996434712731602e-12, 2.2776766471260487e-12, 2.9590406252256743e-12, 3.642531151944038e-12, 5.012413378453165e-12, 6.384633930444108e-12, 7.757889049493057e-12, 9.131848476103545e-12, 1.0514922299659558e-11, 1.1880414159552728e-11, 1.325460692099002e-11, 1.462947660457348e-11, 1.600465780253474e-11, 1.6630014669034575e-11, 1.7255680577229907e-11, 1.7456114815520787e-11, 1.7655110138387134e-11, 1.7785727935355855e-13]
    interpolation: pchip
    source: fit/flow_valve
relief_valve:
  natural_frequency: {value: 59.944877495249756, unit: rad/s, stderr: 0.20831289758315966, source: fit/relief_valve}
  damping_ratio: {value: 0.4498076599258708, unit: '1', stderr: 0.0018043600668438832, source: fit/relief_valve}
  delay: {value: 0.019973723886158017, unit: s, stderr: 3.028202897929693e-4, source: fit/relief_valve}
  calibration:
    x: [0.844, 4.491464256687035, 9.91]
    y: [1069419.245400604, 7985693.699658435, 17499397.188123275]
    x_unit: V
    y_unit: Pa
    y_stderr: [3610.9575444055113, 24511.065015628967, 3704.299684328711]
    interpolation: linear
    source: fit/relief_valve
friction:
  coulomb_force: {value: 799.7401281411218, unit: N, stderr: 0.545221137175351, source: fit/friction}
  breakaway_velocity: {value: 0.002108033805936126, unit: m/s, stderr: 9.97092063153762e-5, source: fit/friction}
fits:
  - subsystem: flow_valve
    logs:
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'per plateau K_v = slope of the delivered volume (6.5, 6.14) against int sqrt(P_sup - P_line) dt (6.2); dead zone where the lowest rising plateaus'' line (lmfit) meets zero, pchip monotone knots, saturation from the largest flat top group (chi-square); delay by hinge fit of the delivered volume''s onset after each step from rest (6.3); C_v by robust fit of P_line - P_a = Q|Q|/C_v^2 + offset (6.13)'
    metrics:
      rmse: 4.039212678630863e-13
      nrmse: 1.1377383560912889e-5
      r2: 0.999999999254384
      n_samples: 47543
      n_plateaus: 36
      n_steps: 21
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:04:17Z"
  - subsystem: relief_valve
    logs:
      - {path: /work/main/datasets/demo-valve-01/relief_valve_steps_2V.csv, sha256: "afc771126d20c026f3fd574be6109d85b676329c10570d93f4283c0df5267183"}
      - {path: /work/main/datasets/demo-valve-01/relief_valve_steps_5V.mcap, sha256: "efec2430de080d1bf21253a772bb02ea29d9b510a5cc93bf1ddc05a9ceed2389"}
    method: 'steady pressure = median of the last 40 % of each relief-voltage plateau; two continuous lines with a free breakpoint by robust lmfit least squares (BIC over held ends); second-order step response with dead time fitted jointly over all steps (6.1.4.1)'
    metrics:
      rmse: 2042.3511267892297
      nrmse: 1.2429895312198616e-4
      r2: 0.999999849980258
      n_samples: 24059
      n_plateaus: 33
      n_steps: 23
      transient_rmse: 30706.793928666535
      transient_r2: 0.9999541815767576
    warnings:
      - 'the breakpoint''s voltage and pressure are correlated (+0.999): it moves along the lines; both still have their own error bars'
      - 8 step(s) do not follow a free second-order response (the flow cannot fill the line as fast) and are left out of the transient fit
      - 'relief_valve_steps_2V.csv: no step rises freely (the flow valve feeds too little to fill the line as fast as the relief valve lets the pressure rise): left out of the transient fit'
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:04:22Z"
    correlations:
      'relief_valve.natural_frequency:relief_valve.damping_ratio': 0.24688463839129768
      'relief_valve.natural_frequency:relief_valve.delay': 0.8012899090590182
      'relief_valve.damping_ratio:relief_valve.delay': -0.07438970625430691
  - subsystem: friction
    logs:
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'F_c = P_a A_a + m dv/dt over the steady part of each stroke (6.17-6.19), median over strokes; D_v = median speed at which the ram sticks in stick-slip plateaus (6.18)'
    metrics:
      rmse: 2.221061341790941
      nrmse: 0.0027772288317624767
      r2: -0.11922622801704619
      n_samples: 30036
      n_strokes: 23
      n_stick_slip: 8
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:04:24Z"
