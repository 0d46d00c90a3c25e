"""The pump fitter (imm_ident.fitters.pump): simulate -> measure -> fit -> recover.

Dry runs and melt cushions of the synthetic servo machine of
tests/helpers/servo_machine.py (the flows, the pump speed and the drive torque from
(7)-(14)), measured through a sensor layer with a +0.6 bar pump-pressure offset.
Tolerances are those of issue 7 (twice them at 250 Hz with doubled noise). The spike
test fits the friction too: the pump's fit on the same spiked logs is what it checks
besides.
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from imm_ident.errors import BadInput, ProfileError
from imm_ident.logs.model import Channel, Log
from imm_ident.models import pump as mpump
from imm_ident.models.curves import evaluate_curve
from tests.helpers.servo_machine import TRUTH, measured, rel


def eta_hm_error(curve):
    """Largest deviation of a fitted eta_hm curve from the truth over its knots' range."""
    xs = np.linspace(curve.x[0], curve.x[-1], 40)
    return float(np.max(np.abs(evaluate_curve((curve.x, curve.y, curve.interpolation), xs) - evaluate_curve(TRUTH["pump"]["eta_hm"], xs))))


@pytest.mark.parametrize("rate,noise,factor", [(1000.0, 1.0, 1.0), (250.0, 2.0, 2.0)])
def test_pump_round_trip(dry_logs, cushion_logs, rate, noise, factor):
    from imm_ident.fitters.pump import PumpFitter

    logs = [measured(lg, seed=20 + i, rate=rate, noise=noise, p_offset=0.3e5, drop=("screw_velocity",) if i % 2 else ()) for i, lg in enumerate(dry_logs + cushion_logs)]
    res = PumpFitter().fit(logs, TRUTH)
    pu = TRUTH["pump"]
    got = {k: e.value for k, e in res.params.items()}
    assert abs(got["dead_time"] - pu["dead_time"]["value"]) < 1e-3 * factor
    assert abs(got["eta_vol0"] - pu["eta_vol0"]["value"]) < 0.005 * factor
    assert abs(got["eta_voln"] - pu["eta_voln"]["value"]) < 0.005 * factor
    assert rel(got["inertia"], pu["inertia"]["value"]) < 0.10 * factor
    curve = res.curves["eta_hm"]
    assert curve.x[-1] > 1.2e7  # the knots cover the pressures reached (140 bar here)
    assert eta_hm_error(curve) < 0.01 * factor
    for name in ("dead_time", "eta_vol0", "eta_voln", "inertia", "d_c_mot", "d_v_mot"):
        assert res.params[name].stderr is not None and res.params[name].stderr > 0
    assert res.params["p_voln"].stderr is None and res.params["p_voln"].note == "given"
    # the pump-pressure sensor's zero error is found from the zero-flow stretches
    assert abs(res.metrics["pump_pressure_offset"] - 0.6e5) < 0.1e5


def test_pump_without_torque_and_setpoint(dry_logs):
    from imm_ident.fitters.pump import PumpFitter

    logs = [measured(lg, seed=30 + i, drop=("motor_torque", "pump_speed_setpoint")) for i, lg in enumerate(dry_logs)]
    res = PumpFitter().fit(logs, TRUTH)
    assert set(res.params) == {"eta_vol0", "eta_voln", "p_voln"}
    text = " ".join(res.warnings)
    assert "dead_time not fitted" in text and "inertia, d_c_mot, d_v_mot and eta_hm not fitted" in text


def test_pump_without_oil_and_p_voln(dry_logs, cushion_logs):
    from imm_ident.fitters.pump import PumpFitter

    prof = copy.deepcopy(TRUTH)
    del prof["oil"]["cylinder"], prof["oil"]["supply_line"], prof["pump"]["p_voln"]
    logs = [measured(lg, seed=40 + i) for i, lg in enumerate(dry_logs + cushion_logs)]
    res = PumpFitter().fit(logs, prof)
    assert "fitted jointly" in " ".join(res.warnings)
    # p_voln is put at the highest pressure reached; eta there follows the truth's (8)
    p_voln = res.params["p_voln"].value
    assert 1.3e7 < p_voln < 1.6e7 and res.params["p_voln"].stderr is None
    pu = TRUTH["pump"]
    truth_at = mpump.volumetric_efficiency(p_voln, 101325.0, pu["eta_vol0"]["value"], pu["eta_voln"]["value"], pu["p_voln"]["value"])
    assert abs(res.params["eta_vol0"].value - pu["eta_vol0"]["value"]) < 0.005
    # the oil's compliance fitted alongside makes eta at high pressure much less sure
    e = res.params["eta_voln"]
    assert e.stderr is not None and 0 < e.stderr < 0.02
    assert abs(e.value - truth_at) < 3 * e.stderr


