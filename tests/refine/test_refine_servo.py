"""Refinement on the bundled servo machine's logs (slow: replays of whole injections).

The start is the machine's true profile with the r_no,x of mold A made wrong where the
equation-error fit of (23) is weakest (issue 15: 19 % off over the first 1.3 mm of the
filling stroke) and elsewhere by a few per cent; refined over mold A's injections, every
knot comes back within 10 % of the true curve over the whole stroke, fill start included.
"""

from __future__ import annotations

import numpy as np
import pytest

pytestmark = pytest.mark.slow


def test_refine_brings_r_no_x_back_over_the_whole_filling_stroke(servo_truth, servo_data):
    from imm_ident.logs import read_log
    from imm_ident.models.curves import evaluate_curve
    from imm_ident.refine import refine_logs, refined_profile

    true_curve = dict(servo_truth["molds"]["A"]["r_no_x"])
    x = np.asarray(true_curve["x"], float)
    fill_start = servo_truth["molds"]["A"]["fill_start"]["value"]
    rng = np.random.default_rng(15)
    factor = 1.0 + rng.choice([-1.0, 1.0], x.size) * 0.04
    factor[x > fill_start - 1.3e-3] = 1.19  # the start-up of the filling
    start = dict(servo_truth, molds=dict(servo_truth["molds"]))
    start["molds"]["A"] = dict(servo_truth["molds"]["A"])
    start["molds"]["A"]["r_no_x"] = dict(true_curve, y=list(np.asarray(true_curve["y"]) * factor),
                                         y_stderr=list(0.02 * np.asarray(true_curve["y"])), source="fit/filling")
    paths = [servo_data / f"injection_A_{s}.mcap" for s in ("slow", "fast", "pack_slow")]
    result = refine_logs(start, [read_log(p) for p in paths], paths, params=["molds.A.r_no_x"])
    assert result.ok, result.failure
    new = refined_profile(start, result)
    got = np.asarray(new["molds"]["A"]["r_no_x"]["y"], float)
    err = np.abs(got / np.asarray(evaluate_curve(true_curve, x)) - 1.0)
    assert err.max() < 0.10, dict(zip(x.round(4), err.round(3)))
    assert err[x > fill_start - 1.3e-3].max() < 0.10
    assert result.cost_after < result.cost_before
    assert new["molds"]["A"]["r_no_x"]["source"] == "fit/refine"
    assert new["friction"] == servo_truth["friction"]  # what --params leaves out stays
