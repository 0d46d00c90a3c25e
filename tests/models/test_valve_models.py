"""Hand-checked values of the valve-machine models (thesis 6.1-6.20, 6.1.4)."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.models.actuator import (
    actuator_pressure_derivative,
    actuator_volume,
    driving_force,
    line_pressure_derivative,
    orifice_flow,
    ram_acceleration,
    ram_friction,
    saturate_line_pressure,
)
from imm_ident.models.flow_valve import delayed_command, flow_coefficient, valve_flow
from imm_ident.models.relief_valve import relief_calibration, relief_voltage, second_order_step

CX = [1.71, 2.5, 3.0, 4.0, 9.1]
CY = [0.0, 2.2e-9, 4.5e-9, 1.0e-8, 3.55e-8]


def test_flow_coefficient_dead_zone_curve_and_saturation():
    V = np.array([0.0, 1.0, 1.71, 2.105, 3.5, 9.1, 9.5, 10.0])
    K = flow_coefficient(V, CX, CY, 1.71, 9.1)
    # below and at the dead zone: no flow; 2.105 V is half way 1.71..2.5 -> 1.1e-9
    assert K[:3] == pytest.approx([0.0, 0.0, 0.0], abs=0)
    assert K[3] == pytest.approx(1.1e-9, rel=1e-12)
    assert K[4] == pytest.approx(7.25e-9, rel=1e-12)  # half way 3..4
    assert K[5:] == pytest.approx([3.55e-8] * 3, rel=1e-12)  # constant above saturation
    assert flow_coefficient(5.0, CX, CY, 1.71, 9.1) == pytest.approx(1.0e-8 + 2.55e-8 / 5.1, rel=1e-12)


def test_flow_coefficient_saturation_below_last_knot_holds():
    # a saturation voltage inside the curve clamps there
    assert flow_coefficient(8.0, CX, CY, 1.71, 4.0) == pytest.approx(1.0e-8)


def test_valve_flow_bernoulli_and_no_reverse_flow():
    # K_v = 1e-8, dp = 1.6e7 -> sqrt = 4000 -> 4e-5 m^3/s
    assert valve_flow(1e-8, 1.9e7, 3.0e6) == pytest.approx(4.0e-5, rel=1e-12)
    assert valve_flow(1e-8, 1.9e7, 2.0e7) == 0.0
    q = valve_flow(np.array([0.0, 2e-8]), 1e7, np.array([1e7 - 1e6, 1e7 - 4e6]))
    assert q == pytest.approx([0.0, 4e-5])


def test_delayed_command_shifts_by_tau():
    t = np.array([0.0, 1.0, 2.0])
    V = np.array([0.0, 10.0, 10.0])
    assert delayed_command([0.5, 1.03, 3.0], t, V, 0.03) == pytest.approx([4.7, 10.0, 10.0])


def test_line_pressure_derivative_and_saturation():
    # beta/V_l = 1e9/6e-4; net 1e-5 m^3/s -> 1.6667e7 Pa/s
    assert line_pressure_derivative(3e-5, 2e-5, 1e9, 6e-4) == pytest.approx(1e9 / 6e-4 * 1e-5)
    p = saturate_line_pressure(np.array([-1.0, 5e6, 2e7]), 1.75e7, 0.0)
    assert p == pytest.approx([0.0, 5e6, 1.75e7])
    assert saturate_line_pressure(5e4, 1e7, p_min=101325.0) == pytest.approx(101325.0)


def test_orifice_flow_signed_square_root():
    # C_v 2e-7, 1e6 Pa across -> 2e-4 m^3/s (12 l/min), reversed with the difference
    assert orifice_flow(2.1e6, 1.1e6, 2e-7) == pytest.approx(2e-4)
    assert orifice_flow(1.1e6, 2.1e6, 2e-7) == pytest.approx(-2e-4)
    assert orifice_flow(1e6, 1e6, 2e-7) == 0.0


def test_actuator_pressure_derivative_sign_convention():
    A, V0, beta, C1, p0 = 2e-3, 4e-4, 1e9, 1e-13, 1e5
    assert actuator_volume(0.15, A, V0) == pytest.approx(1e-4)
    # ram still at x = 0.1 (V_a = 2e-4), inflow 1e-5, no leak at p_a = p0: 5e7 Pa/s
    assert actuator_pressure_derivative(1e-5, 0.0, p0, 0.1, A, V0, beta, C1, p0) == pytest.approx(5e12 * 1e-5)
    # injecting at v = -5 mm/s takes exactly the 1e-5 inflow: pressure steady
    assert actuator_pressure_derivative(1e-5, -5e-3, p0, 0.1, A, V0, beta, C1, p0) == pytest.approx(0.0, abs=1e-6)
    # closed orifice, still ram: the leak alone, 1e-13 * 1e7 = 1e-6 m^3/s -> -5e6 Pa/s
    assert actuator_pressure_derivative(0.0, 0.0, 1e7 + p0, 0.1, A, V0, beta, C1, p0) == pytest.approx(-5e6)


def test_ram_force_balance():
    # 4e5 Pa gauge on 2e-3 m^2 = 800 N forward (negative x), balanced by 800 N friction
    assert driving_force(5.01325e5, 2e-3, 101325.0) == pytest.approx(-800.0)
    assert ram_acceleration(5.01325e5, 2e-3, -800.0, 80.0, 101325.0) == pytest.approx(0.0, abs=1e-9)
    # 1e6 Pa gauge, moving forward (friction +800 N along x): (-2000 - 800)/80 = -35 m/s^2
    assert ram_acceleration(1e6, 2e-3, 800.0, 80.0) == pytest.approx(-35.0)


def test_ram_friction_stick_band_and_sliding():
    F = ram_friction(np.array([-0.01, 0.01, 0.0, 0.001, 0.0]), np.array([0.0, 0.0, -500.0, 900.0, -1200.0]), 800.0, 0.002)
    # sliding: sgn(v) F_c; stuck: holds the drive up to F_c, then F_c against it
    assert F == pytest.approx([-800.0, 800.0, -500.0, 800.0, -800.0])


def test_relief_calibration_two_lines_and_inverse():
    kx, ky = [0.844, 4.5, 9.91], [1.07e6, 8.0e6, 1.75e7]
    p = relief_calibration(np.array([0.0, 0.844, 2.672, 4.5, 7.205, 9.91, 10.0]), kx, ky)
    assert p == pytest.approx([1.07e6, 1.07e6, 4.535e6, 8.0e6, 1.275e7, 1.75e7, 1.75e7])
    assert relief_voltage([4.535e6, 1.275e7], kx, ky) == pytest.approx([2.672, 7.205])


def test_second_order_step_values():
    wn, z = 60.0, 0.45
    t = np.array([0.0, 1.02, 1.02 + 1e-9, 50.0])
    p = second_order_step(t, 1.0, 2e6, 5e6, wn, z, 0.02)
    assert p[:2] == pytest.approx([2e6, 2e6])  # nothing before the step plus the delay
    assert p[3] == pytest.approx(5e6)
    # first peak at T = pi/wd with overshoot exp(-z pi / sqrt(1 - z^2))
    wd = wn * np.sqrt(1 - z * z)
    peak = second_order_step(1.02 + np.pi / wd, 1.0, 2e6, 5e6, wn, z, 0.02)
    assert peak == pytest.approx(5e6 + 3e6 * np.exp(-z * np.pi / np.sqrt(1 - z * z)), rel=1e-12)
    # critically and over-damped: monotone, start at p_from with zero slope
    for zz in (1.0, 2.0):
        q = second_order_step(np.linspace(0, 1, 200), 0.0, 0.0, 1.0, wn, zz, 0.0)
        assert q[0] == pytest.approx(0.0, abs=1e-12) and np.all(np.diff(q) >= -1e-15) and q[-1] > 0.98
