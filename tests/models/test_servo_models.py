"""Servo-pump machine models, eqs. (1)-(25) of the paper: hand-checked values."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.interpolate import PchipInterpolator

from imm_ident.models import antechamber, curves, cylinder, mechanics, mold, oil, pump

P0 = 101325.0
OIL = dict(rho0=870.0, beta0=1.2e9, beta1=6.0, beta2=-2.0e-8, p0=P0)
CAV = dict(p_vap_u=2.0e4, p_vap_l=2.0e3, rho_gas_l=0.0223)
TAIT = dict(b1=1.29e-3, b2=9.3e-7, b3=7.9e7, b4=4.7e-3, b5=410.0, b6=1.5e-7, b7=1.0e-4, b8=0.05, b9=1.0e-8, c1=0.0894)


# --- mechanics, eqs. (1), (5) ---------------------------------------------------------
def test_total_force_hand_value():
    # 10 bar gauge melt on 1e-3 m^2 = 1000 N back; 20 bar gauge on 2*5e-3 m^2 = 20000 N forward
    F = mechanics.total_force(P0 + 1.0e6, P0 + 2.0e6, -300.0, 1.0e-3, 5.0e-3, P0)
    assert F == pytest.approx(1000.0 - 20000.0 + 300.0, rel=1e-12)


def test_screw_acceleration_end_stop():
    a = mechanics.screw_acceleration([-1200.0, -1200.0, 600.0, 0.0], 120.0, [False, True, True, True])
    np.testing.assert_allclose(a, [-10.0, 0.0, 5.0, 0.0], rtol=1e-12)


# --- oil, eq. (6) and the cavitation model --------------------------------------------
def test_bulk_modulus_polynomial():
    assert oil.bulk_modulus(1.0e7, 1.2e9, 6.0, -2.0e-8) == pytest.approx(1.2e9 + 6.0e7 - 2.0e6, rel=1e-14)


@pytest.mark.parametrize("b", [(1.2e9, 6.0, -2e-8), (6e8, 4.0, 0.0), (1e9, 0.0, 0.0), (1e9, 10.0, 2.5e-8), (1e9, 10.0, 1e-30)])
@pytest.mark.parametrize("p", [2.0e4, 1.0e5, 5.0e6, 3.0e7])
def test_density_is_eq6_integrated(b, p):
    ref = quad(lambda q: 1.0 / oil.bulk_modulus(q, *b), P0, p, epsabs=0.0, epsrel=1e-13)[0]
    rho = oil.density(p, 870.0, *b, P0)
    assert rho == pytest.approx(870.0 * math.exp(ref), rel=1e-12)


def test_density_constant_modulus_hand_value():
    # beta = 1e9 constant: rho = rho0 exp((p - p0)/beta); 100 bar -> 0.99 % denser
    assert oil.density(P0 + 1.0e7, 870.0, 1.0e9, 0.0, 0.0, P0) == pytest.approx(870.0 * math.exp(0.01), rel=1e-14)


def test_oil_properties_regions_and_continuity():
    p = np.array([0.0, 1.0e3, 2.0e3, 2.0e4, 1.0e5, 2.0e7])
    rho, beta = oil.oil_properties(p, **OIL, **CAV)
    # gas: isothermal ideal gas through (p_vap_l, rho_gas_l)
    np.testing.assert_allclose(rho[:3], [0.0, 0.0223 / 2, 0.0223], rtol=1e-12)
    np.testing.assert_allclose(beta[:3], [0.0, 1.0e3, 2.0e3], rtol=1e-12)
    # liquid: eq. (6) and the polynomial
    np.testing.assert_allclose(rho[3:], oil.density(p[3:], **OIL), rtol=1e-14)
    np.testing.assert_allclose(beta[3:], oil.bulk_modulus(p[3:], 1.2e9, 6.0, -2.0e-8), rtol=1e-14)
    # continuous at both vapour pressures
    for pb in (2.0e3, 2.0e4):
        lo, hi = oil.oil_properties(np.array([pb * (1 - 1e-9), pb * (1 + 1e-9)]), **OIL, **CAV)
        assert lo[0] == pytest.approx(lo[1], rel=1e-6)
        assert hi[0] == pytest.approx(hi[1], rel=1e-3)


def test_oil_properties_obey_eq6_in_the_mixture():
    p = np.linspace(2.5e3, 1.95e4, 50)
    h = 1e-3
    rho, beta = oil.oil_properties(p, **OIL, **CAV)
    rp, _ = oil.oil_properties(p + h, **OIL, **CAV)
    rm, _ = oil.oil_properties(p - h, **OIL, **CAV)
    np.testing.assert_allclose((rp - rm) / (2 * h), rho / beta, rtol=1e-5)
    assert np.all(np.diff(rho) > 0) and np.all(beta > 0)


# --- pump, eqs. (7)-(11) --------------------------------------------------------------
def test_volumetric_efficiency_eq8():
    assert pump.volumetric_efficiency(P0, P0, 0.98, 0.93, 2.01325e7) == pytest.approx(0.98)
    assert pump.volumetric_efficiency(2.01325e7, P0, 0.98, 0.93, 2.01325e7) == pytest.approx(0.93, rel=1e-12)
    half = P0 + 0.5 * (2.01325e7 - P0)
    assert pump.volumetric_efficiency(half, P0, 0.98, 0.93, 2.01325e7) == pytest.approx(0.98 - 0.05 / 4, rel=1e-12)


def test_pump_mass_flow_sign_and_upstream():
    assert pump.pump_mass_flow(50.0, 870.0, 4.0e-5, 0.95) == pytest.approx(870 * 4e-5 * 50 * 0.95, rel=1e-14)
    assert pump.pump_mass_flow(-10.0, 860.0, 4.0e-5, 1.0) < 0
    np.testing.assert_array_equal(pump.pump_upstream_pressure([5.0, -5.0], 3.0e6, P0), [P0, 3.0e6])


def test_torques_eqs_9_to_11():
    # 100 bar rise, 40 cm^3/rev, eta_hm 0.9: 40e-6/(2 pi) * 1e7 / 0.9 = 70.735 N m
    tau = pump.hydromechanic_torque(P0 + 1.0e7, P0, 4.0e-5, 0.9)
    assert tau == pytest.approx(4e-5 / (2 * math.pi) * 1e7 / 0.9, rel=1e-14)
    assert tau == pytest.approx(70.7355, rel=1e-5)
    np.testing.assert_allclose(pump.friction_torque([10.0, -10.0, 0.0], 1.5, 0.03), [1.8, -1.8, 0.0], rtol=1e-14)
    a = pump.speed_derivative(100.0, 70.0, 1.8, 0.02)
    assert a == pytest.approx(28.2 / (2 * math.pi * 0.02), rel=1e-14)
    # eq. (10) rearranged is the inverse of speed_derivative
    tau_el = pump.drive_torque(a, 10.0, P0 + 1.0e7, P0, 4.0e-5, 0.9, 0.02, 1.5, 0.03)
    assert tau_el == pytest.approx(2 * math.pi * 0.02 * a + tau + 1.8, rel=1e-14)


# --- cylinder and valve, eqs. (12)-(14) -----------------------------------------------
def test_valve_flow_hand_value_and_direction():
    # 5 bar over 8e-5 m^2, alpha 0.65, rho 870: 0.65*sqrt(2*870)*8e-5*sqrt(5e5) = 1.5339 kg/s
    rho_fn = lambda p: np.full_like(np.asarray(p, dtype=float), 870.0)
    m = cylinder.valve_mass_flow(P0 + 5.0e5, P0, P0, 1.0, 0.65, 8.0e-5, rho_fn)
    assert m == pytest.approx(0.65 * math.sqrt(2 * 870) * 8e-5 * math.sqrt(5e5), rel=1e-14)
    assert m == pytest.approx(1.53386, rel=1e-4)
    assert cylinder.valve_mass_flow(P0, P0 + 5.0e5, P0, 1.0, 0.65, 8.0e-5, rho_fn) == pytest.approx(-m)
    assert cylinder.valve_mass_flow(P0 + 5.0e5, P0, P0, 0.0, 0.65, 8.0e-5, rho_fn) == 0.0


def test_valve_flow_uses_upstream_density():
    rho_fn = lambda p: np.where(np.asarray(p) > 1e6, 900.0, 800.0)
    fwd = cylinder.valve_mass_flow(2.0e6, 1.0e5, P0, 1.0, 0.65, 8e-5, rho_fn)
    back = cylinder.valve_mass_flow(1.0e5, 2.0e6, P0, 1.0, 0.65, 8e-5, rho_fn)
    assert fwd == pytest.approx(-back, rel=1e-14)  # upstream is the 2 MPa side both times
    assert fwd == pytest.approx(0.65 * math.sqrt(1800) * 8e-5 * math.sqrt(1.9e6), rel=1e-14)


def test_signed_sqrt_regularisation():
    assert cylinder.signed_sqrt(0.0, 1e3) == 0.0
    assert cylinder.signed_sqrt(-4.0e4, 0.0) == pytest.approx(-200.0)
    # within 0.3 % of the exact root from 10 dp_reg on: (1 + 1/100)^(-1/4) = 0.99752
    assert cylinder.signed_sqrt(1.0e4, 1.0e3) == pytest.approx(100.0 * 1.01 ** -0.25, rel=1e-14)
    assert cylinder.signed_sqrt(1.0e4, 1.0e3) == pytest.approx(100.0, rel=3e-3)


def test_chamber_and_supply_pressure_rates():
    # closed chamber, piston moving back at 0.1 m/s: compression 2 A v / V with V = 2 (V0 - A x)
    d = cylinder.chamber_pressure_derivative(0.0, 870.0, 1.2e9, 0.1, -0.1, 1.4e-3, 6.0e-3)
    assert d == pytest.approx(1.2e9 / (2 * (1.4e-3 - 6e-4)) * (2 * 6e-3 * -0.1), rel=1e-14)
    d = cylinder.supply_pressure_derivative(1.0, 0.5, 870.0, 6.0e8, 1.5e-3)
    assert d == pytest.approx(6e8 / (1.5e-3 * 870) * 0.5, rel=1e-14)


# --- antechamber, eqs. (15)-(22) ------------------------------------------------------
def test_antechamber_volume_eq15():
    V = antechamber.antechamber_volume(0.05, 1.0e8, 1.2566e-3, 0.008, 5.0e-12)
    assert V == pytest.approx(1.2566e-3 * (0.058 + 5e-4), rel=1e-14)


def test_tait_hand_values():
    # at 503.15 K, p = 1e5: v0 = 1.29e-3 + 9.3e-7 * 93.15, B = 7.9e7 exp(-4.7e-3*93.15), v_T = 0 (T > T_t)
    v0 = 1.29e-3 + 9.3e-7 * 93.15
    B = 7.9e7 * math.exp(-4.7e-3 * 93.15)
    v = antechamber.tait_specific_volume(1.0e5, 503.15, **TAIT)
    assert v == pytest.approx(v0 * (1 - 0.0894 * math.log(1 + 1e5 / B)), rel=1e-13)
    beta = antechamber.tait_bulk_modulus(1.0e5, 503.15, **TAIT)
    h = 10.0
    dv = (antechamber.tait_specific_volume(1e5 + h, 503.15, **TAIT) - antechamber.tait_specific_volume(1e5 - h, 503.15, **TAIT)) / (2 * h)
    assert beta == pytest.approx(-v / dv, rel=1e-6)


def test_tait_transition_domain():
    # a cold melt (T below T_t): v_T = b7 exp(b8 (T - b5) - b9 p) is added
    T = 400.0
    v = antechamber.tait_specific_volume(1.0e7, T, **TAIT)
    v0 = 1.29e-3 + 9.3e-7 * (T - 410)
    B = 7.9e7 * math.exp(-4.7e-3 * (T - 410))
    vT = 1.0e-4 * math.exp(0.05 * (T - 410) - 1e-8 * 1e7)
    assert v == pytest.approx(v0 * (1 - 0.0894 * math.log(1 + 1e7 / B)) + vT, rel=1e-13)


def test_melt_pressure_derivative_eq21_22():
    args = dict(beta_ac=1.5e9, x_s0=0.008, r_s=5e-12, A_ac=1.2566e-3)
    d = antechamber.melt_pressure_derivative(1.0e7, 0.04, -0.01, 0.0, **args)
    assert d == pytest.approx(1.5e9 / (0.048 + 5e-12 * (1e7 + 1.5e9)) * 0.01, rel=1e-14)
    d2 = antechamber.melt_pressure_derivative(1.0e7, 0.04, -0.01, 1.2566e-6, **args)
    assert d2 == pytest.approx(d * 0.9, rel=1e-12)  # q/A = 0.001 m/s of the 0.01 m/s
    np.testing.assert_array_equal(
        antechamber.melt_pressure_derivative(P0, [0.06, 0.05], -0.01, 0.0, x_sf0=0.055, **args) > 0, [False, True]
    )


def test_eq21_is_eq16_with_polynomial_melt():
    # the mass balance d(rho V)/dt = -rho q, checked by finite differences along a path
    A, xs0, rs = 1.2566e-3, 0.008, 5e-12
    b = (1.0e9, 10.0, -5e-9)
    beta = lambda p: antechamber.polymer_bulk_modulus(p, *b)
    rho = lambda p: oil.density(p, 1.0, *b, P0)  # eq. (6) with the melt modulus
    x, v, p, q = 0.04, -0.02, 5.0e7, 2.0e-6
    dp = antechamber.melt_pressure_derivative(p, x, v, q, beta(p), xs0, rs, A)
    h = 1e-6
    m = lambda t: rho(p + dp * t) * antechamber.antechamber_volume(x + v * t, p + dp * t, A, xs0, rs)
    dm = (m(h) - m(-h)) / (2 * h)
    assert dm == pytest.approx(-rho(p) * q, rel=1e-5)


# --- mold, eqs. (23)-(25) -------------------------------------------------------------
def test_mold_flow_and_inverse():
    q = mold.mold_flow(P0 + 4.0e7, P0, 2.0e7, 0.5, 1.0e-5)
    assert q == pytest.approx(1.0e-5 * 4.0, rel=1e-14)  # (40/20)^(1/0.5)
    r = mold.filling_resistance_from_flow(q, P0 + 4.0e7, P0, 0.5, 1.0e-5)
    assert r == pytest.approx(2.0e7, rel=1e-12)
    assert np.isnan(mold.filling_resistance_from_flow(0.0, P0 + 1e7, P0, 0.5, 1e-5))


def test_r_no_packing_eq24():
    r = mold.r_no_packing(1.1, 1.0, 1.2e8, 1.0e8, 0.05, 0.10)
    assert r == pytest.approx((1.2e8 + 1e8 * (1 - math.exp(-2))) * math.e, rel=1e-14)
    assert mold.r_no_packing(1.0, 1.0, 1.2e8, 1.0e8, 0.05, 0.10) == pytest.approx(1.2e8)
    assert np.isfinite(mold.r_no_packing(1000.0, 1.0, 1.2e8, 1.0e8, 0.05, 0.10))


def test_fill_end_and_switch_eq25():
    assert mold.fill_end_position(0.055, 4.0e-5, 1.2566e-3) == pytest.approx(0.055 - 0.031832, rel=1e-4)
    rx = lambda x: 1e7 + 1e9 * (0.05 - np.asarray(x))
    r = mold.filling_resistance([0.04, 0.03, 0.03], [0.5, 1.0, 1.1], 1.0, 0.03, rx, 1e8, 0.05, 0.1)
    np.testing.assert_allclose(r, [rx(0.04), rx(0.03), mold.r_no_packing(1.1, 1.0, rx(0.03), 1e8, 0.05, 0.1)], rtol=1e-14)


# --- curves ---------------------------------------------------------------------------
def test_curves_pchip_matches_scipy_and_holds_ends():
    c = {"x": [0.0, 2.0e6, 5.0e6, 1.0e7, 1.5e7, 2.0e7], "y": [0.70, 0.80, 0.86, 0.90, 0.91, 0.915], "interpolation": "pchip"}
    x = np.linspace(0, 2e7, 777)
    np.testing.assert_allclose(curves.evaluate_curve(c, x), PchipInterpolator(c["x"], c["y"])(x), rtol=1e-13)
    np.testing.assert_allclose(curves.evaluate_curve(c, [-1.0, 3e7]), [0.70, 0.915])
    # non-monotone data: the pchip of scipy too
    c2 = {"x": [0, 1, 2, 3, 4], "y": [0, 3, 1, 1, 5], "interpolation": "pchip"}
    x = np.linspace(0, 4, 99)
    np.testing.assert_allclose(curves.evaluate_curve(c2, x), PchipInterpolator(c2["x"], c2["y"])(x), rtol=1e-12, atol=1e-14)


def test_curves_linear_and_errors():
    assert curves.evaluate_curve(([0.0, 1.0], [10.0, 20.0]), 0.25) == pytest.approx(12.5)
    assert curves.evaluate_curve({"x": [0, 1], "y": [1, 3]}, 5.0) == 3.0
    with pytest.raises(ValueError, match="interpolation"):
        curves.evaluate_curve({"x": [0, 1], "y": [1, 3], "interpolation": "spline"}, 0.5)
    with pytest.raises(ValueError, match="increasing"):
        curves.evaluate_curve({"x": [0, 0], "y": [1, 3]}, 0.5)


@pytest.mark.parametrize("b", [(1.2e9, 6.0, -2e-8), (6e8, 4.0, 0.0), (1e9, 0.0, 0.0), (1e9, 10.0, 2.5e-8)])
def test_pressure_from_density_inverts_all_three_regions(b):
    p = np.array([0.0, 1.0, 500.0, 2.0e3, 2.001e3, 5.0e3, 1.0e4, 1.9999e4, 2.0e4, 1.0e5, 1.0e6, 2.0e7, 5.0e7])
    rho, _ = oil.oil_properties(p, 870.0, *b, P0, **CAV)
    back = oil.pressure_from_density(rho, 870.0, *b, P0, **CAV)
    np.testing.assert_allclose(back, p, rtol=1e-10, atol=1e-9)
