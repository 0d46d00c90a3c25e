"""The fill end of (25) (change point and the packing fit's chi-square profile) on
synthetic traces from the model equations (filling_traces)."""

from __future__ import annotations

import functools
import math

import numpy as np

from tests.helpers.filling_traces import CONSTANTS, X_FE, make_trace
from imm_ident.errors import FitFailed
from imm_ident.fitters.filling import FillStart, crossing_time, find_fill_end, locate_fill_end, set_fill_end

PROGRAMS = ({"packing": [(0.0, 6e7), (0.0, 1.7e8)]},
            {"p_fill": 5e7, "packing": [(0.0, 5e7), (0.0, 1.2e8), (0.15, 1.7e8)]})


@functools.lru_cache(maxsize=None)
def traces():
    return tuple(make_trace(seed=10 + k, **prog) for k, prog in enumerate(PROGRAMS))


def preps():
    return [tr.prep for tr in traces()]


def test_crossing_time_interpolates_between_samples():
    tr = traces()[0]
    t, i = crossing_time(tr.prep, X_FE)
    # the true crossing within the sample it falls in (the packing step bends x_s there)
    assert abs(t - tr.t_fe) < 1e-3
    assert tr.prep.sig.x_s[i - 1] > X_FE >= tr.prep.sig.x_s[i]
    assert math.isnan(crossing_time(tr.prep, 0.0)[0])  # never reached
    set_fill_end([tr.prep], X_FE)
    assert tr.prep.t_fe == t and tr.prep.i_fe == i


def test_change_point_brackets_the_fill_end_for_the_profile():
    """The change point of r_no,x(x) -> r_no,t(t) is the centre of the chi-square profile's
    search, which reaches from the lowest point every log passed to 1.2 mm above it: it
    must put the fill end inside that range (the step of the packing pressure at the fill
    end compresses the melt by half a mm, and the change point falls into it)."""
    pr = preps()
    x_reach = max(float(p.sig.x_s.min()) for p in pr)
    cp = find_fill_end(pr, x_reach + 5e-5, X_FE + 3e-3)
    assert x_reach + 5e-5 < X_FE <= max(cp.x, x_reach) + 1.2e-3, cp.x
    assert abs(cp.x - X_FE) < 1e-3
    assert cp.candidates.size == cp.costs.size > 10
    assert float(np.min(cp.costs)) == min(c for x, c in zip(cp.candidates, cp.costs) if abs(x - cp.x) < 1e-9)


def test_chi_square_profile_gives_the_fill_end_within_its_error():
    pr = preps()
    start = FillStart(x=0.0272, stderr=1e-5, spread=0.0)
    end = locate_fill_end(pr, CONSTANTS, start, mold_volume=None, pressure_limit=None, tol=0.01)
    assert end.profiled and "chi-square profile" in end.method
    assert end.stderr is not None and 0 < end.stderr < 3e-5
    assert abs(end.x - X_FE) < 3.0 * end.stderr + 2e-6, (end.x, end.stderr)


def test_fill_end_by_the_mold_volume_and_by_the_pressure_limit():
    pr = preps()
    start = FillStart(x=0.0272, stderr=2e-5, spread=0.0)
    volume = (0.0272 - X_FE) * CONSTANTS.A_ac
    end = locate_fill_end(pr, CONSTANTS, start, mold_volume=volume, pressure_limit=None, tol=0.01)
    assert math.isclose(end.x, X_FE, rel_tol=1e-12) and end.stderr == 2e-5 and not end.profiled
    try:
        locate_fill_end(pr, CONSTANTS, start, mold_volume=2 * volume + 1e-4, pressure_limit=None, tol=0.01)
    except FitFailed as e:
        assert "beyond the smallest screw position" in str(e)
    else:
        raise AssertionError("a mold volume beyond the stroke was accepted")
    # Remark 4: where the melt pressure first exceeds the limit (the packing step at the fill end)
    end = locate_fill_end(pr, CONSTANTS, start, mold_volume=None, pressure_limit=1.0e8, tol=0.01)
    assert end.method.startswith("pressure limit") and end.stderr is not None
    # where each trace's melt pressure crosses 1000 bar, and the mean and its standard error
    crossings = []
    for p in pr:
        i = int(np.flatnonzero(p.sig.p_ac > 1.0e8)[0])
        assert p.sig.x_s[i] < X_FE  # after the fill end: the packing step
        crossings.append(np.interp(1.0e8, p.sig.p_ac[i - 1 : i + 1], p.sig.x_s[i - 1 : i + 1]))
    assert math.isclose(end.x, float(np.mean(crossings)), rel_tol=0, abs_tol=1e-9)
    assert math.isclose(end.stderr, abs(crossings[0] - crossings[1]) / 2, rel_tol=1e-9)
