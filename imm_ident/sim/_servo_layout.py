"""The servo-pump kernel's vectors: parameters, controller, events, outputs.

`PARAMETERS` and `CONTROLLER` are the tables (`imm_ident.sim._layout`) the index constants
below are made from (`I_MS`, `C_KPV`, ...: plain ints, which numba compiles as
constants) and that `imm_ident.sim.servo.fast.pack_parameters` and
`imm_ident.sim.controller.ServoController.pack` fill the vectors from. A source is a
field of `ServoMachine` (`ServoController`) or a value derived from it by the packer
(the derivation in the last column).
"""

from __future__ import annotations

from imm_ident.sim._layout import Layout, Slot

PARAMETERS = Layout(
    Slot("I_AAC", "A_ac", "m^2", "screw area, pi D^2 / 4 of constants.screw_diameter"),
    Slot("I_ACI", "A_ci", "m^2", "constants.cylinder_area"),
    Slot("I_VCI0", "V_ci0", "m^3", "constants.cylinder_volume_at_zero"),
    Slot("I_VP", "V_p", "m^3", "constants.supply_line_volume"),
    Slot("I_VTH", "V_th", "m^3", "constants.pump_displacement"),
    Slot("I_MS", "m_s", "kg", "constants.moving_mass"),
    Slot("I_XSTOP", "x_stop", "m", "constants.end_stop_position"),
    Slot("I_XS0", "x_s0", "m", "constants.screw_dead_length"),
    Slot("I_L0", "l_0", "m", "constants.wetted_length"),
    Slot("I_ANO", "A_no", "m^2", "constants.nozzle_area"),
    Slot("I_ALPHA", "alpha_sv", "1", "constants.valve_contraction"),
    Slot("I_ASV", "A_sv", "m^2", "constants.valve_area"),
    Slot("I_P0", "p0", "Pa", "constants.ambient_pressure (absolute)"),
    Slot("I_DV", "d_v", "N s/m", "friction.d_v, eq. (2)"),
    Slot("I_DQ", "d_q", "N s^2/m^2", "friction.d_q, eq. (2)"),
    Slot("I_DC", "d_c", "N", "friction.d_c, eq. (2)"),
    Slot("I_VT0", "v_t0", "m/s", "friction.v_t0, eq. (2)"),
    Slot("I_ETA0", "eta_vol0", "1", "pump.eta_vol0, eq. (8)"),
    Slot("I_ETAN", "eta_voln", "1", "pump.eta_voln, eq. (8)"),
    Slot("I_PVOLN", "p_voln", "Pa", "pump.p_voln, eq. (8)"),
    Slot("I_JP", "J_p", "kg m^2", "pump.inertia, eq. (10)"),
    Slot("I_DCMOT", "d_c_mot", "N m", "pump.d_c_mot, eq. (10)"),
    Slot("I_DVMOT", "d_v_mot", "N m s", "pump.d_v_mot, eq. (10)"),
    Slot("I_TDT", "t_dt", "s", "pump.dead_time"),
    Slot("I_RHO0", "rho0", "kg/m^3", "oil.density at p0"),
    Slot("I_BC0", "beta_ci", "Pa, 1, 1/Pa", "oil.cylinder.beta0..beta2, eq. (6)", 3),
    Slot("I_BP0", "beta_p", "Pa, 1, 1/Pa", "oil.supply_line.beta0..beta2, eq. (6)", 3),
    Slot("I_PVU", "p_vap_u", "Pa", "oil.vapour_pressure_upper"),
    Slot("I_PVL", "p_vap_l", "Pa", "oil.vapour_pressure_lower"),
    Slot("I_RHOGL", "rho_gas_l", "kg/m^3", "gas density at p_vap_l, ideal gas"),
    Slot("I_KAPPA", "kappa", "1", "gas polytropic exponent"),
    Slot("I_RHOT", "rho_tank", "kg/m^3", "supply-line oil density at the tank pressure p0, eq. (7)"),
    Slot("I_MELT", "melt_code", "1", "melt model: 0 none (empty barrel), 1 polynomial eq. (20), 2 Tait (17)-(19)"),
    Slot("I_N", "n", "1", "polymers.X.flow_index, eqs. (3), (23)"),
    Slot("I_BA0", "beta_ac", "Pa, 1, 1/Pa", "polymers.X.bulk_modulus.beta0..beta2, eq. (20)", 3),
    Slot("I_RS", "r_s", "m/Pa", "polymers.X.screw_stiffness, eq. (21)"),
    Slot("I_DST", "d_s_tilde", "Pa s^n/m^n", "polymers.X.screw_friction, eq. (4)"),
    Slot("I_TAC", "T_ac", "K", "polymers.X.melt_temperature (Tait)"),
    Slot("I_TB1", "tait_b", "(Tait units)", "polymers.X.tait.b1..b9 (zeros without Tait)", 9),
    Slot("I_TC1", "tait_c1", "1", "polymers.X.tait.c1 (0 without Tait)"),
    Slot("I_MOLD", "mold_code", "1", "1 with a mold, 0 with the nozzle closed"),
    Slot("I_XSF0", "x_sf0_kernel", "m", "molds.X.fill_start or the cushion; 1e9 for none"),
    Slot("I_XSFE", "x_sfe_kernel", "m", "molds.X.fill_end; -1e9 for none"),
    Slot("I_PLIM", "pressure_limit", "Pa", "molds.X.pressure_limit + p0 (Remark 4); 0 for none"),
    Slot("I_RFZ", "r_fz", "(r_no units)", "molds.X.r_fz, eq. (24)"),
    Slot("I_TFZ1", "t_fz1", "s", "molds.X.t_fz1, eq. (24)"),
    Slot("I_TFZ2", "t_fz2", "s", "molds.X.t_fz2, eq. (24)"),
    Slot("I_DPREG", "dp_reg", "Pa", "regularisation of the valve's square root (simulate's dp_reg)"),
    Slot("I_VREG", "v_reg", "m/s", "regularisation of the screw friction's |v|^n (simulate's v_reg)"),
    Slot("I_PFLOOR", "p_floor", "Pa", "floor of the pressures inside the right-hand side"),
    Slot("I_RHOU_C", "rho_upper_ci", "kg/m^3", "cylinder oil density at p_vap_u, eq. (6)"),
    Slot("I_RHOU_P", "rho_upper_p", "kg/m^3", "supply-line oil density at p_vap_u, eq. (6)"),
    Slot("I_OC", "liquid_ci", "1/Pa, Pa, Pa, 1", "cylinder oil: (s, r1, A1, D0) of the closed-form liquid inverse", 4),
    Slot("I_OP", "liquid_p", "1/Pa, Pa, Pa, 1", "supply-line oil: the same", 4),
    Slot("I_INVN", "inv_n", "1", "1 / n, eq. (23)"),
    Slot("I_NEXP", "friction_exponent", "1", "(n - 1) / 2 of the regularised |v|^n, eqs. (3)-(4)"),
)
PARAMETERS.define(globals(), "N_PAR")

