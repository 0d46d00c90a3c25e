"""A synthetic servo-pump machine for the round trips of the servo fitters (friction,
pump, bulk modulus): the true profile `TRUTH` (examples/demo-servo-01.yaml), clean
dry-run and melt-cushion logs, and the sensor layer that makes them look measured.

The logs are made by inverting the models of `imm_ident.models`: the screw motion and
the pressures are prescribed, the friction force, the flows, the pump speed and the
drive torque follow from eqs. (1), (2), (5), (7)-(14), (20)-(21) of the paper. A sensor
layer (noise, ADC and encoder quantization, a pressure offset, jitter) then makes them
look measured. The two dry runs and the two cushions the tests share are the fixtures
`dry_logs` and `cushion_logs` of tests/conftest.py (`dry_run_logs`, `cushion_run_logs`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from ruamel.yaml import YAML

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
    return memory_log(t, chans, {"experiment": "dry_run", "machine": "demo-servo-01"}), {"t_stop": ts}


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
    return memory_log(t, chans, {"experiment": "melt_cushion", "machine": "demo-servo-01", "polymer": polymer}), {"peak": float(p_ac_g.max())}


def memory_log(t, chans, meta):
    """An in-memory log of the channels `chans` on the time base `t`."""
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


def dry_run_logs():
    """Two dry runs of the true machine (two speed staircases from two start positions),
    with the speed setpoint."""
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


def cushion_run_logs():
    """Two melt cushions of the true machine (20 mm and 60 mm), with the speed setpoint."""
    t_dt = val(TRUTH, "pump", "dead_time")
    return [setpoint(melt_cushion(TRUTH, c)[0], t_dt) for c in (0.02, 0.06)]


def rel(a, b):
    return abs(a - b) / abs(b)
