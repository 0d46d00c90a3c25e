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
    beta0: {value: 600030889.7289879, unit: Pa, stderr: 358084.7171054761, source: fit/pump}
    beta1: {value: 3.978702840761936, unit: '1', stderr: 0.0658826117234889, source: fit/pump}
    beta2: {value: 0.0, unit: 1/Pa, stderr: null, note: 'not fitted: the joint fit is linear in pressure', source: fit/pump}
pump:
  dead_time: {value: 0.004000011824515769, unit: s, stderr: 1.1627146725729112e-6, source: fit/pump}
  eta_vol0: {value: 0.9800050187403688, unit: '1', stderr: 9.083816086067056e-6, source: fit/pump}
  eta_voln: {value: 0.9301089287739353, unit: '1', stderr: 7.003961242210248e-4, source: fit/pump}
  p_voln: {value: 20132500.0, unit: Pa, stderr: null, note: given, source: fit/pump}
  inertia: {value: 0.019882670900940962, unit: kg m^2, stderr: 1.1918272507677569e-4, source: fit/pump}
  d_c_mot: {value: 1.4837146050917571, unit: N m, stderr: 0.015426402483722002, source: fit/pump}
  d_v_mot: {value: 0.02807325879834177, unit: N m s, stderr: 0.0011960621187475549, source: fit/pump}
  eta_hm:
    x: [1119394.0283260297, 2589921.4878530186, 5320901.055545999, 10572784.83957096, 15824668.623595921, 21076552.407620884]
    y: [0.7581915310823368, 0.8152025057287042, 0.8641613024859616, 0.9023054775289274, 0.9109172432088664, 0.9186624698317787]
    x_unit: Pa
    y_unit: '1'
    y_stderr: [0.004536801725870419, 0.0016190683206831317, 6.989586767757837e-4, 3.525520851383456e-4, 2.476835586542704e-4, 0.0020137219438862365]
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
      beta0: {value: 992385215.8579239, unit: Pa, stderr: 7707861.7279998325, source: fit/bulk_modulus}
      beta1: {value: 10.184741396589384, unit: '1', stderr: 0.32818658439932924, source: fit/bulk_modulus}
      beta2: {value: -5.882173402575495e-9, unit: 1/Pa, stderr: 2.43242986121183e-9, source: fit/bulk_modulus}
    screw_stiffness: {value: 4.980463914127931e-12, unit: m/Pa, stderr: 7.55222875521697e-14, source: fit/bulk_modulus}
    flow_index: {value: 0.3500269269141458, unit: '1', stderr: 0.001624425732976205, source: fit/flow_index}