def test_pump_fits_the_supply_line_alongside(dry_logs, cushion_logs):
    """The cylinder's modulus given, the supply line's not: fitted with eta_vol, reported."""
    from imm_ident.fitters.pump import PumpFitter

    prof = copy.deepcopy(TRUTH)
    del prof["oil"]["supply_line"]
    logs = [measured(lg, seed=60 + i) for i, lg in enumerate(dry_logs + cushion_logs)]
    res = PumpFitter().fit(logs, prof)
    pu = TRUTH["pump"]
    assert abs(res.params["eta_vol0"].value - pu["eta_vol0"]["value"]) < 0.005
    # two dry runs and two cushions leave eta_voln correlated with the supply line's
    # modulus (-0.9): its error bar is 0.7 points, and the truth lies within three
    e = res.params["eta_voln"]
    assert e.stderr is not None and e.stderr < 0.01
    assert abs(e.value - pu["eta_voln"]["value"]) < 3 * e.stderr
    # the supply line's pressure is taken from the (quieter) cylinder transducer and the
    # valve drop (13a), which the measured pump pressure confirms
    assert res.metrics["flow_supply_pressure_from_cylinder"] == 1.0
    assert abs(res.metrics["valve_drop_ratio"] - 1.0) < 0.1
    tb = [TRUTH["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1")]
    got = [res.metrics[f"supply_line.{k}"] for k in ("beta0", "beta1")]
    pg = np.linspace(1.1e6, 1.5e7, 20)
    assert np.max(np.abs((got[0] + got[1] * pg) / (tb[0] + tb[1] * pg) - 1)) < 0.05
    assert any("supply_line" in w and "beta0 =" in w for w in res.warnings)
    assert abs(res.metrics["corr_eta_voln_supply_line_beta1"]) < 0.95
    # one estimation, written as one: the oil section beside the pump's, the supply line
    # within three of its error bars, beta2 not fitted (linear in pressure)
    assert "supply_line_beta0" not in res.params
    (oil,) = res.also
    assert oil.section == ("oil",) and set(oil.extra) == {"supply_line"}
    sl = oil.extra["supply_line"]
    for k, t in zip(("beta0", "beta1"), tb):
        assert sl[k]["source"] == "fit/pump" and abs(sl[k]["value"] - t) < 3 * sl[k]["stderr"], (k, sl[k], t)
    assert sl["beta2"]["stderr"] is None and "linear in pressure" in sl["beta2"]["note"]
    assert [sec for sec, _ in res.more_sections()] == [("oil",)]


def test_pump_refits_its_own_oil_afresh(dry_logs, cushion_logs):
    """The oil this joint fit wrote is fitted again with eta_vol, not held as a prior: a
    second `fit pump` on the same logs counts them once and gives the same result."""
    from imm_ident.fitters.pump import PumpFitter

    prof = copy.deepcopy(TRUTH)
    del prof["oil"]["supply_line"]
    logs = [measured(lg, seed=60 + i) for i, lg in enumerate(dry_logs + cushion_logs)]
    first = PumpFitter().fit(logs, prof)
    again = copy.deepcopy(prof)
    again["oil"].update(first.also[0].section_values())
    second = PumpFitter().fit(logs, again)
    assert not any("held to its value" in w for w in second.warnings)
    a, b = first.params["eta_voln"], second.params["eta_voln"]
    assert b.value == pytest.approx(a.value, abs=1e-6) and b.stderr == pytest.approx(a.stderr, rel=1e-3)
    # a modulus another fit wrote (with a stderr) is held within it instead
    other = copy.deepcopy(again)
    for k in ("beta0", "beta1"):
        other["oil"]["supply_line"][k]["source"] = "fit/bulk_modulus"
    assert any("held to its value" in w for w in PumpFitter().fit(logs, other).warnings)


def test_pump_says_when_the_oil_leaves_eta_voln_undetermined(dry_logs):
    """Dry runs alone, neither modulus given: against the end stop only eta_vol / C is
    seen. eta_voln is not written (nor the oil), and the warning names oil.cylinder."""
    from imm_ident.fitters.pump import PumpFitter

    prof = copy.deepcopy(TRUTH)
    del prof["oil"]["cylinder"], prof["oil"]["supply_line"]
    logs = [measured(lg, seed=90 + i) for i, lg in enumerate(dry_logs)]
    res = PumpFitter().fit(logs, prof)
    assert res.ok
    assert res.metrics["eta_voln_fitted_stderr"] > 0.02
    assert "eta_voln" not in res.params and "p_voln" not in res.params and res.also == ()
    assert "eta_vol0" in res.params and "dead_time" in res.params
    (w,) = [w for w in res.warnings if w.startswith("eta_voln =") and "not determined" in w]
    assert "give oil.cylinder" in w and "melt_cushion logs would separate" in w and "eta_voln, p_voln and the oil not written" in w


