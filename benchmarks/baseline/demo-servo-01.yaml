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
  d_v: {value: 4017.4425415193414, unit: N s/m, stderr: 48.091744497552334, source: fit/friction}
  d_q: {value: 7918.943805804701, unit: N s^2/m^2, stderr: 257.7808920892435, source: fit/friction}
  d_c: {value: 1501.72207580115, unit: N, stderr: 2.0969358621015743, source: fit/friction}
  v_t0: {value: 0.007997555940306732, unit: m/s, stderr: 2.0084697141735798e-5, source: fit/friction}
oil:
  cylinder:
    beta0: {value: 1.2e+9, unit: Pa, source: given}
    beta1: {value: 6.0, unit: '1', source: given}
    beta2: {value: -2.0e-8, unit: 1/Pa, source: given}
  density: {value: 870.0, unit: kg/m^3, source: given}
  vapour_pressure_upper: {value: 2.0e+4, unit: Pa, source: given}
  vapour_pressure_lower: {value: 2000.0, unit: Pa, source: given}
  supply_line:
    beta0: {value: 600674905.1391081, unit: Pa, stderr: 520007.27360753884, source: fit/bulk_modulus}
    beta1: {value: 3.9387597545996025, unit: '1', stderr: 0.04788926122378999, source: fit/bulk_modulus}
    beta2: {value: 0.0, unit: 1/Pa, stderr: null, note: 'not fitted: held at the profile''s value or 0', source: fit/bulk_modulus}
pump:
  dead_time: {value: 0.004000011824515769, unit: s, stderr: 1.1627146725729112e-6, source: fit/pump}
  eta_vol0: {value: 0.9800030082729765, unit: '1', stderr: 8.27798457216042e-6, source: fit/pump}
  eta_voln: {value: 0.9297914508734604, unit: '1', stderr: 1.7180600268078272e-4, source: fit/pump}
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
      beta0: {value: 1007135152.6376272, unit: Pa, stderr: 7031404.279869132, source: fit/bulk_modulus}
      beta1: {value: 9.764128935815249, unit: '1', stderr: 0.30314193961168545, source: fit/bulk_modulus}
      beta2: {value: -3.5304291189888197e-9, unit: 1/Pa, stderr: 2.270398095174159e-9, source: fit/bulk_modulus}
    screw_stiffness: {value: 5.000351788344126e-12, unit: m/Pa, stderr: 7.107574618053717e-14, source: fit/bulk_modulus}
    flow_index: {value: 0.34965639801462084, unit: '1', stderr: 0.0012999308858451027, source: fit/flow_index}
