"""The packing fit of (24)-(25) on synthetic traces from the model equations (filling_traces)."""

from __future__ import annotations

import functools
import math

import pytest

from tests.helpers.filling_traces import CONSTANTS, CURVE, PACKING, X_FE, make_trace
from imm_ident.fitters.filling import at_edge, fit_packing, set_fill_end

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
