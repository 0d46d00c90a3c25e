"""Prediction bands of a validation (`imm_ident.replay.bands`): what is drawn, the band and
the share inside it, failing draws, and the bands through `validate --log`."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from imm_ident.errors import SimulationError
from imm_ident.replay import bands as B


def _servo_with_errors(servo_truth: dict) -> dict:
    """The bundled servo machine's true profile with standard errors on a few values
    and curves, as a fit would leave them."""
    prof = dict(servo_truth)
    prof["friction"] = {k: dict(v) for k, v in prof["friction"].items()}
    prof["friction"]["d_c"]["stderr"] = 0.02 * prof["friction"]["d_c"]["value"]
    mold = prof["molds"]["A"] = dict(prof["molds"]["A"])
    mold["r_fz"] = dict(mold["r_fz"], stderr=0.05 * mold["r_fz"]["value"])
    mold["r_no_x"] = dict(mold["r_no_x"], y_stderr=[0.02 * y for y in mold["r_no_x"]["y"]])
    return prof


# ---- what is drawn ------------------------------------------------------------------------------
def _small_profile() -> dict:
    return {
        "schema": "imm-ident/profile/1", "machine": {"id": "m", "drive": "servo_pump"},
        "constants": {"moving_mass": {"value": 120.0, "unit": "kg", "source": "given"}},
        "friction": {"d_v": {"value": 4000.0, "unit": "N s/m", "stderr": 40.0, "source": "fit/friction"},
                     "d_q": {"value": 7800.0, "unit": "N s^2/m^2", "stderr": 250.0, "source": "fit/friction"},
                     "v_t0": {"value": 0.008, "unit": "m/s", "stderr": None, "note": "at a bound", "source": "fit/friction"}},
        "pump": {"eta_vol0": {"value": 0.999, "unit": "1", "stderr": 0.01, "source": "fit/pump"},
                 "eta_hm": {"x": [1.0e6, 2.0e6, 3.0e6], "y": [0.7, 0.8, 0.9], "x_unit": "Pa", "y_unit": "1",
                            "y_stderr": [0.01, 0.0, 0.02], "interpolation": "pchip", "source": "fit/pump"}},
        "fits": [{"subsystem": "friction", "correlations": {"friction.d_v:friction.d_q": -0.9}}],
    }


def test_parameters_with_a_standard_error_and_curve_knots_are_drawn_the_others_held():
    keys = [p.key for p in B.uncertain_parameters(_small_profile())]
    assert keys == ["friction.d_v", "friction.d_q", "pump.eta_vol0", "pump.eta_hm[0]", "pump.eta_hm[2]"]
    d = B.draw_profiles(_small_profile(), 50, seed=1)
    assert len(d.profiles) == 50
    for prof in d.profiles:
        assert prof["constants"]["moving_mass"]["value"] == 120.0
        assert prof["friction"]["v_t0"]["value"] == 0.008
        assert prof["pump"]["eta_hm"]["y"][1] == 0.8  # its knot without an error
        assert "fits" not in prof
    assert len({p["friction"]["d_v"]["value"] for p in d.profiles}) == 50
    assert len({p["pump"]["eta_hm"]["y"][2] for p in d.profiles}) == 50
    assert _small_profile()["friction"]["d_v"]["value"] == 4000.0  # the profile itself untouched


def test_draws_follow_the_standard_errors_and_the_recorded_correlations():
    d = B.draw_profiles(_small_profile(), 4000, seed=2)
    i, j = 0, 1  # d_v, d_q
    assert d.values[:, i].std() == pytest.approx(40.0, rel=0.05)
    assert d.values[:, j].std() == pytest.approx(250.0, rel=0.05)
    assert np.corrcoef(d.values[:, i], d.values[:, j])[0, 1] == pytest.approx(-0.9, abs=0.02)
    # without the record: independent
    plain = _small_profile()
    plain["fits"] = []
    e = B.draw_profiles(plain, 4000, seed=2)
    assert abs(np.corrcoef(e.values[:, i], e.values[:, j])[0, 1]) < 0.05


def test_draws_stay_inside_the_physical_ranges():
    d = B.draw_profiles(_small_profile(), 500, seed=3)
    eta = d.values[:, 2]  # eta_vol0 = 0.999 +/- 0.01 in (0, 1]: half the normal draws leave it
    assert (eta <= 1.0).all() and (eta > 0.0).all()
    assert (eta < 0.999).mean() > 0.8  # redrawn, not piled up at the bound
    assert d.clipped == 0
    assert all(0.0 < p["pump"]["eta_hm"]["y"][2] <= 1.0 for p in d.profiles)


def test_a_correlation_set_that_is_no_correlation_matrix_is_taken_to_the_nearest():
    prof = _small_profile()
    prof["pump"]["d_c_mot"] = {"value": 1.5, "unit": "N m", "stderr": 0.01, "source": "fit/pump"}
    # three pairs from separate fits that no joint distribution has
    prof["fits"] = [{"correlations": {"friction.d_v:friction.d_q": 0.99}},
                    {"correlations": {"friction.d_q:pump.d_c_mot": 0.99}},
                    {"correlations": {"friction.d_v:pump.d_c_mot": -0.99}}]
    params = B.uncertain_parameters(prof)
    r = B.correlation_matrix(prof, params)
    assert np.linalg.eigvalsh(r).min() > -1e-9
    assert np.allclose(np.diag(r), 1.0)
    d = B.draw_profiles(prof, 200, seed=4)
    assert np.isfinite(d.values).all()


def test_the_same_seed_gives_the_same_draws_another_seed_others():
    a = B.draw_profiles(_small_profile(), 30, seed=7).values
    assert np.array_equal(a, B.draw_profiles(_small_profile(), 30, seed=7).values)
    assert not np.array_equal(a, B.draw_profiles(_small_profile(), 30, seed=8).values)


# ---- the band and the share inside it ------------------------------------------------------------
def test_share_inside_the_band_on_a_synthetic_case():
    # 100 draws, the k-th draw's output k + 0 t: the 2.5 % and 97.5 % quantiles of 0..99
    # are 2.475 and 96.525 (linear interpolation), the median 49.5
    t = np.arange(8.0)
    outputs = np.arange(100.0)[:, None] + np.zeros(8)
    y = np.array([0.0, 2.4, 2.5, 50.0, 96.5, 96.6, 99.0, np.nan])
    band = B.band_of("x", t, y, outputs, noise=1.0)
    assert band.lower[:7] == pytest.approx(2.475) and band.upper[:7] == pytest.approx(96.525)
    assert band.n_samples == 7  # the NaN sample is not counted
    assert band.inside == pytest.approx(3 / 7)  # 2.5, 50, 96.5
    # widened by 1.96: 49.5 -/+ hypot(47.025, 1.96) = 2.434 .. 96.566, which takes 2.4? no; 96.6? no
    lo, hi = band.widened()
    assert lo[0] == pytest.approx(49.5 - math.hypot(47.025, B.Z_LEVEL))
    assert band.inside_with_noise == pytest.approx(3 / 7)
    wide = B.band_of("x", t, y, outputs, noise=2.0)  # 49.5 -/+ hypot(47.025, 3.92) = 2.31 .. 96.69
    assert wide.inside_with_noise == pytest.approx(5 / 7)
    assert wide.inside == band.inside


def test_no_band_where_too_few_draws_give_a_value():
    t = np.arange(3.0)
    outputs = np.tile(np.arange(30.0)[:, None], (1, 3))
    outputs[: 30 - B.MIN_DRAWS + 1, 2] = np.nan  # sample 2: one draw fewer than a band needs
    band = B.band_of("x", t, np.array([10.0, 10.0, 10.0]), outputs, noise=0.0)
    assert np.isfinite(band.lower[:2]).all() and np.isnan(band.lower[2])
    assert band.n_samples == 2 and band.inside == 1.0


def test_channel_noise_of_a_quantised_channel_is_its_step():
    rng = np.random.default_rng(0)
    assert B.channel_noise(rng.normal(0.0, 0.3, 20000)) == pytest.approx(0.3, rel=0.05)
    ramp = np.round(np.linspace(0.0, 1.0, 5000) / 0.01) * 0.01  # differences mostly zero
    assert B.channel_noise(ramp) == pytest.approx(0.01 / math.sqrt(12.0), rel=1e-6)


# ---- through the replay ------------------------------------------------------------------------
@pytest.fixture(scope="module")
def injection(servo_data):
    from imm_ident.logs import read_log

    return read_log(servo_data / "injection_A_fast.mcap")


def test_band_contains_the_nominal_simulation(servo_truth, injection):
    from imm_ident.fitters.core.access import ambient
    from imm_ident.replay import replay_log, simulated_gauge, validate_log

    prof = _servo_with_errors(servo_truth)
    v = validate_log(prof, injection, bands=40, seed=3)
    assert v.bands.failed == 0 and v.bands.draws == 40 and v.bands.varied == 2 + len(prof["molds"]["A"]["r_no_x"]["y"])
    nominal = replay_log(prof, injection)
    assert set(v.bands.channels) == {c.channel for c in v.channels}
    for name, band in v.bands.channels.items():
        ys = np.interp(band.t, nominal.t, simulated_gauge(nominal, name, ambient(prof)))
        tol = 1e-9 * np.nanmax(np.abs(ys))
        assert np.isfinite(band.lower).all()
        assert ((ys >= band.lower - tol) & (ys <= band.upper + tol)).all(), name
        assert np.median(band.upper - band.lower) > 0.0, name  # a band, not the nominal line
        assert 0.0 <= band.inside <= band.inside_with_noise <= 1.0
    # five times the errors, a band about five times as wide (in the near-linear regime)
    wider = _servo_with_errors(prof)
    wider["friction"]["d_c"]["stderr"] *= 5.0
    wider["molds"]["A"]["r_fz"]["stderr"] *= 5.0
    wider["molds"]["A"]["r_no_x"]["y_stderr"] = [5.0 * e for e in wider["molds"]["A"]["r_no_x"]["y_stderr"]]
    w = validate_log(wider, injection, bands=40, seed=3)
    for name in ("screw_position", "cylinder_pressure"):
        band, wide = v.bands.channels[name], w.bands.channels[name]
        ratio = np.median(wide.upper - wide.lower) / np.median(band.upper - band.lower)
        assert 3.0 < ratio < 7.0, (name, ratio)


def test_a_failing_draw_is_counted_not_raised(servo_truth, injection, monkeypatch):
    from imm_ident.replay import replaying, validate_log

    prof = _servo_with_errors(servo_truth)
    real, d_c = replaying.replay_log, prof["friction"]["d_c"]["value"]  # the nominal replay is not patched

    def diverging(profile, log, **kw):  # the draws with a Coulomb friction above the fitted one diverge
        if profile["friction"]["d_c"]["value"] > d_c:
            raise SimulationError("servo simulation gave a non-finite screw_velocity at t = 0.5 s")
        return real(profile, log, **kw)

    monkeypatch.setattr(replaying, "replay_log", diverging)
    v = validate_log(prof, injection, bands=60, seed=5)
    assert v.error is None and v.channels
    failed = v.bands.failed
    assert 15 < failed < 45  # about half of the draws
    assert v.bands.reasons and "non-finite screw_velocity" in v.bands.reasons[0]
    assert v.bands.channels and v.bands.note is None  # the band of the others
    assert f"{failed} simulation(s) failed" in v.bands.line()
    assert v.to_json()["bands"]["failed"] == failed

    def always(profile, log, **kw):
        raise SimulationError("servo simulation gave a non-finite cylinder_pressure at t = 0.1 s")

    monkeypatch.setattr(replaying, "replay_log", always)
    v = validate_log(prof, injection, bands=30, seed=5)
    assert v.error is None and v.channels  # the nominal validation stands
    assert v.bands.failed == 30 and not v.bands.channels
    assert "only 0 of 30 simulations succeeded" in v.bands.note


def test_a_profile_without_standard_errors_has_no_band(servo_truth, injection):
    from imm_ident.replay import validate_log

    v = validate_log(servo_truth, injection, bands=100)
    assert v.bands.draws == 0 and not v.bands.channels
    assert "no parameter of the profile has a standard error" in v.bands.note


def test_validate_cli_reports_the_bands(run_cli, servo_truth, servo_data, tmp_path):
    from imm_ident.profile import write_profile

    path = tmp_path / "fitted.yaml"
    write_profile(path, _servo_with_errors(servo_truth))
    log = servo_data / "injection_A_fast.mcap"
    r = run_cli("validate", path, "--log", log, "--json", "--bands", "30", "--seed", "2", "--plots", tmp_path / "plots")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)["logs"][0]
    assert out["bands"]["draws"] == 30 and out["bands"]["seed"] == 2 and out["bands"]["failed"] == 0
    assert set(out["bands"]["channels"]) == {c["channel"] for c in out["channels"]}
    assert (tmp_path / "plots" / "injection_A_fast.png").stat().st_size > 10_000
    r = run_cli("validate", path, "--log", log, "--bands", "30", "--seed", "2")
    assert r.returncode == 0, r.stderr
    assert "band %" in r.stdout and "band 95% of 30 draws over" in r.stdout
    r = run_cli("validate", path, "--log", log, "--no-bands", "--json")
    assert "bands" not in json.loads(r.stdout)["logs"][0]
    r = run_cli("validate", path, "--log", log, "--bands", "5")
    assert r.returncode == 2 and "at least 20 draws" in r.stderr and "Traceback" not in r.stderr