molds:
  A:
    polymer: PP
    fill_start: {value: 0.05500577135953531, unit: m, stderr: 6.289706086132258e-6, source: fit/filling}
    fill_end: {value: 0.023199925139196588, unit: m, stderr: 1.0529809348173976e-6, source: fit/filling}
    r_fz: {value: 94336708.4287537, unit: Pa s^n m^-n, stderr: 4560457.3503107, source: fit/filling}
    t_fz1: {value: 0.04816630076690007, unit: s, stderr: 0.0025159793304690044, source: fit/filling}
    t_fz2: {value: 0.09793445497076282, unit: s, stderr: 0.0013507236495933846, source: fit/filling}
    r_no_x:
      x: [0.023199925139196588, 0.023360821471019505, 0.023950387857639116, 0.02497553301439284, 0.02586828600378489, 0.027090667277833044, 0.027100568983412055, 0.028219865398913843, 0.028635164726701922, 0.02918113304158738, 0.029728349704138648, 0.02974502550420039, 0.030431188963300992, 0.03176481643484502, 0.034205971815648925, 0.03596992294458292, 0.03801064464061924, 0.038434272036122825, 0.04228745948743989, 0.043139711743686755, 0.04356680610581576, 0.04414375668505067, 0.04497420881913409, 0.04593855000786915, 0.04801179574229507, 0.048935617508586354, 0.04964536879767483, 0.0501890569610516, 0.05035792982728069, 0.050900883847757025, 0.05162951634200669, 0.0528211924462397, 0.054166136782409224, 0.05453070222107995, 0.05500577135953531]
      y: [120243135.44823883, 102004925.059963, 61367725.76728949, 42895376.43241832, 36137126.084041834, 34367243.58108915, 34998523.112787, 33475897.179807294, 33867355.96101619, 32943458.8902245, 33626056.8640015, 32796725.739098538, 32486466.17140538, 32570794.375780314, 29997800.00945463, 21880638.87212351, 19210455.470008437, 18565296.466002215, 18479554.2958263, 17714377.838980276, 18478484.783585083, 17313719.549248043, 18136465.94547359, 17411990.721039798, 16855877.116193127, 13267963.522967562, 8965526.475384599, 7836344.693509604, 7369026.832454415, 7230903.610378854, 6540585.80220354, 6040687.505015964, 5221809.6428464465, 4506672.227903801, 4506672.227903801]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [240893.62040836344, 3228668.6521613416, 732260.4299168894, 265037.56786011707, 233736.83584899103, 223310.13929498172, 243046.43114316088, 215782.12115032654, 238306.9564683086, 233922.45782347277, 244209.2814723038, 227346.0115768458, 235842.89219119778, 260089.37056128788, 274133.923429978, 230464.88815656528, 199301.78252544574, 190261.55873260731, 203494.92119899765, 289264.96899371856, 216633.29276333723, 193904.3248314183, 220970.9300695234, 159618.73654900974, 222472.16953351675, 207965.58124437675, 198318.90376127526, 100307.17386545123, 99103.34438798802, 85177.1987406683, 99379.78159609617, 79751.69022700368, 90967.80662140198, 405247.90019715624, 607871.8502957344]
      interpolation: pchip
      source: fit/filling
  B:
    polymer: PP
    fill_start: {value: 0.05000957418420612, unit: m, stderr: 6.7308478707725095e-6, source: fit/filling}
    fill_end: {value: 0.02609960839552409, unit: m, stderr: 1.0117084097995585e-6, source: fit/filling}
    r_fz: {value: 88236159.8144771, unit: Pa s^n m^-n, stderr: 6533864.517117092, source: fit/filling}
    t_fz1: {value: 0.08749878647118241, unit: s, stderr: 0.006498987721727735, source: fit/filling}
    t_fz2: {value: 0.15297408413545943, unit: s, stderr: 0.002361778385287313, source: fit/filling}
    r_no_x:
      x: [0.02609960839552409, 0.026326918099320445, 0.02677958957304577, 0.027068644851499526, 0.028156826017687757, 0.029000481579294576, 0.029891246530979607, 0.03233092316357348, 0.03506348109003405, 0.0366935413943688, 0.03723914366679474, 0.03764684180867345, 0.0388789759597639, 0.039980868509113476, 0.04216459502326773, 0.04405411161636092, 0.04460997710831585, 0.04539093931637258, 0.04554666001574838, 0.04647953049418123, 0.04672059612392187, 0.0473385309554093, 0.04757962387411433, 0.04788565610017809, 0.048748921444793814, 0.05000957418420612]
      y: [149968433.33889773, 94087882.05511196, 72090705.6651063, 57713188.2488702, 36461571.45235692, 32457286.00793157, 28868776.548460785, 26487918.70681561, 24026262.27553734, 23315978.820039425, 22142630.17046725, 22398252.950798806, 21214467.16412228, 20873985.041238725, 18666918.960673843, 17675310.142641738, 16630174.100543944, 16683631.398367139, 16004529.534749087, 15414979.235665657, 15721274.714597695, 15305650.290124064, 14552208.243471527, 14892609.593780944, 13090988.41209867, 13090988.41209867]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [244309.2939602672, 1145739.1633658288, 1184734.5482269416, 719753.6938316815, 265095.6902736602, 352999.5829645503, 240972.88786608167, 230709.32313444343, 218595.27105444312, 245189.1389702504, 217734.0506596775, 216050.2709146101, 222660.70092529865, 225016.2845187397, 203628.69084000823, 189423.28882965868, 243612.12192450475, 225439.80624861983, 232317.80016407234, 158775.37188802756, 167803.83931210593, 185105.63172859108, 231438.6582055223, 185626.454622534, 412843.017641948, 619264.526462922]
      interpolation: pchip
      source: fit/filling
