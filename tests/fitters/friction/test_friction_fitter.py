"""The friction fitter (imm_ident.fitters.friction): simulate -> measure -> fit -> recover.

Dry runs of the synthetic servo machine of tests/helpers/servo_machine.py (the models
inverted: friction (2), force balance (1), (5)), measured through a sensor layer with a
+0.3 bar cylinder-pressure offset. Tolerances are those of issue 7 (twice them at 250 Hz
with doubled noise).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from imm_ident.errors import BadInput, ProfileError
from tests.helpers.servo_machine import TRUTH, dry_run, measured, memory_log, rel


@pytest.mark.parametrize("rate,noise,factor", [(1000.0, 1.0, 1.0), (250.0, 2.0, 2.0)])
def test_friction_round_trip(dry_logs, rate, noise, factor):
    from imm_ident.fitters.friction import FrictionFitter

    logs = [measured(lg, seed=10 + i, rate=rate, noise=noise, p_offset=0.3e5, drop=("screw_velocity",) if i else ()) for i, lg in enumerate(dry_logs)]
    res = FrictionFitter().fit(logs, TRUTH)
    fr = TRUTH["friction"]
    got = {k: e.value for k, e in res.params.items()}
    assert res.ok
    assert rel(got["d_c"], fr["d_c"]["value"]) < 0.03 * factor, got
    assert rel(got["d_v"], fr["d_v"]["value"]) < 0.03 * factor, got
    assert rel(got["d_q"], fr["d_q"]["value"]) < 0.10 * factor, got
    assert rel(got["v_t0"], fr["v_t0"]["value"]) < 0.10 * factor, got
    for e in res.params.values():
        assert e.stderr is not None and e.stderr > 0
    assert abs(res.metrics["cylinder_pressure_offset"] - 0.3e5) < 2e3
    assert any(s.label.startswith("constant velocity") for s in res.segments)


def test_friction_narrow_speed_range_warns(dry_logs):
    from imm_ident.fitters.friction import FrictionFitter

    log, _ = dry_run(TRUTH, (-0.06, -0.07, -0.08, -0.09), x_start=0.2)
    res = FrictionFitter().fit([measured(log, seed=3)], TRUTH)
    text = " ".join(res.warnings)
    assert "narrow speed range" in text and "d_q and d_v are correlated" in text
    assert "v_t0 is not determined" in text and "v_t0" not in res.params


def test_friction_bad_input(dry_logs):
    from imm_ident.fitters.friction import FrictionFitter

    log = measured(dry_logs[0], seed=4, drop=("cylinder_pressure",))
    with pytest.raises(BadInput, match="cylinder_pressure"):
        FrictionFitter().fit([log], TRUTH)
    prof = copy.deepcopy(TRUTH)
    del prof["constants"]["moving_mass"]
    with pytest.raises(ProfileError, match="constants.moving_mass"):
        FrictionFitter().fit([measured(dry_logs[0], seed=4)], prof)
    other = measured(dry_logs[0], seed=4)
    other.metadata["experiment"] = "melt_cushion"
    with pytest.raises(BadInput, match="dry_run"):
        FrictionFitter().fit([other], TRUTH)


def test_friction_plot(dry_logs, tmp_path):
    from imm_ident.fitters.friction import FrictionFitter

    fitter = FrictionFitter()
    res = fitter.fit([measured(dry_logs[0], seed=5)], TRUTH)
    paths = fitter.plot(res, tmp_path)
    assert paths and all(p.exists() and p.stat().st_size > 10_000 for p in paths)


def test_friction_offset_as_free_parameter_without_rest(dry_logs):
    """Logs cut to the strokes (no zero-flow stretch): the starts from rest through the
    Coulomb ramp determine the pressure offset, which is fitted as a free parameter."""
    from imm_ident.fitters.friction import FrictionFitter

    cut = []
    for lg in dry_logs:
        t = lg["screw_position"].t
        v = lg["screw_velocity"].values
        t0 = t[np.argmax(v < -1e-5)] - 0.01
        t1 = t[np.flatnonzero(lg["screw_position"].values <= 0)[0]] + 0.3
        m = (t > t0) & (t < t1)
        cut.append(memory_log(t[m] - t0, {k: c.values[m] for k, c in lg.channels.items()}, dict(lg.metadata)))
    res = FrictionFitter().fit([measured(lg, seed=80 + i, p_offset=0.3e5) for i, lg in enumerate(cut)], TRUTH)
    assert "fitted as a free parameter" in " ".join(res.warnings)
    off, err = res.metrics["cylinder_pressure_offset"], res.metrics["cylinder_pressure_offset_stderr"]
    assert abs(off - 0.3e5) < max(3 * err, 2e3) and err < 5e3
    assert rel(res.params["d_c"].value, 1500.0) < 0.03


def test_friction_pools_the_offset_and_carries_its_error(dry_logs):
    """Each log's own zero reading scatters with the noise; the logs share one offset,
    whose error goes into the parameters' error bars (d_c above all)."""
    from imm_ident.fitters.friction import FrictionFitter

    logs = [measured(lg, seed=110 + i, rate=250.0, noise=2.0, p_offset=0.3e5) for i, lg in enumerate(dry_logs)]
    res = FrictionFitter().fit(logs, TRUTH)
    assert res.metrics["cylinder_pressure_offset_logs"] == 2
    e = res.metrics["cylinder_pressure_offset_stderr"]
    assert 0 < e < 0.05e5
    assert abs(res.metrics["cylinder_pressure_offset"] - 0.3e5) < 4 * e
    assert not any("disagree" in w for w in res.warnings)


def test_friction_account_of_a_narrow_speed_range(dry_logs):
    # 60-90 mm/s: d_v and d_q trade off and the Coulomb ramp (v_t0 = 8 mm/s) is not seen
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.identifiability import settle

    log, _ = dry_run(TRUTH, (-0.06, -0.07, -0.08, -0.09), x_start=0.2)
    res = settle(FrictionFitter().fit([measured(log, seed=3)], TRUTH), TRUTH)
    acc = res.identifiability
    assert acc["v_t0"].status == "undetermined" and "dry_run with strokes at 2, 5 and 10 mm/s" in acc["v_t0"].next_experiment
    assert all(acc[k].status in ("weak", "undetermined") for k in ("d_v", "d_q", "d_c"))
    assert any("collinearity index" in (acc[k].reason or "") for k in ("d_q", "d_c"))
    for k, a in acc.items():  # an undetermined one keeps the profile's value, without an error bar
        if a.status == "undetermined" and k in res.params:
            assert res.params[k].value == TRUTH["friction"][k]["value"] and res.params[k].stderr is None


def test_friction_account_of_the_full_staircase(dry_logs):
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.identifiability import settle

    logs = [measured(lg, seed=10 + i, p_offset=0.3e5) for i, lg in enumerate(dry_logs)]
    res = settle(FrictionFitter().fit(logs, TRUTH), TRUTH)
    for k in ("d_v", "d_q", "d_c", "v_t0"):
        a = res.identifiability[k]
        assert a.status == "determined", (k, a)
        lo, hi = a.interval
        assert lo < res.params[k].value < hi and a.next_experiment is None
