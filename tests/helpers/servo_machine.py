"""Servo-pump fitters (friction, pump, bulk-modulus): simulate -> fit -> recover.

The synthetic logs here are made by inverting the models of `imm_ident.models`: the screw
motion and the pressures are prescribed, the friction force, the flows, the pump speed
and the drive torque follow from eqs. (1), (2), (5), (7)-(14), (20)-(21) of the paper.
A sensor layer (noise, ADC and encoder quantization, a pressure offset, jitter) then makes
them look measured. Tolerances are those of issue 7 (twice them at 250 Hz with doubled
noise).
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
from ruamel.yaml import YAML

from imm_ident.errors import BadInput, ProfileError
from imm_ident.logs.model import Channel, Log
from imm_ident.models import friction as mfr
from imm_ident.models import oil as moil
from imm_ident.models import pump as mpump
from imm_ident.models.curves import evaluate_curve
from imm_ident.sim.sensors import Sensor, SensorLayer, measure

ROOT = Path(__file__).resolve().parents[2]
TRUTH = YAML(typ="safe").load((ROOT / "examples" / "demo-servo-01.yaml").read_text())
FS = 10_000.0  # rate of the clean synthetic signals [Hz]


def val(prof, *path):
    node = prof
    for k in path:
        node = node[k]
    return float(node["value"])


def _smooth_steps(t, times, levels, ramp):
    """Piecewise-constant levels switched at `times` with raised-cosine ramps [s]."""
    y = np.full_like(t, levels[0], dtype=float)
    for t_sw, a, b in zip(times, levels[:-1], levels[1:]):
        s = np.clip((t - t_sw) / ramp, 0.0, 1.0)
        y += (b - a) * 0.5 * (1 - np.cos(np.pi * s))
    return y


def hydraulics(prof, t, x, v, p_ci_g, *, melt=False):
    """Pump side of a prescribed motion: p_p, n_p, tau_el from eqs. (7)-(14) (project signs)."""
    c = prof["constants"]
    p0 = val(prof, "constants", "ambient_pressure")
    A = c["cylinder_area"]["value"]
    V0 = c["cylinder_volume_at_zero"]["value"]
    Vp = c["supply_line_volume"]["value"]
    Vth = c["pump_displacement"]["value"]
    aA = c["valve_contraction"]["value"] * c["valve_area"]["value"]
    oil = prof["oil"]
    rho0 = oil["density"]["value"]
    bc = [oil["cylinder"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    bp = [oil["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    pu = prof["pump"]
    dt = t[1] - t[0]
    pci = p_ci_g + p0
    rho_ci = moil.density(pci, rho0, *bc, p0)
    q_cyl = -2 * A * v + 2 * (V0 - A * x) / moil.bulk_modulus(pci, *bc) * np.gradient(pci, dt)  # eq. (12)
    m_sv = rho_ci * q_cyl
    # eq. (13a) with the density upstream (p_p; rho_ci is within 0.1 % of it here)
    dp = np.sign(m_sv) * (m_sv / aA) ** 2 / (2 * rho_ci)
    pp = pci + dp
    rho_p = moil.density(pp, rho0, *bp, p0)
    m_p = m_sv + rho_p * Vp / moil.bulk_modulus(pp, *bp) * np.gradient(pp, dt)  # eq. (14)
    eta = mpump.volumetric_efficiency(pp, p0, pu["eta_vol0"]["value"], pu["eta_voln"]["value"], pu["p_voln"]["value"])
    rho_up = np.where(m_p >= 0, rho0, rho_p)  # eq. (7): density of the upstream side
    n = m_p / (rho_up * Vth * eta)
    eta_hm = evaluate_curve(pu["eta_hm"], np.maximum(pp - p0, 0.0))
    tau = mpump.drive_torque(np.gradient(n, dt), n, pp, p0, Vth, eta_hm, pu["inertia"]["value"], pu["d_c_mot"]["value"], pu["d_v_mot"]["value"])
    return pp - p0, n, tau


def dry_run(prof, speeds=(-0.005, -0.01, -0.02, -0.04, -0.08, -0.12, -0.16), *, hold=0.5, x_start=0.17, stop_pressures=(3e6, 8e6, 1.4e7), seed=1):
    """Clean dry-run log: rest, a staircase of injection speeds to the end stop, pressure
    steps against the stop, release, pull-back, rest (logs.md, paper Fig. 7)."""
    fr = prof["friction"]
    c = prof["constants"]
    A = c["cylinder_area"]["value"]
    m = c["moving_mass"]["value"]
    t_rest = 0.4
    times = [t_rest + k * hold for k in range(len(speeds) + 1)]
    T = times[-1] + 3.0
    t = np.arange(0, T, 1 / FS)
    vcmd = _smooth_steps(t, times[:-1], [0.0, *speeds], 0.06)
    x = x_start + np.cumsum(vcmd) / FS
    i_stop = int(np.argmax(x <= 0.0)) if (x <= 0).any() else None
    assert i_stop is not None, "staircase does not reach the end stop"
    v = vcmd.copy()
    v[i_stop:] = 0.0
    x[i_stop:] = 0.0
    a = np.gradient(v, 1 / FS)
    a[i_stop - 2 : i_stop + 2] = 0.0  # impact: kinetic energy dissipated (eq. (5))
    F = mfr.cylinder_friction(v, fr["d_v"]["value"], fr["d_q"]["value"], fr["d_c"]["value"], fr["v_t0"]["value"])
    p = -(F + m * a) / (2 * A)  # eqs. (1), (5) with p_ac = p0
    p[t < t_rest] = 0.0
    # against the stop: pressure-controlled steps (smooth), then release
    ts = t[i_stop]
    p_stop = _smooth_steps(t, [ts + 0.02, ts + 0.5, ts + 1.0, ts + 1.5], [p[i_stop - 1], *stop_pressures, 0.0], 0.15)
    p = np.where(t >= ts, p_stop, p)
    # pull-back after release (not modelled: return chamber pressurised, p_ci near zero)
    tp = ts + 1.9
    vpb = _smooth_steps(t, [tp, tp + 0.4], [0.0, 0.1, 0.0], 0.08)
    v = np.where(t >= tp, vpb, v)
    x = np.where(t >= tp, np.cumsum(np.where(t >= tp, vpb, 0.0)) / FS, x)
    p = np.where(t >= tp, 3e4 * (vpb > 1e-3), p)
    p_p, n, tau = hydraulics(prof, t, x, v, p)
    chans = {
        "screw_position": x,
        "screw_velocity": v,
        "cylinder_pressure": p,
        "pump_pressure": p_p,
        "pump_speed": n,
        "motor_torque": tau,
    }
    return _log(t, chans, {"experiment": "dry_run", "machine": "demo-servo-01"}), {"t_stop": ts}


def melt_cushion(prof, cushion=0.03, *, approach=0.01, stroke=0.003, polymer="PP"):
    """Clean melt cushion log: rest, approach, compression of the melt (21) with q_no = 0
    by a decelerating screw, hold, decompression by pulling back (paper, Fig. 9)."""
    c = prof["constants"]
    pol = prof["polymers"][polymer]
    p0 = val(prof, "constants", "ambient_pressure")
    A = c["cylinder_area"]["value"]
    m = c["moving_mass"]["value"]
    A_ac = np.pi / 4 * c["screw_diameter"]["value"] ** 2
    x_s0 = c["screw_dead_length"]["value"]
    r_s = pol["screw_stiffness"]["value"]
    b = [pol["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    fr = prof["friction"]
    L = x_s0 + cushion
    t_dec = 0.6 * L / 0.038
    t_rest, t_app = 0.3, 0.3
    T = t_rest + t_app + t_dec + 0.5 + 1.2 + 0.3
    t = np.arange(0, T, 1 / FS)
    dt = 1 / FS
    # velocity: approach, decelerate while compressing, hold, pull back
    tc = t_rest + t_app
    v = _smooth_steps(t, [t_rest, tc, tc + t_dec + 0.5], [0.0, -approach, 0.0, 0.004], 1e-3)
    s1 = np.clip((t - t_rest) / 0.05, 0, 1)
    v = np.where(t < tc, -approach * 0.5 * (1 - np.cos(np.pi * s1)), v)
    s2 = np.clip((t - tc) / t_dec, 0, 1)
    v = np.where((t >= tc) & (t < tc + t_dec), -approach * 0.5 * (1 + np.cos(np.pi * s2)), v)
    s3 = np.clip((t - tc - t_dec - 0.5) / 0.1, 0, 1)
    v = np.where(t >= tc + t_dec + 0.5, 0.004 * 0.5 * (1 - np.cos(np.pi * s3)), v)
    k = int(0.03 * FS)
    v = np.convolve(np.pad(v, k, mode="edge"), np.ones(k) / k, mode="same")[k:-k]  # no jerk at contact
    x0 = cushion + approach * (t_app - 0.025)
    x = x0 + np.cumsum(v) * dt
    # melt pressure from (21) with q_no = 0, after contact at x = cushion (22)
    p = np.full_like(t, p0)
    ic = int(np.argmax(x <= cushion))
    for i in range(ic, t.size - 1):
        beta = b[0] + b[1] * p[i] + b[2] * p[i] ** 2  # eq. (20)
        dp = beta / (x_s0 + x[i] + r_s * (p[i] + beta)) * (-v[i])  # eq. (21)
        p[i + 1] = max(p0, p[i] + dp * dt)
    a = np.gradient(v, dt)
    F = mfr.cylinder_friction(v, fr["d_v"]["value"], fr["d_q"]["value"], fr["d_c"]["value"], fr["v_t0"]["value"])
    F += mfr.screw_friction(v, x, pol["screw_friction"]["value"], c["wetted_length"]["value"], A_ac, pol["flow_index"]["value"])
    p_ac_g = p - p0
    p_ci = (A_ac * p_ac_g - F - m * a) / (2 * A)  # eqs. (1), (5)
    p_p, n, tau = hydraulics(prof, t, x, v, p_ci)
    chans = {
        "screw_position": x,
        "screw_velocity": v,
        "cylinder_pressure": p_ci,
        "pump_pressure": p_p,
        "pump_speed": n,
        "motor_torque": tau,
        "melt_pressure": p_ac_g,
    }
    return _log(t, chans, {"experiment": "melt_cushion", "machine": "demo-servo-01", "polymer": polymer}), {"peak": float(p_ac_g.max())}


def _log(t, chans, meta):
    return Log(path=None, format="memory", metadata=meta, channels={k: Channel(k, t, np.asarray(v, float)) for k, v in chans.items()})


def setpoint(log, t_dt):
    """Add pump_speed_setpoint: the measured speed advanced by the dead time."""
    ch = log["pump_speed"]
    log.channels["pump_speed_setpoint"] = Channel("pump_speed_setpoint", ch.t, np.interp(ch.t + t_dt, ch.t, ch.values))
    return log


def sensors(rate=1000.0, noise=1.0, p_offset=0.0, drop=(), p_noise=0.05e5):
    """Sensor layer like the bundled datasets' (datagen.bundled), but with a quieter
    cylinder pressure transducer (`p_noise`, default 0.05 bar): the friction tolerances
    of issue 7 (d_v within 3 %) are below what 0.25 bar noise allows from one stroke
    (see test_friction_error_bars_at_dataset_noise)."""
    bar = 1e5
    return SensorLayer(
        sensors={
            "screw_position": Sensor(noise=2e-6 * noise, resolution=1e-6),
            "screw_velocity": Sensor(noise=5e-4 * noise),
            "cylinder_pressure": Sensor(noise=p_noise * noise, offset=p_offset, span=(-5 * bar, 250 * bar), bits=16),
            "pump_pressure": Sensor(noise=0.1 * bar * noise, offset=0.6 * bar, span=(-5 * bar, 250 * bar), bits=14),
            "pump_speed": Sensor(noise=0.02 * noise, resolution=1 / 600),
            "motor_torque": Sensor(noise=0.1 * noise, resolution=0.01),
            "melt_pressure": Sensor(noise=0.5 * bar * noise, span=(0, 2500 * bar), bits=16),
        },
        rate=rate,
        jitter=2e-5,
        drop=tuple(drop),
    )


def measured(log, seed, **kw):
    out = measure(log, sensors(**kw), seed=seed)
    out.path = Path(f"synthetic_{seed}.mcap")
    return out


@pytest.fixture(scope="module")
def dry_logs():
    prof = TRUTH
    logs = []
    for k, (speeds, x0) in enumerate(
        [
            ((-0.005, -0.01, -0.02, -0.04, -0.08, -0.12, -0.16), 0.24),
            ((-0.003, -0.007, -0.015, -0.03, -0.06, -0.1, -0.14), 0.2),
        ]
    ):
        log, _ = dry_run(prof, speeds, x_start=x0)
        logs.append(setpoint(log, val(prof, "pump", "dead_time")))
    return logs


def rel(a, b):
    return abs(a - b) / abs(b)


# ------------------------------------------------------------------------------------
# friction
# ------------------------------------------------------------------------------------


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


# ------------------------------------------------------------------------------------
# pump
# ------------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def cushion_logs():
    t_dt = val(TRUTH, "pump", "dead_time")
    return [setpoint(melt_cushion(TRUTH, c)[0], t_dt) for c in (0.02, 0.06)]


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
    assert any("oil.supply_line" in w and "beta0 =" in w for w in res.warnings)
    assert "supply_line_beta0" not in res.params  # reported, not written
    assert abs(res.metrics["corr_eta_voln_supply_line_beta1"]) < 0.95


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


# ------------------------------------------------------------------------------------
# bulk modulus
# ------------------------------------------------------------------------------------


def beta_error(bm, p_lo, p_hi):
    from imm_ident.models.antechamber import polymer_bulk_modulus

    tb = [TRUTH["polymers"]["PP"]["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    pg = np.linspace(p_lo, p_hi, 50)
    fit = polymer_bulk_modulus(pg, *(bm[k]["value"] for k in ("beta0", "beta1", "beta2")))
    return float(np.max(np.abs(fit / polymer_bulk_modulus(pg, *tb) - 1.0)))


@pytest.mark.parametrize("rate,noise,factor,drop", [(1000.0, 1.0, 1.0, ()), (250.0, 2.0, 2.0, ()), (1000.0, 1.0, 1.0, ("melt_pressure",))])
def test_polymer_bulk_modulus_round_trip(cushion_logs, rate, noise, factor, drop):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    logs = [measured(lg, seed=50 + i, rate=rate, noise=noise, p_offset=0.3e5, drop=drop) for i, lg in enumerate(cushion_logs)]
    res = BulkModulusFitter().fit(logs, TRUTH)
    assert res.section == ("polymers", "PP")
    bm = res.extra["bulk_modulus"]
    assert set(bm) == {"beta0", "beta1", "beta2"} and all(e["unit"] for e in bm.values())
    assert rel(bm["beta0"]["value"], 1.0e9) < 0.03 * factor
    assert beta_error(bm, res.metrics["p_min"], res.metrics["p_max"]) < 0.03 * factor
    assert res.metrics["p_max"] > 8e7
    rs = res.params["screw_stiffness"]
    assert rel(rs.value, 5.0e-12) < 0.10 * factor and rs.stderr > 0
    # the section as the profile gets it: nested bulk_modulus plus screw_stiffness
    vals = res.section_values()
    assert vals["bulk_modulus"]["beta0"]["source"] == "fit/bulk_modulus"
    assert vals["screw_stiffness"]["unit"] == "m/Pa"
    if drop:
        assert "force balance" in res.segments[0].label


def test_polymer_one_cushion_volume(cushion_logs):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    res = BulkModulusFitter().fit([measured(cushion_logs[1], seed=60)], TRUTH)
    assert "screw_stiffness" not in res.params
    assert "one cushion volume only" in " ".join(res.warnings)
    # r_s held at the profile's value: beta still comes out right
    assert rel(res.extra["bulk_modulus"]["beta0"]["value"], 1.0e9) < 0.03


@pytest.mark.parametrize("rate,noise,factor", [(1000.0, 1.0, 1.0), (250.0, 2.0, 2.0)])
def test_oil_bulk_modulus_round_trip(dry_logs, rate, noise, factor):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.models.oil import bulk_modulus

    prof = copy.deepcopy(TRUTH)
    prof["oil"]["supply_line"] = {"beta0": {"value": 1.0e9, "unit": "Pa"}, "beta1": {"value": 0.0, "unit": "1"}, "beta2": {"value": 0.0, "unit": "1/Pa"}}
    logs = [measured(lg, seed=70 + i, rate=rate, noise=noise) for i, lg in enumerate(dry_logs)]
    res = BulkModulusFitter().fit(logs, prof)
    assert res.section == ("oil",)
    sl = res.extra["supply_line"]
    pg = np.linspace(2e6, 1.4e7, 20)
    tb = [TRUTH["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    fit = bulk_modulus(pg, sl["beta0"]["value"], sl["beta1"]["value"], sl["beta2"]["value"])
    assert np.max(np.abs(fit / bulk_modulus(pg, *tb) - 1)) < 0.05 * factor
    assert sl["beta0"]["stderr"] > 0


def test_bulk_modulus_bad_input(dry_logs, cushion_logs):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    prof = copy.deepcopy(TRUTH)
    del prof["pump"]["eta_vol0"]
    with pytest.raises(ProfileError, match="pump.eta_vol0.*fit pump"):
        BulkModulusFitter().fit([measured(dry_logs[0], seed=8)], prof)
    prof = copy.deepcopy(TRUTH)
    del prof["friction"]
    with pytest.raises(ProfileError, match="friction.d_v.*fit friction"):
        BulkModulusFitter().fit([measured(cushion_logs[0], seed=8, drop=("melt_pressure",))], prof)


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
        cut.append(_log(t[m] - t0, {k: c.values[m] for k, c in lg.channels.items()}, dict(lg.metadata)))
    res = FrictionFitter().fit([measured(lg, seed=80 + i, p_offset=0.3e5) for i, lg in enumerate(cut)], TRUTH)
    assert "fitted as a free parameter" in " ".join(res.warnings)
    off, err = res.metrics["cylinder_pressure_offset"], res.metrics["cylinder_pressure_offset_stderr"]
    assert abs(off - 0.3e5) < max(3 * err, 2e3) and err < 5e3
    assert rel(res.params["d_c"].value, 1500.0) < 0.03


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


# ------------------------------------------------------------------------------------
# shared helpers: the Hampel filter, pooled zero readings, the torque's lead
# ------------------------------------------------------------------------------------


def test_despike_keeps_ramp_corners_and_peaks():
    """A 250 Hz pressure step (3 bar a sample) with an overshoot peak two samples wide:
    nothing is a spike; single spikes on it, on the ramp and on the flat, are."""
    from imm_ident.fitters.friction import despike

    rng = np.random.default_rng(0)
    k = np.arange(2000)
    y = np.where(k < 1000, 0.0, np.minimum((k - 1000) * 3.2e5, 40e5))
    y = y + 3e5 * np.exp(-0.5 * ((k - 1014) / 1.2) ** 2)  # overshoot at the ramp's end
    y = y + rng.normal(0.0, 0.1e5, k.size)
    out, n = despike(y)
    assert n == 0 and np.array_equal(out, y)
    spiked = y.copy()
    at = [300, 1005, 1500]
    spiked[at] += 40e5
    out, n = despike(spiked)
    assert n == 3
    assert np.max(np.abs(out[at] - y[at])) < 1e5


def test_pool_offsets_one_zero_or_each_its_own():
    from imm_ident.fitters.friction import ZeroReading, pool_offsets

    rng = np.random.default_rng(1)
    reads = [ZeroReading(f"log{i}", 0.5e5 + rng.normal(0, 2e3), 2e3, 50, ((0.0, 0.2),)) for i in range(6)]
    po = pool_offsets(reads + [None])
    assert po.consistent and po.n_readings == 6
    assert abs(po.stderr - 2e3 / np.sqrt(6)) < 1.0
    assert len(set(po.per_log)) == 1 and po.per_log[-1] == po.value  # all logs share it
    assert abs(po.value - 0.5e5) < 4 * po.stderr
    # a zero that moved by 0.1 bar between logs: each keeps its own
    drift = reads[:3] + [ZeroReading(r.log, r.value + 0.1e5, r.stderr, r.n, r.stretches) for r in reads[3:]]
    po = pool_offsets(drift)
    assert not po.consistent
    assert po.per_log == tuple(r.value for r in drift)
    assert pool_offsets([None, None]) is None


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
