"""`imm-ident trend` (issue 17): the charts, their limits, the bundled aging scenario,
bad input, and the outputs."""

from __future__ import annotations

import json
import math
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from ruamel.yaml import YAML

from imm_ident import trend as T
from imm_ident.errors import BadInput
from imm_ident.profile import read_profile, write_profile

ROOT = Path(__file__).resolve().parents[2]
AGING = ROOT / "datasets" / "demo-servo-01-aging"


def scenario() -> dict:
    return YAML(typ="safe", pure=True).load((AGING / "scenario.yaml").read_text())


def series(name: str) -> list[Path]:
    return [AGING / row["profile"] for row in scenario()["series"][name]]


@pytest.fixture(scope="module")
def aging() -> T.MachineTrend:
    (r,) = T.trend(series("aging"))
    return r


@pytest.fixture(scope="module")
def stationary() -> T.MachineTrend:
    (r,) = T.trend(series("stationary"))
    return r


# --- the charts ------------------------------------------------------------------------


def test_ewma_sd_is_the_spread_of_the_ewma_of_baseline_deviations():
    """Unequal errors: the EWMA of z_i = (x_i - x_b) / c_i over many draws spreads as
    ewma_sd says, and the deviations share the baseline's error."""
    rng = np.random.default_rng(5)
    s = np.array([1.0, 2.0, 0.5, 1.5, 1.0, 3.0])
    sb = 1.2
    x = s * rng.standard_normal((200_000, s.size))
    xb = sb * rng.standard_normal((200_000, 1))
    z = T.deviations(x, s, 0.0, sb) - xb / np.sqrt(s**2 + sb**2)
    sd = T.ewma_sd(s, sb)
    assert np.allclose(T.ewma(z).std(axis=0), sd, rtol=0.01)
    assert np.corrcoef(z[:, 0], z[:, 2])[0, 1] == pytest.approx(sb**2 / math.sqrt((1 + sb**2) * (0.25 + sb**2)), abs=0.01)
    # and without the baseline's error the textbook variance lam / (2 - lam) (1 - (1 - lam)^(2i))
    lam, i = T.LAMBDA, np.arange(1, 7)
    assert np.allclose(T.ewma_sd(np.ones(6), 0.0), np.sqrt(lam / (2 - lam) * (1 - (1 - lam) ** (2 * i))))


def test_cusum_by_hand():
    hi, lo = T.cusum(np.array([0.5, 2.0, 3.0, -1.0, -4.0]), k=1.0)
    assert hi.tolist() == [0.0, 1.0, 3.0, 1.0, 0.0]
    assert lo.tolist() == [0.0, 0.0, 0.0, 0.0, 3.0]


@pytest.mark.parametrize("n", [3, 11])
def test_the_limits_give_the_stated_false_alarm_rate_on_fresh_stationary_series(n):
    alpha = 0.02
    L, h = T.limits(n, alpha)
    rng = np.random.default_rng(99)  # not the limits' seed
    u = rng.standard_normal((100_000, n + 1))
    z = (u[:, 1:] - u[:, :1]) / math.sqrt(2)
    e, up, down, *_ = T.crossings(z, L * T.ewma_sd(np.ones(n), 1.0), h)
    rate_e, rate_c = e.any(axis=1).mean(), (up | down).any(axis=1).mean()
    sigma = math.sqrt(alpha / 2 * (1 - alpha / 2) / 100_000)
    assert abs(rate_e - alpha / 2) < 4 * sigma + 0.001 and abs(rate_c - alpha / 2) < 4 * sigma + 0.001
    assert (e | up | down).any(axis=1).mean() <= alpha + 4 * sigma
    # a step of 6 combined errors from the third profile on is caught by the second point after it
    z_step = z[:200].copy()
    z_step[:, min(2, n - 1):] += 6.0
    e, up, down, *_ = T.crossings(z_step, L * T.ewma_sd(np.ones(n), 1.0), h)
    assert (e | up | down)[:, : min(2, n - 1) + 2].any(axis=1).mean() > 0.9


# --- the bundled aging scenario ---------------------------------------------------------


def test_aging_raises_alarms_on_the_worn_parameters_within_two_months_of_the_onset(aging):
    onset = scenario()["onset"]
    names = [Path(p).name for p in series("aging")]
    got = {a.parameter: a for a in aging.alarms}
    assert set(got) == {"pump.eta_voln", "friction.d_c"}
    assert got["pump.eta_voln"].direction == "down" and got["friction.d_c"].direction == "up"
    for a in got.values():
        month = names.index(Path(a.first_profile).name)
        assert onset <= month <= onset + 2, (a.parameter, month)
    assert {s["pattern"] for s in aging.symptoms} == {"volumetric efficiency down", "viscous or Coulomb friction up"}
    assert aging.unexplained == []


def test_no_change_over_another_series_raises_no_alarm(stationary):
    assert stationary.alarms == []
    assert len(stationary.tracks) > 50  # every fitted scalar and curve knot, not a handful


def test_profiles_are_ordered_by_created_whatever_the_order_given():
    paths = series("stationary")[:4]
    (r,) = T.trend(list(reversed(paths)))
    assert r.baseline.path == paths[0]
    assert [d.path for d in r.profiles] == paths[1:]
    (r,) = T.trend(paths, baseline=paths[2])
    assert r.baseline.path == paths[2] and [d.path for d in r.profiles] == [paths[0], paths[1], paths[3]]


