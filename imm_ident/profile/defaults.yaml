# Defaults of profile values that a fit may leave undetermined (issue 19, item 6).
#
# A downstream fitter that needs one of these and finds it missing from the profile
# uses the value here with a warning, and widens its own errors by the effect of the
# value's range (taken as a uniform distribution over it). Units and physical ranges
# of every key are those of imm_ident/profile/schema.py (a test checks that they agree);
# each entry says where its value and range come from.
friction.v_t0:
  value: 0.005
  unit: m/s
  range: [0.001, 0.010]
  source: >-
    Stribeck (transition) velocity of hydraulic cylinder seals, 1-10 mm/s, a lab cylinder
    7 mm/s (shared/spec/machine-ranges.md, section 5); the value is the range's middle on a
    log scale
friction.breakaway_velocity:
  value: 0.002
  unit: m/s
  range: [0.001, 0.005]
  source: >-
    breakaway velocity D_v of the valve machine's Coulomb term (6.18), 1-5 mm/s, the
    thesis's machine 2 mm/s (docs/zoo.md, the friction ranges; shared/spec/machine-ranges.md,
    section 5)
relief_valve.natural_frequency:
  value: 60.0
  unit: rad/s
  range: [40.0, 400.0]
  source: >-
    natural frequency of the relief valve's line-pressure transient, 40-400 rad/s with the
    line (the valve alone 50-500 Hz, shared/spec/machine-ranges.md, section 8); the value
    the thesis's machine (6.1.4.1)
relief_valve.damping_ratio:
  value: 0.3
  unit: '1'
  range: [0.05, 0.5]
  source: >-
    damping ratio of the relief valve's transient, 0.05-0.5 (shared/spec/machine-ranges.md,
    section 8); the value the range's middle
relief_valve.delay:
  value: 0.02
  unit: s
  range: [0.005, 0.030]
  source: >-
    delay of the relief valve's transient, 5-30 ms with the valve's own 0-5 ms
    (shared/spec/machine-ranges.md, section 8); the value the thesis's machine (20 ms)
oil.density:
  value: 870.0
  unit: kg/m^3
  range: [860.0, 880.0]
  source: >-
    mineral hydraulic oil ISO VG 46 (HLP) at 40-55 C, 860-880 kg/m^3
    (shared/spec/machine-ranges.md, section 7)
