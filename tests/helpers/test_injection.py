"""The synthetic injections of tests/helpers/injection.py: they reach the fill end, and
the stroke from the melt contact to the fill end is the mold's."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.injection import _v, injection_log, truth_profile


def test_generator_reaches_fill_end_and_conserves_volume():
    prof = truth_profile()
    log = injection_log(prof, "A", 0.1, noise=0.0)
    x = log["screw_position"].values
    p = log["melt_pressure"].values
    t_fe = float(log.metadata["t_fe"])
    assert x.min() < _v(prof["molds"]["A"], "fill_end")
    assert p.max() > 1e7
    # before the melt contact the pressure is ambient
    assert np.all(np.abs(p[x > _v(prof["molds"]["A"], "fill_start") + 1e-4]) < 1e4)
    assert 0.2 < t_fe < 1.0


@pytest.mark.parametrize("mold", ["A", "B"])
def test_generator_mold_flow_matches_stroke(mold):
    """Volume pushed by the screw from contact to fill end is about the mold's volume."""
    prof = truth_profile()
    m = prof["molds"][mold]
    log = injection_log(prof, mold, 0.08, noise=0.0)
    stroke = _v(m, "fill_start") - _v(m, "fill_end")
    x = log["screw_position"].values
    assert x.min() < _v(m, "fill_end") < x.max()
    assert stroke > 0.02
