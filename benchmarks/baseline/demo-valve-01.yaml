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
  dead_zone_voltage: {value: 1.7131020330260245, unit: V, stderr: 0.04330127018922191, note: 'the dead zone is bracketed by the levels 1.6 V (no flow) and 1.75 V (flow); 1.713 V is where the linear opening (6.1) through the lowest rising levels meets zero; stderr 0.0433 V is the bracket''s (width / sqrt(12)), the model alone gives 9.3e-05', source: fit/flow_valve}
  saturation_voltage: {value: 9.1, unit: V, stderr: 0.028867513459481187, note: 'the saturation is bracketed by the levels 9 V (K_v still rising) and 9.1 V (saturated); 9.1 V is where the approach to wide open of least slope change reaches K_sat; stderr 0.0289 V is the bracket''s (width / sqrt(12)), the model alone gives 0.00073', source: fit/flow_valve}
  delay: {value: 0.029895059978791494, unit: s, stderr: 7.88612939454384e-5, source: fit/flow_valve}
  orifice_coefficient: {value: 2.000772400062186e-7, unit: m^3 s^-1 Pa^-0.5, stderr: 8.309508851354496e-11, source: fit/flow_valve}
  leakage_coefficient: {value: 9.988641442844725e-14, unit: m^3 s^-1 Pa^-1, stderr: 1.593892362444336e-16, source: fit/flow_valve}
  flow_coefficient:
    x: [1.7131020330260245, 1.75, 1.8, 1.85, 1.95, 2.0, 2.1, 2.3, 2.5, 2.7, 3.0, 3.25, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5, 8.0, 8.3, 8.6, 8.8, 9.0, 9.1]
    y: [0.0, 1.035781781149963e-10, 2.414630332798254e-10, 3.804597390188455e-10, 6.585420184727201e-10, 7.981896775045422e-10, 1.0768804559395491e-9, 1.6338002860811327e-9, 2.1906848047990265e-9, 3.1102215626785568e-9, 4.490433912271179e-9, 5.866069158841301e-9, 7.24112270939089e-9, 9.990383743767162e-9, 1.2740212746811441e-8, 1.5490242330240308e-8, 1.82406301408485e-8, 2.0990706118433673e-8, 2.3740897937946305e-8, 2.649041040551537e-8, 2.9240946464581487e-8, 3.1991924919948874e-8, 3.324187770347068e-8, 3.449216976548881e-8, 3.4892048856366107e-8, 3.528947709377185e-8, 3.54909587377117e-8]
    x_unit: V
    y_unit: m^3 s^-1 Pa^-0.5
    y_stderr: [0.0, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 5.788673923641391e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.5492395256167286e-13, 3.8219422013031546e-13, 4.103234279538814e-13, 4.3491581262765373e-13, 4.4194465771273885e-13, 1.7699654175667567e-13]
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
    y_stderr: [772.8591534431861, 24899.575361742263, 1184.7380220000096]
    interpolation: linear
    source: fit/relief_valve
friction:
  coulomb_force: {value: 800.0453912641136, unit: N, stderr: 0.5647115523960872, source: fit/friction}
  breakaway_velocity: {value: 0.002200989818221733, unit: m/s, stderr: 8.551641194172917e-5, source: fit/friction}
fits:
  - subsystem: flow_valve
    logs:
      - {path: /tmp/core/base/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /tmp/core/base/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'per plateau K_v = slope of the delivered volume (6.5, 6.14) against int sqrt(P_sup - P_line) dt (6.2); dead zone where the lowest rising plateaus'' line (lmfit) meets zero, pchip monotone knots, saturation from the largest flat top group (chi-square); delay by hinge fit of the delivered volume''s onset after each step from rest (6.3); C_v by robust fit of P_line - P_a = Q|Q|/C_v^2 + offset (6.13)'
    metrics:
      rmse: 4.0658147763089395e-13
      nrmse: 1.1455348913416535e-5
      r2: 0.9999999992444023
      n_samples: 47430
      n_plateaus: 36
      n_steps: 21
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:28:32Z"
  - subsystem: relief_valve
    logs:
      - {path: /tmp/core/base/datasets/demo-valve-01/relief_valve_steps_2V.csv, sha256: "afc771126d20c026f3fd574be6109d85b676329c10570d93f4283c0df5267183"}
      - {path: /tmp/core/base/datasets/demo-valve-01/relief_valve_steps_5V.mcap, sha256: "efec2430de080d1bf21253a772bb02ea29d9b510a5cc93bf1ddc05a9ceed2389"}
    method: 'steady pressure = median of the last 40 % of each relief-voltage plateau; two continuous lines with a free breakpoint by robust lmfit least squares (BIC over held ends); second-order step response with dead time fitted jointly over all steps (6.1.4.1)'
    metrics:
      rmse: 2074.595476074468
      nrmse: 1.2626634081402814e-4
      r2: 0.9999998452086187
      n_samples: 10212
      n_plateaus: 33
      n_steps: 23
      transient_rmse: 30251.521485892892
      transient_r2: 0.9999555300890923
    warnings:
      - 'the breakpoint''s voltage and pressure are correlated (+0.999): it moves along the lines; both still have their own error bars'
      - 8 step(s) do not follow a free second-order response (the flow cannot fill the line as fast) and are left out of the transient fit
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:30:03Z"
  - subsystem: friction
    logs:
      - {path: /tmp/core/base/datasets/demo-valve-01/flow_valve_sweep_1.mcap, sha256: "bde2425b96daf00606c34a6abd6265b1c1ed953cbe4641e1237f8e15f433e192"}
      - {path: /tmp/core/base/datasets/demo-valve-01/flow_valve_sweep_2.mcap, sha256: "12010a52242de1af43e7957445b5eb94c9314cb19524a1795ab67885188dfd85"}
    method: 'F_c = P_a A_a + m dv/dt over the steady part of each stroke (6.17-6.19), median over strokes; D_v = median speed at which the ram sticks in stick-slip plateaus (6.18)'
    metrics:
      rmse: 2.0532384899284244
      nrmse: 0.0025664024970935713
      r2: -0.05398593413987007
      n_samples: 30017
      n_strokes: 23
      n_stick_slip: 8
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:30:46Z"