molds:
  A:
    polymer: PP
    fill_start: {value: 0.055014339916711105, unit: m, stderr: 6.189595656562424e-6, source: fit/filling}
    fill_end: {value: 0.023200364214112177, unit: m, stderr: 1.2013923755560596e-6, source: fit/filling}
    r_fz: {value: 94514014.84631617, unit: Pa s^n m^-n, stderr: 4797237.177119691, source: fit/filling}
    t_fz1: {value: 0.04684065659162286, unit: s, stderr: 0.0026159572501503817, source: fit/filling}
    t_fz2: {value: 0.09863216367050999, unit: s, stderr: 0.00146847514032619, source: fit/filling}
    r_no_x:
      x: [0.023200364214112177, 0.023393764682669252, 0.023950376830924755, 0.024975534944764104, 0.025868288034638462, 0.03163449449623575, 0.03420481011675422, 0.03533217709484739, 0.035969903633393446, 0.03758754646139225, 0.038434244695734726, 0.03972181263789226, 0.04000499775440275, 0.04228748957473125, 0.04342369962316913, 0.04356684104527315, 0.04414374213992187, 0.04497422564767421, 0.0459385633982729, 0.0480135946640711, 0.0484986258367536, 0.049901281543388944, 0.05062670656201973, 0.05278581515902808, 0.05410312346671957, 0.055014339916711105]
      y: [119841759.07673953, 101876609.14966433, 61716065.55139294, 42885917.653868176, 36132835.8323315, 32329722.70604499, 29993517.147410434, 24644416.068977766, 21883365.175349336, 19196565.852690887, 18577661.82319454, 18912958.482085843, 18195433.1874492, 18483733.151934545, 17873400.159222215, 18492198.987282913, 17326784.8845578, 18151077.35538441, 17418591.750268273, 16888397.63023106, 15279235.515062572, 8321642.173397353, 7325203.0457061995, 6059005.579045838, 5234083.40982472, 5234083.40982472]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [277089.64174648654, 4860225.491719917, 589201.0026494355, 264410.52452294616, 233312.5178713506, 247158.16616518897, 268651.4592451355, 217966.35879422716, 259929.1680321864, 186768.6380674786, 190376.39418126375, 202260.13488871418, 194771.90897187905, 203598.76561969152, 189399.916726373, 216845.0330048613, 194049.23012568944, 221204.72973640033, 159750.6546183125, 211012.13238205752, 186479.82909541953, 104507.91185811741, 85968.55127767009, 76888.04858259216, 161195.76086331703, 241793.64129497556]
      interpolation: pchip
      source: fit/filling
  B:
    polymer: PP
    fill_start: {value: 0.050013194809831366, unit: m, stderr: 6.7666811144731524e-6, source: fit/filling}
    fill_end: {value: 0.026099844679992445, unit: m, stderr: 1.141877583815813e-6, source: fit/filling}
    r_fz: {value: 77352524.5797692, unit: Pa s^n m^-n, stderr: 5335332.82717161, source: fit/filling}
    t_fz1: {value: 0.07649663506430159, unit: s, stderr: 0.005624153808393915, source: fit/filling}
    t_fz2: {value: 0.14936711118869192, unit: s, stderr: 0.002121231605420078, source: fit/filling}
    r_no_x:
      x: [0.026099844679992445, 0.026476656228684163, 0.02815682961871206, 0.029000449659480794, 0.02989125799685951, 0.03177466948060472, 0.03506345373630587, 0.03669356676385313, 0.037239173487193404, 0.037646878998423096, 0.0406503146642873, 0.04473409546518895, 0.04647950828908309, 0.04672066258309809, 0.04725854594767689, 0.04834529281571225, 0.050013194809831366]
      y: [149849637.6718905, 90260876.82156901, 36425209.04045079, 32433585.930001587, 28841491.76135973, 26969596.714224428, 24012145.96578274, 23302558.933967758, 22130475.03822497, 22377597.102726396, 19815321.063348424, 16860191.769694842, 15411518.185395904, 15710185.996965053, 14508178.096052684, 13580630.692326343, 13580630.692326343]
      x_unit: m
      y_unit: Pa s^n m^-n
      y_stderr: [292250.5165198466, 9077071.236736668, 264356.14939981187, 321711.67276047886, 240534.64271996662, 227438.51271198958, 218441.32602549996, 245001.9040183988, 217622.35568598364, 215921.35249602466, 207448.34152241962, 159811.7102413844, 159058.333719582, 168122.99884179703, 195757.3095339696, 316715.99157708645, 475073.9873656297]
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
    created: "2026-12-17T16:03:33Z"
    correlations:
      'friction.d_v:friction.d_q': -0.9751589611891335
      'friction.d_v:friction.d_c': -0.9384479794195048
      'friction.d_v:friction.v_t0': -0.5698694904320386
      'friction.d_q:friction.d_c': 0.8679417105938156
      'friction.d_q:friction.v_t0': 0.5126845721646508
      'friction.d_c:friction.v_t0': 0.6452827555503654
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
      supply_line.beta0: 600030889.7289879
      supply_line.beta0.stderr: 358084.7171054761
      supply_line.beta1: 3.978702840761936
      supply_line.beta1.stderr: 0.0658826117234889
      corr_eta_voln_supply_line_beta1: -0.838154163842767
      eta_voln_fitted: 0.9301089287739353
      eta_voln_fitted_stderr: 7.003961242210248e-4
      flow_rmse: 4.657017993755986e-8
      flow_nrmse: 1.6311461054079035e-4
      flow_r2: 0.999999187801803
      flow_blocks: 389
      flow_chi2_reduced: 0.401971942837298
      torque_lead: 5.599819883718878e-4
      torque_lead_uncertainty: 2.8867513459480916e-4
      torque_unresolved_intervals: 981
      torque_rmse: 0.45323140729244965
      torque_nrmse: 0.003188733640044846
      torque_r2: 0.9998264624056985
      r2: 0.9998264624056985
      rmse: 0.45323140729244965
      nrmse: 0.003188733640044846
      n_samples: 37862
    warnings:
      - 'the profile''s oil lacks supply_line: fitted jointly with eta_vol (linear in pressure) and written with it: oil.supply_line: beta0 = 6e+08 Pa +/- 3.6e+05, beta1 = 3.98 +/- 0.066'
      - 'eta_hm: 1 of 7 knots not determined by these logs (stderr above 0.005, too few samples near them, or at a bound); left out'
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:03:38Z"
    correlations:
      'pump.eta_vol0:pump.eta_voln': -0.059582991377968034
      'pump.inertia:pump.d_c_mot': -0.002419956082928808
      'pump.inertia:pump.d_v_mot': 0.055568512296202494
      'pump.d_c_mot:pump.d_v_mot': -0.09242327590114686
  - subsystem: bulk_modulus
    logs:
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_large.mcap, sha256: "49bd7279a989d9f12b855de2cd070fa43ff0c4c8abf5f44d87e7b0425d47b69b"}
      - {path: /work/main/datasets/demo-servo-01/melt_cushion_small.mcap, sha256: "495c11dc2317c74701392ef1dd2496241be2106ea48bc46079f835f6d4323a08"}
    method: 'eq. (21) with q_no = 0, summed over blocks (screw travel = integral g(p, x) dp), beta of eq. (20); lmfit least_squares (soft_l1, 3 starts) then leastsq without outliers'
    metrics:
      rmse: 7.708494563510101e-6
      nrmse: 0.004450345021316877
      r2: 0.9995010149161683
      n_samples: 9230
      n_params: 4
      n_blocks: 92
      bulk_modulus.beta0: 992385215.8579239
      bulk_modulus.beta0.stderr: 7707861.7279998325
      bulk_modulus.beta1: 10.184741396589384
      bulk_modulus.beta1.stderr: 0.32818658439932924
      bulk_modulus.beta2: -5.882173402575495e-9
      bulk_modulus.beta2.stderr: 2.43242986121183e-9
      p_min: 2142912.4830264547
      p_max: 164666875.45742953
      beta_rel_stderr_max: 0.011091732929875399
      n_cushion_volumes: 2
      cushion_length_min: 0.01992896564915858
      cushion_length_max: 0.0977629014881985
      x_s0_fitted: 0.007803562229014982
      x_s0_fitted_stderr: 4.743461434910954e-4
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:03:40Z"
    correlations:
      'polymers.PP.bulk_modulus.beta0:polymers.PP.bulk_modulus.beta1': -0.7630518317300246
      'polymers.PP.bulk_modulus.beta0:polymers.PP.bulk_modulus.beta2': 0.6903825313462709
      'polymers.PP.bulk_modulus.beta1:polymers.PP.bulk_modulus.beta2': -0.9288167950326057
  - subsystem: flow_index
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
    method: 'Remark 5: ln(p_ac - p0) = n ln(q_no/A_no) + ln r_no,x(x_k) on 28 matched 0.5 mm stroke bins of constant velocity (30.2 mm/s, 136.1 mm/s), q_no from (21), bin nuisances eliminated, lmfit'
    metrics:
      rmse: 0.005876704886361555
      nrmse: 0.0026336315596936733
      r2: 0.9996354624646494
      n_samples: 554
      n_bins: 28
      n_points: 56
    warnings: []
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:03:41Z"
  - subsystem: filling
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_A_slow.mcap, sha256: "52ef9c9d9abcb4cd67c58240801e17f91f81877d2a0d2d834a07e00b85652c97"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_fast.mcap, sha256: "2e5ddad55daf7e55c5f1d29e642b035af0df3c8b083e3fbc891279fbe969a9df"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_pack_slow.mcap, sha256: "311a832076de12363d90d64a21f7482640d4aff93c9f1857fd6c1781910946be"}
      - {path: /work/main/datasets/demo-servo-01/injection_A_pack_fast.mcap, sha256: "f08b6e46c04dcb128b0afc3e9be05220b42e62801b52d90a1e4ada53078e4fb6"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 26 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, the melt''s compressibility corrected by +0.19 % (and -0.06 % per 50 MPa)'
    metrics:
      rmse: 0.04537934672942548
      nrmse: 0.014436374868781042
      r2: 0.9937002384594915
      n_samples: 5643
      n_knots: 26
      packing_rmse_x: 9.635301588106454e-7
    warnings:
      - 'parameters r_fz and t_fz1 are correlated (+0.985); the logs do not separate them well'
      - 'parameters r_fz and t_fz2 are correlated (+0.994); the logs do not separate them well'
      - 'parameters t_fz1 and t_fz2 are correlated (+0.966); the logs do not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:03:49Z"
    correlations:
      'molds.A.r_fz:molds.A.t_fz1': 0.9851528801550561
      'molds.A.r_fz:molds.A.t_fz2': 0.9939584023485155
      'molds.A.t_fz1:molds.A.t_fz2': 0.9659754415812952
  - subsystem: filling
    logs:
      - {path: /work/main/datasets/demo-servo-01/injection_B_slow.mcap, sha256: "8bf214e97fdfdabcce8815ee1fa43671d0ef206208255642487045881e8ee791"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_fast.csv, sha256: "4100489690b402f542dc22d351668f5f231ffb30f739bca27153101e4b8c4768"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_pack_slow.mcap, sha256: "eda0840b3df0dd08be5e01f1daa01f16106419efd6e4ad40eb196cfa510f12cd"}
      - {path: /work/main/datasets/demo-servo-01/injection_B_pack_fast.mcap, sha256: "3bebc2735284f61b7ddf580ac691a0beabb8ed51af649c9839470a4ad732ded1"}
    method: 'p_ac from melt_pressure; q_no from (21); r_no from (23); fill end by the packing fit''s chi-square profile over the fill end (around the change point r_no,x(x) -> r_no,t(t) and the coarse scan); r_no,x pchip on 17 adaptive knots; (24) by lmfit on the packing positions (21) with p_ac from force balance (1) and melt sensor, weights 0.96 : 0.04, force balance (1) and melt sensor, weights 0.97 : 0.03, the melt''s compressibility corrected by +0.14 % (and -0.04 % per 50 MPa)'
    metrics:
      rmse: 0.0426650332767472
      nrmse: 0.018020722830428174
      r2: 0.9850056997013976
      n_samples: 4945
      n_knots: 17
      packing_rmse_x: 1.0120721135433972e-6
    warnings:
      - 'parameters r_fz and t_fz1 are correlated (+0.990); the logs do not separate them well'
      - 'parameters r_fz and t_fz2 are correlated (+0.996); the logs do not separate them well'
      - 'parameters t_fz1 and t_fz2 are correlated (+0.979); the logs do not separate them well'
    tool: imm-ident 0.1.0
    created: "2026-12-17T16:03:58Z"
    correlations:
      'molds.B.r_fz:molds.B.t_fz1': 0.9895182996768682
      'molds.B.r_fz:molds.B.t_fz2': 0.9959842045074184
      'molds.B.t_fz1:molds.B.t_fz2': 0.9787364876262551
