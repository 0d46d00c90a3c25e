"""The relief valve's delay on machines other than the bundled one (issue 18).

A relief valve of 60 Hz (damping 0.2, 3 ms delay, a small line fed at 10 V so that the
rise is free), simulated by the valve simulator and recorded by the bundled datasets'
sensor layer at 250 Hz and 1 kHz: the delay comes out within one sample period of the
truth, and its 2-sigma band holds the truth. Before, at 250 Hz it came out 1.5-1.8 ms
off with a band of 0.2 ms (7-8 sigma): every step timed at the middle of its command's
stamps, off by up to half a period each, smears the mean response into a slower rise
that starts earlier. Also the command's own stamps: their interval holds the switch.
"""

from __future__ import annotations

import copy
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from imm_ident.sim.presets import VALVE_SENSORS
from imm_ident.fitters import segments as seg
from imm_ident.fitters.relief_valve import ReliefValveFitter, command_interval, load_relief_log
from imm_ident.profile import read_profile
from imm_ident.sim import valve
from imm_ident.sim.sensors import measure

ROOT = Path(__file__).resolve().parents[2]
DELAY = 0.003  # [s], a whole number of the simulator's 0.1 ms steps (it rounds a delay up to one)


def machine() -> dict:
    p = read_profile(ROOT / "examples" / "demo-valve-01.yaml")
    rv = p["relief_valve"]
    rv["natural_frequency"]["value"] = 2 * math.pi * 60.0
    rv["damping_ratio"]["value"] = 0.2
    rv["delay"]["value"] = DELAY
    p["constants"]["line_volume"]["value"] = 1.0e-4
    return p


_LOGS: dict = {}


def steps_log(rate: float, seed: int, jitter: float | None = None):
    key = (rate, seed, jitter)
    if key not in _LOGS:
        p = machine()
        resp = valve.run_experiment(p, "relief_valve_steps", options={"flow_voltage": 10.0, "sample_rate": rate})
        clean = valve.response_to_log(resp, {"experiment": "relief_valve_steps", "machine": "other-valve"})
        layer = replace(VALVE_SENSORS, rate=rate, jitter=0.02 / rate if jitter is None else jitter)
        _LOGS[key] = measure(clean, layer, seed=seed)
    return _LOGS[key]


@pytest.mark.parametrize("rate", [250.0, 1000.0])
@pytest.mark.parametrize("seed", [1, 2])
def test_delay_within_a_sample_period_and_inside_its_band(rate, seed):
    res = ReliefValveFitter().fit([steps_log(rate, seed)], machine())
    d = res.params["delay"]
    assert d.stderr is not None
    assert abs(d.value - DELAY) <= 1.0 / rate
    assert abs(d.value - DELAY) <= 2 * d.stderr, (d.value, d.stderr)
    # the transient itself, no longer traded against the delay
    assert abs(res.params["natural_frequency"].value / (2 * math.pi * 60.0) - 1) < 0.03
    assert abs(res.params["damping_ratio"].value / 0.2 - 1) < 0.1


def test_steps_in_step_with_the_log_clock_leave_the_delay_a_sample_period_wide():
    """Without clock jitter every command switches exactly on a stamp: each step's switch
    time is known only to its stamp interval, all at the same phase, so the delay is known
    to about one period, and its band says so."""
    rate = 250.0
    res = ReliefValveFitter().fit([steps_log(rate, 1, jitter=0.0)], machine())
    d = res.params["delay"]
    assert abs(d.value - DELAY) <= 1.0 / rate
    assert abs(d.value - DELAY) <= 2 * d.stderr
    assert d.stderr >= 0.3 / rate


def test_the_commands_stamp_interval_holds_its_switch():
    rate = 1000.0
    log = steps_log(rate, 3)
    rl = load_relief_log(log, min_plateau=0.3, rest_level=0.5, p_limit=5e5)
    assert len(rl.steps) >= 20
    for st in rl.steps:
        lo, hi = command_interval(rl, st)
        true = round(st.t_step)  # the experiment steps every whole second
        assert lo < true <= hi + 1e-9 and hi - lo <= 1.0 / rate * 1.5
    # an export that interpolated the command onto its own grid: the interval widens to hold it
    t = rl.cmd_t
    shifted = t + 0.37 / rate
    rl.cmd_v = np.interp(shifted, t, rl.cmd_v)
    rl.cmd_t = shifted
    for st in seg.find_steps(rl.cmd_t, rl.cmd_v, min_duration=0.3)[:5]:
        lo, hi = command_interval(rl, st)
        true = round(st.t_step)
        assert lo < true <= hi + 1e-9
