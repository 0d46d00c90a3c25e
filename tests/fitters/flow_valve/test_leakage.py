"""The leakage estimate of the flow valve (imm_ident/fitters/flow_valve/leakage.py) on synthetic stalls.

A sweep whose shut-valve plateaus trap a pressure with the ram standing: line and
actuator lose oil only by the leak, (V_l + V_a)/beta dP_a/dt = -C_1 P_a (6.14 of the
thesis), so the pressure decays exponentially at C_1 beta / (V_l + V_a). Seeded sensor
noise on pressure and position; the known C_1 is recovered within its standard error.
"""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.fitters import segments as seg
from imm_ident.fitters.flow_valve.leakage import leakage_from_stalls
from imm_ident.fitters.flow_valve.sweep import LineConstants, SweepData
from imm_ident.models.actuator import actuator_volume

A_A, V_A0, V_L, BETA = 2e-3, 1.2e-3, 0.6e-3, 1.5e9  # [m^2], [m^3], [m^3], [Pa]
CONSTANTS = LineConstants(p_sup=160e5, V_l=V_L, A_a=A_A, V_a0=V_A0, beta=BETA)


def stalled_sweep(seed: int, C_1: float, *, p_trapped: float = 60e5, creep: float = 0.0, shut=((1.0, 2.5), (3.5, 5.0))) -> SweepData:
    """4 V plateaus moving the ram at 10 mm/s, between shut plateaus (0 V) where the ram
    stands (or creeps at `creep` m/s) and a trapped pressure decays by the leak."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 5.0, 1e-3)
    V = np.full(t.size, 4.0)
    x = 0.15 - 0.01 * t
    p = np.full(t.size, 20e5)
    for a, b in shut:
        m = (t >= a) & (t < b)
        V[m] = 0.0
        x0 = x[np.argmax(m) - 1]
        x[m] = x0 - creep * (t[m] - a)
        rate = C_1 * BETA / (V_L + actuator_volume(x0, A_A, V_A0))  # 6.14 with no flow in and no motion
        p[m] = p_trapped * np.exp(-rate * (t[m] - a))
    x = x + rng.normal(0.0, 2e-6, t.size)
    p = p + rng.normal(0.0, 0.3e5, t.size)
    return SweepData("stalls", t, V, x, p, p, seg.local_slope(t, x, 0.02), seg.find_plateaus(t, V, min_duration=0.3),
                     seg.find_steps(t, V, min_duration=0.3))


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("C_1", [2e-13, 5e-13])
def test_known_leakage_is_recovered_from_the_stalls(seed, C_1):
    leak = leakage_from_stalls([stalled_sweep(seed, C_1)], CONSTANTS, rest_level=0.5)
    assert leak.count == 2
    assert abs(leak.value - C_1) < 3 * leak.stderr
    assert leak.stderr < 0.05 * C_1 and leak.known


def test_stalls_of_several_sweeps_are_pooled():
    one = leakage_from_stalls([stalled_sweep(3, 2e-13)], CONSTANTS, rest_level=0.5)
    both = leakage_from_stalls([stalled_sweep(3, 2e-13), stalled_sweep(4, 2e-13)], CONSTANTS, rest_level=0.5)
    assert both.count == 4
    assert both.stderr < one.stderr
    assert abs(both.value - 2e-13) < 3 * both.stderr


def test_no_leak_is_not_a_known_leakage():
    leak = leakage_from_stalls([stalled_sweep(5, 0.0)], CONSTANTS, rest_level=0.5)
    assert leak.count == 2
    assert abs(leak.value) < 3 * leak.stderr
    assert not leak.known


def test_stalls_without_a_trapped_pressure_or_with_a_moving_ram_give_none():
    for sw in (stalled_sweep(6, 2e-13, p_trapped=0.0), stalled_sweep(6, 2e-13, creep=0.02)):
        leak = leakage_from_stalls([sw], CONSTANTS, rest_level=0.5)
        assert (leak.value, leak.stderr, leak.count) == (None, None, 0)
        assert not leak.known


def test_stalls_shorter_than_the_minimum_are_left_out():
    sw = stalled_sweep(7, 2e-13, shut=((1.0, 2.5), (3.5, 3.65)))  # the second lasts 0.15 s
    assert leakage_from_stalls([sw], CONSTANTS, rest_level=0.5).count == 1