fits:
  - subsystem: friction
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
    method: 'eq. (2) fitted to F_fr = -2 A_ci p_ci - m_s dv/dt (eqs. (1), (5)) on injection strokes; lmfit least_squares (soft_l1) from a v_t0 grid, then leastsq without outliers'
    metrics:
      rmse: 13.10591326455817
      nrmse: 0.007965315604103889
      r2: 0.998613880766688
      n_samples: 23429
      n_params: 4
      n_outliers: 36
      n_spikes_removed: 0
      residual_correlation_samples: 22.61056873683596
      cylinder_pressure_offset: -172.0744078050883
      cylinder_pressure_offset_stderr: 122.83515716991137
      cylinder_pressure_offset_logs: 6
      cylinder_pressure_offset_chi2_reduced: 0.9233755848774452
    warnings:
      - 'parameters d_v and d_q are correlated (-0.974); the logs do not separate them well'
      - 36 outlier samples (beyond 5 sigma) left out
      - screw_velocity derived from screw_position (smoothing derivative)
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:14:30Z"
  - subsystem: pump
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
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
    created: "2026-12-17T08:15:31Z"
  - subsystem: bulk_modulus
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'eq. (21) with q_no = 0, summed over blocks (screw travel = integral g(p, x) dp), beta of eq. (20); lmfit least_squares (soft_l1, 3 starts) then leastsq without outliers'
    metrics:
      rmse: 6.454833009540326e-6
      nrmse: 0.003569355446937366
      r2: 0.999655627791384
      n_samples: 9273
      n_params: 4
      n_blocks: 92
      bulk_modulus.beta0: 1007135152.6376272
      bulk_modulus.beta0.stderr: 7031404.279869132
      bulk_modulus.beta1: 9.764128935815249
      bulk_modulus.beta1.stderr: 0.30314193961168545
      bulk_modulus.beta2: -3.5304291189888197e-9
      bulk_modulus.beta2.stderr: 2.270398095174159e-9
      p_min: 2104526.957366165
      p_max: 164674072.60184276
      beta_rel_stderr_max: 0.010426097773222079
      n_cushion_volumes: 2
      cushion_length_min: 0.019949113147270808
      cushion_length_max: 0.09780168820908569
      x_s0_fitted: 0.008046033637157014
      x_s0_fitted_stderr: 4.496812688694291e-4
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:16:12Z"
  - subsystem: bulk_modulus
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
    method: 'volume balance (7), (8), (12), (14) summed over blocks, eta_vol from the profile; lmfit'
    metrics:
      rmse: 5.055308211920513e-8
      nrmse: 1.7707471987627992e-4
      r2: 0.9999991211823404
      n_samples: 29335
      n_blocks: 315
      p_max: 21677663.415836573
      cylinder_pressure_offset: -172.0744078050883
      pump_pressure_offset: 58435.842567855485
      cylinder_pressure_offset_stderr: 122.83515716991137
      pump_pressure_offset_stderr: 1212.0931051369655
      flow_supply_pressure_from_cylinder: 1.0
      valve_drop_ratio: 1.000632807112632
      supply_line.beta0: 600674905.1391081
      supply_line.beta0.stderr: 520007.27360753884
      supply_line.beta1: 3.9387597545996025
      supply_line.beta1.stderr: 0.04788926122378999
      supply_line.beta2: 0.0
    warnings:
      - 'oil.cylinder held at the profile''s value (only the sum of both compliances is seen against the end stop)'
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:16:45Z"
  - subsystem: pump
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_1.mcap, sha256: "9b2c4861707c8c09f5aa2bd642df921c549a480c11577ab4e7622871257f82ea"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_2.mcap, sha256: "74252b00986c2a2269e8b25b4b7319cf5945dee75811872aff804344a048b25f"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_3.mcap, sha256: "119e225b69133dcce631c2745212d444b878c873b77d58fb72c68d8c00b9a5cc"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_4.mcap, sha256: "c21194279bd3bcc560d2036f2804107c589101cf2221ec7d77c0b0bf42b973de"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_5.mcap, sha256: "3e988fc15cfe9c71694eac874b5067d127dccdd63769b7165f67b752c4fae048"}
      - {path: /tmp/core/base/datasets/demo-servo-01/dry_run_6.mcap, sha256: "630a95648a27e717fec098c81d373f5ae32b4a3babfb2dace7a24177d7b29d9d"}
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /tmp/core/base/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'dead time: least squares of n_p(t) - n_p^d(t - t_dt); eta_vol (8): volume balance (7), (12), (14); J_p, d_c_mot, d_v_mot, eta_hm: drive torque (9)-(11); lmfit'
    metrics:
      dead_time_rms_speed_error: 0.005326168755954304
      cylinder_pressure_offset: -172.0744078050883
      cylinder_pressure_offset_stderr: 122.83515716991137
      pump_pressure_offset: 58435.842567855485
      pump_pressure_offset_stderr: 1212.0931051369655
      flow_supply_pressure_from_cylinder: 1.0
      valve_drop_ratio: 1.000632807112632
      flow_rmse: 4.606076288253272e-8
      flow_nrmse: 1.6133925653592722e-4
      flow_r2: 0.9999991949102245
      flow_blocks: 397
      flow_chi2_reduced: 0.3291621932581877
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
      - 'eta_hm: 1 of 7 knots not determined by these logs (stderr above 0.005, too few samples near them, or at a bound); left out'
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:17:15Z"
  - subsystem: flow_index
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
    method: 'Remark 5: ln(p_ac - p0) = n ln(q_no/A_no) + ln r_no,x(x_k) on 28 matched 0.5 mm stroke bins of constant velocity (30.2 mm/s, 136.1 mm/s), q_no from (21), bin nuisances eliminated, lmfit'
    metrics:
      rmse: 0.005881261430722137
      nrmse: 0.0026341793053450174
      r2: 0.9996340989944921
      n_samples: 554
      n_bins: 28
      n_points: 56
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:17:52Z"
  - subsystem: filling
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_pack_slow.mcap, sha256: "311a832076de12363d90d64a21f7482640d4aff93c9f1857fd6c1781910946be"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_A_pack_fast.mcap, sha256: "f08b6e46c04dcb128b0afc3e9be05220b42e62801b52d90a1e4ada53078e4fb6"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 35 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, the melt''s compressibility corrected by -0.11 % (and +0.20 % per 50 MPa)'
    metrics:
      rmse: 0.06658841556035469
      nrmse: 0.019457923927825253
      r2: 0.9911813038019475
      n_samples: 6031
      n_knots: 35
      packing_rmse_x: 9.63384059863166e-7
    warnings:
      - 'r_fz and t_fz1 correlated (+0.987): the packing phase does not separate them well'
      - 'r_fz and t_fz2 correlated (+0.994): the packing phase does not separate them well'
      - 't_fz1 and t_fz2 correlated (+0.968): the packing phase does not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:20:15Z"
  - subsystem: filling
    logs:
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_B_slow.mcap, sha256: "8bf214e97fdfdabcce8815ee1fa43671d0ef206208255642487045881e8ee791"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_B_fast.csv, sha256: "4100489690b402f542dc22d351668f5f231ffb30f739bca27153101e4b8c4768"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_B_pack_slow.mcap, sha256: "eda0840b3df0dd08be5e01f1daa01f16106419efd6e4ad40eb196cfa510f12cd"}
      - {path: /tmp/core/base/datasets/demo-servo-01/injection_B_pack_fast.mcap, sha256: "3bebc2735284f61b7ddf580ac691a0beabb8ed51af649c9839470a4ad732ded1"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 26 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, force balance (1) and melt sensor, weights 0.97 : 0.03, the melt''s compressibility corrected by -0.14 % (and +0.22 % per 50 MPa)'
    metrics:
      rmse: 0.10069566371380473
      nrmse: 0.04079701074498325
      r2: 0.9683126202194113
      n_samples: 5346
      n_knots: 26
      packing_rmse_x: 1.011883862844073e-6
    warnings:
      - 'r_fz and t_fz1 correlated (+0.993): the packing phase does not separate them well'
      - 'r_fz and t_fz2 correlated (+0.997): the packing phase does not separate them well'
      - 't_fz1 and t_fz2 correlated (+0.984): the packing phase does not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T08:23:47Z"