def test_stderr_null_is_left_out_and_said(tmp_path):
    paths = series("stationary")[:4]
    copies = [shutil.copyfile(p, tmp_path / p.name) for p in paths]
    data = read_profile(copies[2])
    data["friction"]["d_c"] = {"value": 1e4, "unit": "N", "stderr": None, "note": "at a bound", "source": "fit/friction"}
    write_profile(copies[2], data)
    (r,) = T.trend(copies)
    d_c = next(t for t in r.tracks if t.name == "friction.d_c")
    assert [d.path.name for d in d_c.profiles] == [copies[1].name, copies[3].name]
    assert d_c.dropped == [(Path(copies[2]), "stderr null (at a bound)")]
    assert not r.alarms  # a value far off but without an error bar raises nothing
    # p_voln is given (stderr null in every profile): not charted, with the profile's note
    assert any(u.parameter == "pump.p_voln" and "stderr null (given)" in u.reason for u in r.uncharted)
    cases = {c.name: c for c in T.junit_cases([r])}
    assert cases["trend pump.p_voln"].skipped.startswith("not charted")


# --- bad input --------------------------------------------------------------------------


def valve_profile_with_the_servo_id(path: Path) -> Path:
    write_profile(path, {
        "schema": "imm-ident/profile/1",
        "machine": {"id": "demo-servo-01", "drive": "valve"},
        "friction": {"coulomb_force": {"value": 800.0, "unit": "N", "stderr": 5.0, "source": "fit/friction"}},
        "fits": [{"subsystem": "friction", "logs": [], "method": "m", "metrics": {"rmse": 1.0, "nrmse": 0.1, "r2": 0.9, "n_samples": 10},
                  "warnings": [], "tool": "imm-ident 0.1.0", "created": "2027-03-01T02:00:00Z"}],
    })
    return path


def test_bad_input_is_exit_2_naming_the_profile(run_cli, tmp_path):
    good = [str(p) for p in series("stationary")[:2]]
    mixed = valve_profile_with_the_servo_id(tmp_path / "other.yaml")
    r = run_cli("trend", *good, str(mixed))
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert f"{mixed}: machine 'demo-servo-01' is drive 'valve' here but 'servo_pump'" in r.stderr
    start = ROOT / "recipes" / "demo-servo-01.start.yaml"  # no fits, so no time
    r = run_cli("trend", good[0], str(start))
    assert r.returncode == 2 and f"{start}: no `created` time" in r.stderr
    r = run_cli("trend")
    assert r.returncode == 2 and "PROFILE" in r.stderr
    with pytest.raises(BadInput, match="no profiles given"):
        T.group([])
    r = run_cli("trend", *good, "--baseline", str(mixed))
    assert r.returncode == 2 and "baseline is drive 'valve'" in r.stderr
    r = run_cli("trend", str(tmp_path / "missing.yaml"))
    assert r.returncode == 2 and "missing.yaml: no such profile" in r.stderr


# --- outputs ----------------------------------------------------------------------------


def test_cli_exit_1_json_junit_and_self_contained_html(run_cli, tmp_path):
    page = tmp_path / "trend" / "fleet.html"
    junit = tmp_path / "trend.xml"
    paths = [str(p) for p in series("aging")[4:9]]  # two months before the onset, three after
    (short,) = T.trend(paths)
    r = run_cli("trend", *paths, "--json", "--html", str(page), "--junit", str(junit))
    assert r.returncode == 1, r.stderr
    out = json.loads(r.stdout)
    (m,) = out["machines"]
    alarms = {a["parameter"]: a for a in m["alarms"]}
    assert {"pump.eta_voln", "friction.d_c"} <= set(alarms) and len(alarms) == len(short.alarms)
    for a in alarms.values():
        assert {"machine", "parameter", "first_profile", "direction", "size", "z"} <= set(a)
    assert alarms["pump.eta_voln"]["size"] < 0 < alarms["friction.d_c"]["size"]
    xml = junit.read_text()
    assert xml.count("<testcase ") == len(short.tracks) + len(short.uncharted)
    assert xml.count("<failure ") == len(short.alarms)
    machine_page = page.with_name("fleet-demo-servo-01.html")
    for p in (page, machine_page):
        text = p.read_text()
        assert not re.search(r"(src|href)=['\"]?(https?:)?//", text)  # nothing from the network
        assert "data:image/png;base64," in text
    assert "href='fleet-demo-servo-01.html'" in page.read_text()
    text = machine_page.read_text()
    assert text.count("<img ") == len(T.outputs._groups(short))
    assert "pump wear or internal leakage" in text and "pump.p_voln" in text


def test_several_machines_are_grouped_by_id(run_cli, tmp_path, stationary):
    other = tmp_path / "press-9"
    other.mkdir()
    paths = []
    for p in series("stationary")[:3]:
        q = other / p.name
        q.write_text(p.read_text().replace("id: demo-servo-01", "id: press-9"))
        paths.append(str(q))
    results = T.trend([str(p) for p in series("aging")[:3]] + paths)
    assert [r.machine for r in results] == ["demo-servo-01", "press-9"]
    assert [len(r.profiles) for r in results] == [2, 2]
    r = run_cli("trend", *[str(p) for p in series("aging")[:3]], *paths, "--html", str(tmp_path / "f.html"))
    assert r.returncode == 0
    assert {p.name for p in tmp_path.glob("f*.html")} == {"f.html", "f-demo-servo-01.html", "f-press-9.html"}
