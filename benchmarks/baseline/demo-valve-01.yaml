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
  dead_zone_voltage: {value: 1.7099446563858316, unit: V, stderr: 0.04330127018922191, note: 'the dead zone is bracketed by the levels 1.6 V (no flow) and 1.75 V (flow); 1.71 V is where the linear opening (6.1) through the lowest rising levels meets zero; stderr 0.0433 V is the bracket''s (width / sqrt(12)), the model alone gives 9.5e-05', source: fit/flow_valve}
  saturation_voltage: {value: 9.1, unit: V, stderr: 0.028867513459481187, note: 'the saturation is bracketed by the levels 9 V (K_v still rising) and 9.1 V (saturated); 9.1 V is where the approach to wide open of least slope change reaches K_sat; stderr 0.0289 V is the bracket''s (width / sqrt(12)), the model alone gives 0.00073', source: fit/flow_valve}
  delay: {value: 0.029895059978791494, unit: s, stderr: 7.88612939454384e-5, source: fit/flow_valve}
  orifice_coefficient: {value: 2.0012646993447278e-7, unit: m^3 s^-1 Pa^-0.5, stderr: 8.343367264792174e-11, source: fit/flow_valve}
  leakage_coefficient: {value: 9.988641442844725e-14, unit: m^3 s^-1 Pa^-1, stderr: 1.593892362444336e-16, source: fit/flow_valve}
  flow_coefficient:
    x: [1.7099446563858316, 1.75, 1.8, 1.85, 1.95, 2.0, 2.1, 2.3, 2.5, 2.7, 3.0, 3.25, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.3, 8.6, 8.8, 9.0, 9.1]
    y: [0.0, 1.118402223137657e-10, 2.506402537157324e-10, 3.8983597093737333e-10, 6.678432923116563e-10, 8.07507337135225e-10, 1.0861759395137067e-9, 1.6431072017759442e-9, 2.200007279032982e-9, 3.1195191735684446e-9, 4.4996948423404565e-9, 5.875323645340154e-9, 7.250380197899164e-9, 9.999659285027183e-9, 1.2749507326060441e-8, 1.549953552849589e-8, 1.8249925571264226e-8, 2.100003246272911e-8, 2.3750237159917786e-8, 2.6499727513499667e-8, 2.925033693434757e-8, 3.200129846562278e-8, 3.3251297409412663e-8, 3.450154771471519e-8, 3.4901462644474386e-8, 3.52989003267327e-8, 3.5500378172987006e-8]
    x_unit: V
    y_unit: m^3 s^-1 Pa^-0.5
    y_stderr: [0.0, 3.5939522377329654e-13, 3.764877185711792e-13, 4.0500727042663184e-13, 4.873823281682235e-13, 5.376382547039089e-13, 6.488315736259145e-13, 8.949794339375923e-13, 1.1558745065917782e-12, 1.5996524111833007e-12, 2.277685510904784e-12, 2.9590361357057706e-12, 3.64253224029127e-12, 5.0124180115186764e-12, 6.3846317147002675e-12, 7.757895221502792e-12, 9.131866386846133e-12, 1.0515622956520009e-11, 1.1880424199334137e-11, 1.3254619098279366e-11, 1.4629476769907176e-11, 1.60045872717639e-11, 1.6630041037021127e-11, 1.7255654503409686e-11, 1.7456148577666595e-11, 1.765498070370637e-11, 1.7700480130566047e-13]
    interpolation: pchip
    source: fit/flow_valve
relief_valve:
  natural_frequency: {value: 59.94284401694279, unit: rad/s, stderr: 0.20529847095043566, source: fit/relief_valve}
  damping_ratio: {value: 0.44978738236987587, unit: '1', stderr: 0.0017784934530559447, source: fit/relief_valve}
  delay: {value: 0.019971279122235154, unit: s, stderr: 2.983319932508498e-4, source: fit/relief_valve}
  calibration:
    x: [0.844, 4.491032468855568, 9.91]
    y: [1069416.5121159586, 7984881.136756685, 17499508.407862157]
    x_unit: V
    y_unit: Pa
    y_stderr: [3641.046189106386, 25152.509999505568, 3750.1346990365178]
    interpolation: linear
    source: fit/relief_valve
friction:
  coulomb_force: {value: 800.4119816809213, unit: N, stderr: 0.4701686625893292, source: fit/friction}
  breakaway_velocity: {value: 0.002200989818221733, unit: m/s, stderr: 8.551641194172917e-5, source: fit/friction}
fits:
  - subsystem: flow_valve
    logs:
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'per plateau K_v = slope of the delivered volume (6.5, 6.14) against int sqrt(P_sup - P_line) dt (6.2); dead zone where the lowest rising plateaus'' line (lmfit) meets zero, pchip monotone knots, saturation from the largest flat top group (chi-square); delay by hinge fit of the delivered volume''s onset after each step from rest (6.3); C_v by robust fit of P_line - P_a = Q|Q|/C_v^2 + offset (6.13)'
    metrics:
      rmse: 4.101866312423747e-13
      nrmse: 1.1553853118300109e-5
      r2: 0.9999999992310731
      n_samples: 47430
      n_plateaus: 36
      n_steps: 21
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T14:39:53Z"
  - subsystem: relief_valve
    logs:
      - {path: /work/main/datasets/demo-valve-01/relief_valve_steps_2V.csv, sha256: "afc771126d20c026f3fd574be6109d85b676329c10570d93f4283c0df5267183"}
      - {path: /work/main/datasets/demo-valve-01/relief_valve_steps_5V.mcap, sha256: "efec2430de080d1bf21253a772bb02ea29d9b510a5cc93bf1ddc05a9ceed2389"}
    method: 'steady pressure = median of the last 40 % of each relief-voltage plateau; two continuous lines with a free breakpoint by robust lmfit least squares (BIC over held ends); second-order step response with dead time fitted jointly over all steps (6.1.4.1)'
    metrics:
      rmse: 2074.595476074468
      nrmse: 1.2626634081402814e-4
      r2: 0.9999998452086187
      n_samples: 24056
      n_plateaus: 33
      n_steps: 23
      transient_rmse: 30251.521485892892
      transient_r2: 0.9999555300890923
    warnings:
      - 'the breakpoint''s voltage and pressure are correlated (+0.999): it moves along the lines; both still have their own error bars'
      - 8 step(s) do not follow a free second-order response (the flow cannot fill the line as fast) and are left out of the transient fit
      - 'relief_valve_steps_2V.csv: no step rises freely (the flow valve feeds too little to fill the line as fast as the relief valve lets the pressure rise): left out of the transient fit'
    tool: imm-ident 0.1.0
    created: "2026-12-17T14:40:24Z"
  - subsystem: friction
    logs:
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /work/main/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'F_c = P_a A_a + m dv/dt over the steady part of each stroke (6.17-6.19), median over strokes; D_v = median speed at which the ram sticks in stick-slip plateaus (6.18)'
    metrics:
      rmse: 2.0023675572525734
      nrmse: 0.002501671143212351
      r2: -0.0024059168602934555
      n_samples: 30017
      n_strokes: 23
      n_stick_slip: 8
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T14:40:36Z"