CONTROLLER = Layout(
    Slot("C_ON", "on", "1", "1: the controller drives the pump (0: replay of logged inputs)"),
    Slot("C_KPV", "kp_speed", "rev/m", "speed PI, proportional [rev/s per m/s]"),
    Slot("C_KIV", "ki_speed", "rev/(s m)", "speed PI, integral [rev/s per m]"),
    Slot("C_KPP", "kp_pressure", "rev/s/Pa", "pressure PI, proportional"),
    Slot("C_KIP", "ki_pressure", "rev/s^2/Pa", "pressure PI, integral [rev/s per Pa s]"),
    Slot("C_NMAX", "speed_max", "rev/s", "pump speed limit"),
    Slot("C_NMIN", "speed_min", "rev/s", "pump speed limit (<= 0)"),
    Slot("C_TAUMAX", "torque_max", "N m", "drive torque limit, eq. (10)"),
    Slot("C_SWKIND", "switch_kind", "1", "switch-over kind: SW_* below"),
    Slot("C_SWVAL", "switch_value", "m or Pa", "switch-over position [m], or pressure [Pa gauge]"),
    Slot("C_PLIMF", "pressure_limit", "Pa", "pressure limiter during filling (gauge)"),
    Slot("C_AMAX", "accel_max", "m/s^2", "rate limit of the speed reference"),
    Slot("C_KPLIM", "kp_limit", "rev/s/Pa", "gain of the pressure limiter"),
)
CONTROLLER.define(globals(), "N_CTRL")
SW_POSITION, SW_PRESSURE, SW_END_STOP, SW_MELT_PRESSURE, SW_NONE = 0, 1, 2, 3, 4

# ---- event codes ---------------------------------------------------------------------
EV_END_STOP, EV_RELEASE, EV_MELT_CONTACT, EV_FILL_END, EV_SWITCH, EV_SEPARATION = range(6)
N_EV = 6

# ---- output columns ------------------------------------------------------------------
O_X, O_V, O_PCI, O_PP, O_PAC, O_NP, O_DNP, O_ND, O_XSV, O_STOP, O_FILLED, O_CTRLMODE, O_MCI, O_MP = range(14)
N_OUT = 14
