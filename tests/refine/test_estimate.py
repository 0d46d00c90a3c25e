"""The estimation step: covariance, the default choice of parameters, the result."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from imm_ident.refine.estimate import REL_INFORMED, covariance, informed


def test_covariance_of_a_linear_fit_is_s_times_inverse_normal_matrix():
    rng = np.random.default_rng(1)
    jac = rng.normal(size=(400, 3))
    r = rng.normal(0.0, 2.0, 400)
    cov, s = covariance(jac, r, 3)
    assert s == pytest.approx(r @ r / 397)
    np.testing.assert_allclose(cov, s * np.linalg.inv(jac.T @ jac), rtol=1e-10)


def test_covariance_of_a_null_direction_is_infinite():
    jac = np.column_stack([np.arange(10.0), 2 * np.arange(10.0), np.ones(10)])
    cov, _ = covariance(jac, np.ones(10), 3)
    assert np.isinf(cov[0, 0]) and np.isinf(cov[1, 1])


def _fake(n_params: int, n_vars: int | None = None):
    params = [SimpleNamespace(key=f"p{i}") for i in range(n_params)]
    n_vars = n_params if n_vars is None else n_vars
    return SimpleNamespace(params=params, n_vars=n_vars, bounds=lambda: (np.full(n_vars, -np.inf), np.full(n_vars, np.inf)),
                           x0=lambda: np.ones(n_vars))


def test_informed_leaves_out_what_no_output_moves_with_and_what_others_undo(monkeypatch):
    import imm_ident.refine.estimate as est

    monkeypatch.setattr(est, "_assess", lambda *a: None)  # the own test, not the account
    rng = np.random.default_rng(2)
    a, b = rng.normal(size=(2, 500)) * 50.0
    jac = np.column_stack([a, b, np.zeros(500), a + 1e-4 * rng.normal(size=500), 0.5 * b + 0.01 * a])
    r = rng.normal(size=500)
    keep, why = informed(_fake(5), jac, r)
    assert 0 in keep or 3 in keep  # one of the pair that undo each other stays ...
    assert not (0 in keep and 3 in keep)  # ... not both
    assert 2 not in keep and "no log" in why[2]
    assert all("do not determine" in why[i] for i in why if i != 2)
    cols = keep
    cov, _ = covariance(jac[:, cols], r, len(cols))
    assert np.all(np.sqrt(np.diag(cov)) <= REL_INFORMED)