def test_pump_without_valve_constants_uses_the_pump_pressure(dry_logs, cushion_logs):
    from imm_ident.fitters.pump import PumpFitter

    prof = copy.deepcopy(TRUTH)
    del prof["constants"]["valve_area"]
    logs = [measured(lg, seed=70 + i) for i, lg in enumerate(dry_logs + cushion_logs)]
    res = PumpFitter().fit(logs, prof)
    assert res.metrics["flow_supply_pressure_from_cylinder"] == 0.0
    assert "valve_drop_ratio" not in res.metrics
    assert abs(res.params["eta_voln"].value - TRUTH["pump"]["eta_voln"]["value"]) < 0.005


def test_pump_bad_input(dry_logs):
    from imm_ident.fitters.pump import PumpFitter

    with pytest.raises(BadInput, match="pump_speed"):
        PumpFitter().fit([measured(dry_logs[0], seed=5, drop=("pump_speed",))], TRUTH)
    prof = copy.deepcopy(TRUTH)
    del prof["constants"]["pump_displacement"]
    with pytest.raises(ProfileError, match="constants.pump_displacement"):
        PumpFitter().fit([measured(dry_logs[0], seed=5)], prof)


def test_pump_priors_hold_a_fitted_oil_modulus_within_its_stderr(dry_logs, cushion_logs):
    """A fitted supply-line modulus 30 % off: with a tight stderr it is held there and
    eta_voln takes the error; with a wide one the logs move it and eta_voln is right."""
    from imm_ident.fitters.pump import OIL_PRIORS, PumpFitter, priors

    logs = [measured(lg, seed=80 + i) for i, lg in enumerate(dry_logs + cushion_logs)]
    truth = TRUTH["pump"]["eta_voln"]["value"]
    out = {}
    for rel_err in (1e-4, 0.5):
        prof = copy.deepcopy(TRUTH)
        b0 = prof["oil"]["supply_line"]["beta0"]
        b0["value"] *= 0.7
        b0["stderr"] = rel_err * b0["value"]
        assert set(priors(prof, OIL_PRIORS)) == {"supply_line_beta0"}
        res = PumpFitter().fit(logs, prof)
        assert res.ok
        out[rel_err] = res.params["eta_voln"]
    tight, wide = out[1e-4], out[0.5]
    assert abs(wide.value - truth) < max(3 * wide.stderr, 0.002)
    # held at a modulus 30 % off, eta_voln takes the error: more than a point off
    assert abs(tight.value - truth) > 0.01
    assert abs(tight.value - truth) > 3 * abs(wide.value - truth)


def _spiked(log, channel, n, height, seed):
    """A copy of `log` with `n` single-sample spikes of `height` on `channel`."""
    rng = np.random.default_rng(seed)
    ch = log[channel]
    vals = ch.values.copy()
    idx = rng.choice(np.arange(100, vals.size - 100), n, replace=False)
    vals[idx] += height
    chans = dict(log.channels)
    chans[channel] = Channel(channel, ch.t, vals)
    return Log(path=log.path, format=log.format, metadata=dict(log.metadata), channels=chans)


def test_friction_and_pump_robust_to_spikes(dry_logs, cushion_logs):
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.fitters.pump import PumpFitter

    clean = [measured(lg, seed=90 + i, p_offset=0.3e5) for i, lg in enumerate(dry_logs)]
    spiked = [_spiked(_spiked(lg, "cylinder_pressure", 30, 40e5, i), "motor_torque", 30, 80.0, 10 + i) for i, lg in enumerate(clean)]
    a = FrictionFitter().fit(clean, TRUTH)
    b = FrictionFitter().fit(spiked, TRUTH)
    assert b.metrics["n_spikes_removed"] >= a.metrics["n_spikes_removed"] + 50
    for k in ("d_v", "d_c", "v_t0"):
        assert abs(b.params[k].value - a.params[k].value) < 0.5 * a.params[k].stderr, k
    pa = PumpFitter().fit(clean + [measured(lg, seed=95 + i) for i, lg in enumerate(cushion_logs)], TRUTH)
    pb = PumpFitter().fit(spiked + [measured(lg, seed=95 + i) for i, lg in enumerate(cushion_logs)], TRUTH)
    for k in ("inertia", "eta_vol0", "eta_voln"):
        assert abs(pb.params[k].value - pa.params[k].value) < 1.0 * pa.params[k].stderr, k
