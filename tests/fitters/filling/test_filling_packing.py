"""The packing fit of (24)-(25) on synthetic traces from the model equations (filling_traces)."""

from __future__ import annotations

import functools
import math

import numpy as np
import pytest
from scipy.integrate import quad

from tests.helpers.filling_traces import CONSTANTS, CURVE, PACKING, X_FE, make_trace
from imm_ident.fitters.filling import PackingWindow, at_edge, fit_packing, set_fill_end
from imm_ident.fitters.filling.packing import resolved_from
from imm_ident.models.mold import mold_flow

# two packing tests at high pressure (they separate r_fz from the time constants) and an
# ordinary stepped packing, as the bundled recipe fits them
PROGRAMS = ({"packing": [(0.0, 6e7), (0.0, 1.7e8)]},
            {"p_fill": 5e7, "packing": [(0.0, 5e7), (0.0, 1.2e8), (0.15, 1.7e8)]},
            {})


@functools.lru_cache(maxsize=None)
def traces(noisy: bool):
    kw = {} if noisy else {"sigma_p": 0.0, "quantum": 0.0, "sd_ln_r": 0.0}
    return tuple(make_trace(seed=k + 1, **prog, **kw) for k, prog in enumerate(PROGRAMS))


def fitted(noisy: bool):
    preps = [tr.prep for tr in traces(noisy)]
    set_fill_end(preps, X_FE)
    return fit_packing(preps, CURVE, CONSTANTS, X_FE, compliance_terms=2, judge_fit=True)


def test_noise_free_trace_gives_the_true_packing_parameters():
    pk = fitted(False)
    assert pk.ok and pk.n_logs == 3 and not pk.at_edge
    for k, true in PACKING.items():
        assert pk.params[k].value == pytest.approx(true, rel=0.03), k
    assert abs(pk.d_ln_r_fe) < 0.01 and abs(pk.k_comp) < 1e-3  # the curve's end and beta are the true ones
    assert pk.rmse < 1e-7
    # the fitted windows start at the fill end and last until the pressure program ends
    assert all(w.x_smooth[0] >= X_FE >= w.x_smooth[1] for w in pk.windows)
    assert pk.post_len > 0.5


def test_noisy_trace_recovers_the_packing_parameters_within_their_errors():
    pk = fitted(True)
    assert pk.ok and not pk.at_edge
    for k, true in PACKING.items():
        e = pk.params[k]
        assert e.unit == ("Pa s^n m^-n" if k == "r_fz" else "s")
        assert e.stderr is not None and 0 < e.stderr < 0.5 * true, k
        assert abs(e.value - true) < 3.0 * e.stderr, (k, e.value, e.stderr)
    # the three trade off along one direction: the report says so
    assert any("r_fz" in w and "t_fz1" in w and "correlated" in w for w in pk.warnings)
    assert pk.inflate is not None and pk.inflate >= 1.0
    # the fit's own checks, run for the final fit only
    assert {"better than the start", "unbiased residuals"} <= {ck.name for ck in pk.checks}
    assert all(ck.passed for ck in pk.checks), [ck.detail for ck in pk.checks if not ck.passed]


def test_a_trace_without_packing_is_refused():
    """Pressure released at the fill end: no packing phase, nothing determined."""
    preps = [make_trace(seed=4, packing=[(0.0, 6e7), (0.0, 0.0)], t_pack=0.1).prep]
    set_fill_end(preps, X_FE)
    pk = fit_packing(preps, CURVE, CONSTANTS, X_FE)
    assert not pk.ok and pk.params == {} and pk.values is None
    assert any("r_fz, t_fz1, t_fz2 not determined" in w for w in pk.warnings)


def test_at_edge_on_a_log_scale_for_the_time_constants():
    assert at_edge(1.05e-3, 1e-3, 1.0, log=True)  # 0.7 % of the three decades
    # 5 ms is 0.4 % of 1 ms..1 s on a linear scale, but 23 % of its decades
    assert at_edge(5e-3, 1e-3, 1.0, log=False) and not at_edge(5e-3, 1e-3, 1.0, log=True)
    assert at_edge(0.999, 1e-3, 1.0, log=True) and not at_edge(0.5, 1e-3, 1.0, log=True)
    assert at_edge(math.log(1e8) + 19.9, math.log(1e8) - 10, math.log(1e8) + 20, log=False)


def _window(rate: float, sigma: float = 1e-6) -> tuple[PackingWindow, np.ndarray]:
    """A packing window whose pressure decays from 1000 to 500 bar with a 10 ms time
    constant right after the fill end (a fast stroke's braking); r_no constant."""
    t = np.arange(0.0, 0.3, 1.0 / rate)
    p = 5e7 + 5e7 * np.exp(-t / 0.01)
    z = np.zeros_like(t)
    w = PackingWindow(t, z, p, z, z, z, sigma, z, np.diff(t))
    return w, np.full(t.size, 1e8)


def _travel(t0: float, t1: float) -> float:
    c = CONSTANTS
    return quad(lambda s: float(mold_flow(5e7 + 5e7 * math.exp(-s / 0.01) + c.p0, c.p0, 1e8, c.n, c.A_no)), t0, t1, limit=200)[0] / c.A_ac


def test_residuals_begin_where_the_sampling_resolves_the_flow():
    c = CONSTANTS
    w, r = _window(100.0)
    j0 = resolved_from(w, r, c)
    assert 0 < j0 < w.t.size - 8
    q = mold_flow(w.p_gauge + c.p0, c.p0, r, c.n, c.A_no) / c.A_ac
    trap = np.concatenate([[0.0], np.cumsum(0.5 * (q[1:] + q[:-1]) * w.dt)])
    exact = np.array([_travel(0.0, tk) for tk in w.t])
    # from j0 on, the trapezoid's travel (relative to j0) is within a few position noises
    # of the exact one; from the first sample on it is not
    late = (trap - trap[j0]) - (exact - exact[j0])
    assert np.max(np.abs(late[j0:])) < w.sigma
    assert np.max(np.abs(trap - exact)) > 5 * w.sigma


def test_a_log_fast_enough_is_fitted_from_its_first_sample():
    w, r = _window(2000.0)
    assert resolved_from(w, r, CONSTANTS) == 0
