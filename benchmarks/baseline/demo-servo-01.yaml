schema: imm-ident/profile/1
machine:
  id: demo-servo-01
  drive: servo_pump
constants:
  screw_diameter: {value: 0.04, unit: m, source: given}
  cylinder_area: {value: 0.006, unit: m^2, source: given}
  cylinder_volume_at_zero: {value: 0.0014, unit: m^3, source: given}
  supply_line_volume: {value: 0.0015, unit: m^3, source: given}
  pump_displacement: {value: 4.0e-5, unit: m^3/rev, source: given}
  moving_mass: {value: 120.0, unit: kg, source: given}
  end_stop_position: {value: 0.0, unit: m, source: given}
  screw_dead_length: {value: 0.008, unit: m, source: given}
  wetted_length: {value: 0.8, unit: m, source: given}
  nozzle_area: {value: 1.2566e-5, unit: m^2, source: given}
  valve_contraction: {value: 0.65, unit: '1', source: given}
  valve_area: {value: 8.0e-5, unit: m^2, source: given}
  ambient_pressure: {value: 101325.0, unit: Pa, source: given}
friction:
  d_v: {value: 4044.02539129846, unit: N s/m, stderr: 47.44622752972201, source: fit/friction}
  d_q: {value: 7786.332851727127, unit: N s^2/m^2, stderr: 255.6108551741065, source: fit/friction}
  d_c: {value: 1500.7042750164844, unit: N, stderr: 2.1685140560368885, source: fit/friction}
  v_t0: {value: 0.007958747056225738, unit: m/s, stderr: 2.0664439672935328e-5, source: fit/friction}
oil:
  cylinder:
    beta0: {value: 1.2e+9, unit: Pa, source: given}
    beta1: {value: 6.0, unit: '1', source: given}
    beta2: {value: -2.0e-8, unit: 1/Pa, source: given}
  density: {value: 870.0, unit: kg/m^3, source: given}
  vapour_pressure_upper: {value: 2.0e+4, unit: Pa, source: given}
  vapour_pressure_lower: {value: 2000.0, unit: Pa, source: given}
  supply_line:
    beta0: {value: 600722248.2302189, unit: Pa, stderr: 539012.2072659405, source: fit/bulk_modulus}
    beta1: {value: 3.9279802272097597, unit: '1', stderr: 0.05767630200541199, source: fit/bulk_modulus}
    beta2: {value: 0.0, unit: 1/Pa, stderr: null, note: 'not fitted: held at the profile''s value or 0', source: fit/bulk_modulus}
pump:
  dead_time: {value: 0.004000011824515769, unit: s, stderr: 1.1627146725729112e-6, source: fit/pump}
  eta_vol0: {value: 0.9800041711839775, unit: '1', stderr: 8.28000806182906e-6, source: fit/pump}
  eta_voln: {value: 0.9302201855565682, unit: '1', stderr: 4.324914294978341e-4, source: fit/pump}
  p_voln: {value: 20132500.0, unit: Pa, stderr: null, note: given, source: fit/pump}
  inertia: {value: 0.019882670900940962, unit: kg m^2, stderr: 5.4384466337205606e-5, source: fit/pump}
  d_c_mot: {value: 1.4837146050917571, unit: N m, stderr: 0.012389272884258586, source: fit/pump}
  d_v_mot: {value: 0.02807325879834177, unit: N m s, stderr: 0.0011215102180974982, source: fit/pump}
  eta_hm:
    x: [1119394.0283260297, 2589921.4878530186, 5320901.055545999, 10572784.83957096, 15824668.623595921, 21076552.407620884]
    y: [0.7581915310823368, 0.8152025057287042, 0.8641613024859616, 0.9023054775289274, 0.9109172432088664, 0.9186624698317787]
    x_unit: Pa
    y_unit: '1'
    y_stderr: [0.0043221855566364644, 0.001610493780774005, 6.97741697780157e-4, 3.5255170905392933e-4, 2.471127424235177e-4, 0.0018748324799872653]
    interpolation: pchip
    source: fit/pump
polymers:
  PP:
    screw_friction: {value: 5.0e+5, unit: N s^n m^-(n+3), source: given}
    melt_temperature: {value: 503.15, unit: K, source: given}
    tait:
      b1: {value: 0.00129, unit: m^3/kg, source: given}
      b2: {value: 9.3e-7, unit: m^3 kg^-1 K^-1, source: given}
      b3: {value: 7.9e+7, unit: Pa, source: given}
      b4: {value: 0.0047, unit: 1/K, source: given}
      b5: {value: 410.0, unit: K, source: given}
      b6: {value: 1.5e-7, unit: K/Pa, source: given}
      b7: {value: 0.0001, unit: m^3/kg, source: given}
      b8: {value: 0.05, unit: 1/K, source: given}
      b9: {value: 1.0e-8, unit: 1/Pa, source: given}
      c1: {value: 0.0894, unit: '1', source: given}
    bulk_modulus:
      beta0: {value: 1006150012.0358716, unit: Pa, stderr: 7051481.836006304, source: fit/bulk_modulus}
      beta1: {value: 9.803179637653317, unit: '1', stderr: 0.3042594668639839, source: fit/bulk_modulus}
      beta2: {value: -3.734663510588134e-9, unit: 1/Pa, stderr: 2.2777263867038445e-9, source: fit/bulk_modulus}
    screw_stiffness: {value: 5.005024596210662e-12, unit: m/Pa, stderr: 7.1280039623215e-14, source: fit/bulk_modulus}
    flow_index: {value: 0.3500377655632377, unit: '1', stderr: 0.001623283427746495, source: fit/flow_index}
molds:
  A:
    polymer: PP
    fill_start: {value: 0.05501037391954652, unit: m, stderr: 5.9521979547612424e-6, source: fit/filling}
    fill_end: {value: 0.023200070152732892, unit: m, stderr: 1.198450791123467e-6, source: fit/filling}
    r_fz: {value: 94132038.51247841, unit: Pa s^n m^-n, stderr: 5118612.518999379, source: fit/filling}
    t_fz1: {value: 0.04792238411664647, unit: s, stderr: 0.002823612059550351, source: fit/filling}
    t_fz2: {value: 0.09785093615149044, unit: s, stderr: 0.0015205877256536605, source: fit/filling}
    r_no_x:
      x: [0.023200070152732892, 0.023393792758779276, 0.02408836344694686, 0.02497553230962431, 0.025868299192988706, 0.03163447815318618, 0.03420596717117679, 0.035332167419193664, 0.03596994476174085, 0.03758758613546506, 0.0384342667386761, 0.03972184300060662, 0.040005018686473, 0.042287461464633025, 0.04342366200260333, 0.04356680972137848, 0.04414377000146327, 0.044974196886876434, 0.045938553496701603, 0.04801189435204942, 0.04849863850498161, 0.049901219956165456, 0.050626665033200166, 0.052783610885970104, 0.05410323842341088, 0.05501037391954652]
      y: [120182194.70671722, 102014935.17725627, 57477069.255984955, 42893399.265265934, 36133402.24591563, 32330976.08552213, 29998094.062676292, 24646101.519643884, 21883556.493050024, 19196078.60485674, 18577111.25274788, 18912558.539033603, 18194901.68406535, 18483260.97489014, 17872870.086354382, 18491744.87429685, 17326278.850467518, 18150534.88745264, 17417976.850198995, 16881592.374657094, 15265273.34258376, 8316746.291772185, 7323707.689673218, 6057776.129562622, 5232561.853253986, 5232561.853253986]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [274510.1121208515, 4866812.112036085, 704653.7116502692, 265133.6330088783, 233737.28339007983, 247578.76669479566, 274179.3372469438, 218178.83489501142, 258127.77032265972, 186713.41519015311, 190343.74063326366, 202218.75148263347, 194729.0368141365, 203547.99250265444, 189294.62705684578, 216760.0013534564, 193973.95862017668, 221082.38582124954, 159656.52714069787, 210303.56956128718, 185461.0140255282, 104888.25927892594, 85656.94946464962, 83677.39105492135, 159999.5803873628, 239999.37058104423]
      interpolation: pchip
      source: fit/filling
  B:
    polymer: PP
    fill_start: {value: 0.05001129818707579, unit: m, stderr: 6.876823265968389e-6, source: fit/filling}
    fill_end: {value: 0.026099637715744115, unit: m, stderr: 1.1508617968730857e-6, source: fit/filling}
    r_fz: {value: 86986140.82509291, unit: Pa s^n m^-n, stderr: 7191378.704896913, source: fit/filling}
    t_fz1: {value: 0.0865848850685549, unit: s, stderr: 0.007181700589894443, source: fit/filling}
    t_fz2: {value: 0.15234398895245785, unit: s, stderr: 0.0026124553329822716, source: fit/filling}
    r_no_x:
      x: [0.026099637715744115, 0.026477053072791818, 0.028156825839000095, 0.029000477664559002, 0.02989124664818113, 0.031774649004898264, 0.03764684521644748, 0.04120711907940005, 0.04297755530894471, 0.045390949255340936, 0.04647952786895768, 0.046720601733991125, 0.04725856202594771, 0.04834544690706761, 0.05001129818707579]
      y: [150008189.9462052, 90454661.92753853, 36431496.820889786, 32437899.03189057, 28842093.43665891, 26970253.338712156, 22377530.039656375, 19864457.865136255, 17964634.298513446, 16677587.732032418, 15410313.63161392, 15708335.834236072, 14508798.937873745, 13578577.295091895, 13578577.295091895]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [269015.3428805414, 9150024.692362357, 265053.41219125246, 325082.7584293749, 240906.29969653775, 227691.26960020507, 215999.46174105283, 231198.73894601848, 214570.04856926377, 205703.05482558286, 158830.95850739756, 167787.98970975322, 195022.8165574752, 315130.03319917386, 472695.0497987608]
      interpolation: pchip
      source: fit/filling
fits:
  - subsystem: friction
    logs:
      - {path: /work/main/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
    method: 'eq. (2) fitted to F_fr = -2 A_ci p_ci - m_s dv/dt (eqs. (1), (5)) on injection strokes; lmfit least_squares (soft_l1) from a v_t0 grid, then leastsq without outliers'
    metrics:
      rmse: 12.948161439459763
      nrmse: 0.00786679586573226
      r2: 0.9986469259410599
      n_samples: 23647
      n_params: 4
      n_outliers: 38
      n_spikes_removed: 0
      residual_correlation_samples: 23.73397303469049
      cylinder_pressure_offset: -172.0744078050883
      cylinder_pressure_offset_stderr: 122.83515716991137
      cylinder_pressure_offset_logs: 6
      cylinder_pressure_offset_chi2_reduced: 0.9233755848774452
    warnings:
      - 'parameters d_v and d_q are correlated (-0.975); the logs do not separate them well'
      - 38 outlier samples (beyond 5 sigma) left out
      - screw_velocity derived from screw_position (smoothing derivative)
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:45:40Z"
  - subsystem: pump
    logs:
      - {path: /work/main/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'dead time: least squares of n_p(t) - n_p^d(t - t_dt); eta_vol (8): volume balance (7), (12), (14); J_p, d_c_mot, d_v_mot, eta_hm: drive torque (9)-(11); lmfit'
    metrics:
      dead_time_rms_speed_error: 0.005326168755954304
      cylinder_pressure_offset: -172.0744078050883
      cylinder_pressure_offset_stderr: 122.83515716991137
      pump_pressure_offset: 58435.842567855485
      pump_pressure_offset_stderr: 1212.0931051369655
      flow_supply_pressure_from_cylinder: 1.0
      valve_drop_ratio: 1.000632807112632
      supply_line.beta0: 599992262.0267243
      supply_line.beta0.stderr: 358213.9384093098
      supply_line.beta1: 3.9940326421162102
      supply_line.beta1.stderr: 0.06592328120550163
      corr_eta_voln_supply_line_beta1: -0.8381814060563036
      flow_rmse: 4.653667201074745e-8
      flow_nrmse: 1.6299804099186455e-4
      flow_r2: 0.9999991889677022
      flow_blocks: 389
      flow_chi2_reduced: 0.4023124149593031
      torque_lead: 5.599819883718878e-4
      torque_unresolved_intervals: 981
      torque_rmse: 0.45323140729244965
      torque_nrmse: 0.003188733640044846
      torque_r2: 0.9998264624056985
      r2: 0.9998264624056985
      rmse: 0.45323140729244965
      nrmse: 0.003188733640044846
      n_samples: 37862
    warnings:
      - 'profile lacks oil.supply_line: fitted jointly with eta_vol (linear in pressure), not written (`imm-ident fit bulk-modulus` writes the oil section): oil.supply_line: beta0 = 6e+08 Pa +/- 3.6e+05, beta1 = 3.99 +/- 0.066'
      - 'eta_hm: 1 of 7 knots not determined by these logs (stderr above 0.005, too few samples near them, or at a bound); left out'
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:46:32Z"
  - subsystem: bulk_modulus
    logs:
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'eq. (21) with q_no = 0, summed over blocks (screw travel = integral g(p, x) dp), beta of eq. (20); lmfit least_squares (soft_l1, 3 starts) then leastsq without outliers'
    metrics:
      rmse: 6.465693833995919e-6
      nrmse: 0.003575361201520251
      r2: 0.9996544413187903
      n_samples: 9270
      n_params: 4
      n_blocks: 92
      bulk_modulus.beta0: 1006150012.0358716
      bulk_modulus.beta0.stderr: 7051481.836006304
      bulk_modulus.beta1: 9.803179637653317
      bulk_modulus.beta1.stderr: 0.3042594668639839
      bulk_modulus.beta2: -3.734663510588134e-9
      bulk_modulus.beta2.stderr: 2.2777263867038445e-9
      p_min: 2103149.6221504444
      p_max: 164666875.45742953
      beta_rel_stderr_max: 0.010455866408411566
      n_cushion_volumes: 2
      cushion_length_min: 0.019949113147270808
      cushion_length_max: 0.09780168820908569
      x_s0_fitted: 0.008114972163530798
      x_s0_fitted_stderr: 4.5243810007532064e-4
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:46:54Z"
  - subsystem: bulk_modulus
    logs:
      - {path: /work/main/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
    method: 'volume balance (7), (8), (12), (14) summed over blocks, eta_vol from the profile; lmfit'
    metrics:
      rmse: 5.054844986223706e-8
      nrmse: 1.7705833458756497e-4
      r2: 0.9999991213451653
      n_samples: 29335
      n_blocks: 315
      p_max: 21677663.415836573
      cylinder_pressure_offset: -172.0744078050883
      pump_pressure_offset: 58435.842567855485
      cylinder_pressure_offset_stderr: 122.83515716991137
      pump_pressure_offset_stderr: 1212.0931051369655
      flow_supply_pressure_from_cylinder: 1.0
      valve_drop_ratio: 1.000632807112632
      supply_line.beta0: 600722248.2302189
      supply_line.beta0.stderr: 539012.2072659405
      supply_line.beta1: 3.9279802272097597
      supply_line.beta1.stderr: 0.05767630200541199
      supply_line.beta2: 0.0
    warnings:
      - 'the profile''s fitted pump.eta_vol0 and pump.eta_voln fitted again alongside the oil, each held to its value within its stderr'
      - 'oil.cylinder held at the profile''s value (only the sum of both compliances is seen against the end stop)'
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:47:12Z"
  - subsystem: pump
    logs:
      - {path: /work/main/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /work/main/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'dead time: least squares of n_p(t) - n_p^d(t - t_dt); eta_vol (8): volume balance (7), (12), (14); J_p, d_c_mot, d_v_mot, eta_hm: drive torque (9)-(11); lmfit'
    metrics:
      dead_time_rms_speed_error: 0.005326168755954304
      cylinder_pressure_offset: -172.0744078050883
      cylinder_pressure_offset_stderr: 122.83515716991137
      pump_pressure_offset: 58435.842567855485
      pump_pressure_offset_stderr: 1212.0931051369655
      flow_supply_pressure_from_cylinder: 1.0
      valve_drop_ratio: 1.000632807112632
      flow_rmse: 4.6174797243270476e-8
      flow_nrmse: 1.617334552498887e-4
      flow_r2: 0.9999991904693619
      flow_blocks: 395
      flow_chi2_reduced: 0.3284379995434951
      torque_lead: 5.599819883718878e-4
      torque_unresolved_intervals: 981
      torque_rmse: 0.45323140729244965
      torque_nrmse: 0.003188733640044846
      torque_r2: 0.9998264624056985
      r2: 0.9998264624056985
      rmse: 0.45323140729244965
      nrmse: 0.003188733640044846
      n_samples: 37862
    warnings:
      - 'the profile''s fitted oil moduli (supply_line.beta0, supply_line.beta1) fitted again alongside eta_vol, each held to its value within its stderr'
      - 'eta_hm: 1 of 7 knots not determined by these logs (stderr above 0.005, too few samples near them, or at a bound); left out'
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:47:30Z"
  - subsystem: flow_index
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
    method: 'Remark 5: ln(p_ac - p0) = n ln(q_no/A_no) + ln r_no,x(x_k) on 28 matched 0.5 mm stroke bins of constant velocity (30.2 mm/s, 136.1 mm/s), q_no from (21), bin nuisances eliminated, lmfit'
    metrics:
      rmse: 0.005869114457265041
      nrmse: 0.002630229926634544
      r2: 0.9996364035394266
      n_samples: 554
      n_bins: 28
      n_points: 56
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:47:58Z"
  - subsystem: filling
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_pack_slow.mcap, sha256: "311a832076de12363d90d64a21f7482640d4aff93c9f1857fd6c1781910946be"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_pack_fast.mcap, sha256: "f08b6e46c04dcb128b0afc3e9be05220b42e62801b52d90a1e4ada53078e4fb6"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 26 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, the melt''s compressibility corrected by -0.10 % (and +0.17 % per 50 MPa)'
    metrics:
      rmse: 0.046066221345443775
      nrmse: 0.014652202824696413
      r2: 0.9935075993386522
      n_samples: 5646
      n_knots: 26
      packing_rmse_x: 9.625612417459993e-7
    warnings:
      - 'r_fz and t_fz1 correlated (+0.986): the packing phase does not separate them well'
      - 'r_fz and t_fz2 correlated (+0.994): the packing phase does not separate them well'
      - 't_fz1 and t_fz2 correlated (+0.968): the packing phase does not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:49:37Z"
  - subsystem: filling
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_B_slow.mcap, sha256: "8bf214e97fdfdabcce8815ee1fa43671d0ef206208255642487045881e8ee791"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_fast.csv, sha256: "4100489690b402f542dc22d351668f5f231ffb30f739bca27153101e4b8c4768"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_pack_slow.mcap, sha256: "eda0840b3df0dd08be5e01f1daa01f16106419efd6e4ad40eb196cfa510f12cd"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_pack_fast.mcap, sha256: "3bebc2735284f61b7ddf580ac691a0beabb8ed51af649c9839470a4ad732ded1"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 15 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, force balance (1) and melt sensor, weights 0.97 : 0.03, the melt''s compressibility corrected by -0.12 % (and +0.19 % per 50 MPa)'
    metrics:
      rmse: 0.04233569625417202
      nrmse: 0.017860824195043267
      r2: 0.9852537883647056
      n_samples: 4945
      n_knots: 15
      packing_rmse_x: 1.0119510849494096e-6
    warnings:
      - 'r_fz and t_fz1 correlated (+0.993): the packing phase does not separate them well'
      - 'r_fz and t_fz2 correlated (+0.997): the packing phase does not separate them well'
      - 't_fz1 and t_fz2 correlated (+0.983): the packing phase does not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T09:51:51Z"
