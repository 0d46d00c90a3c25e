"""Fits that hold on a machine they were not built on, or refuse (issue 19).

The machine at the top of issue 19 (tests/helpers/reference_machines.py): a larger servo machine
with three dry runs at 250, 500 and 1000 Hz, another controller tuning, 0.15 s
standstills, and a +1 bar zero error on one log's cylinder-pressure transducer. Before
issue 19 `fit friction` gave d_c = 5202 N (r2 = -14.7) and wrote it. Tolerances are the
bundled recipe's (recipes/demo-servo-01.yaml: d_c 3 %, d_v 3 %, d_q 10 %, v_t0 10 %,
eta_voln 0.005).
"""

from __future__ import annotations

import copy
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import reference_machines as rm
from imm_ident.fitters.base import get_fitter

TOL = {"d_c": 0.03, "d_v": 0.03, "d_q": 0.10, "v_t0": 0.10}


@pytest.fixture(scope="module")
def machine():
    return rm.large_servo_machine()


@pytest.fixture(scope="module")
def dry(machine):
    return rm.dry_runs(machine)


@pytest.fixture(scope="module")
def dry_no_rest(machine):
    """The same runs without a standstill: no log shows its zero."""
    return rm.dry_runs(machine, tuple(replace(r, rest=0.0) for r in rm.ISSUE_19))


def truth(machine, key):
    return machine["friction"][key]["value"]


def test_friction_on_the_issue_machine_is_within_tolerance(machine, dry):
    res = get_fitter("friction").fit(dry, machine)
    assert res.ok, res.failure
    for k, tol in TOL.items():
        e = res.params[k]
        assert abs(e.value / truth(machine, k) - 1.0) < tol, (k, e.value)
        assert e.stderr is not None and abs(e.value - truth(machine, k)) < 3.0 * e.stderr + 1e-3 * abs(truth(machine, k)), (k, e.value, e.stderr)
    assert res.metrics["r2"] > 0.9
    # the offset log is named with its zero, and corrected with it
    (w,) = [w for w in res.warnings if "zero reads" in w]
    assert w.startswith("dry_500Hz_offset.mcap: the cylinder_pressure zero reads +")
    reading = float(w.split("zero reads ")[1].split(" ")[0])
    assert abs(reading - 1.0) < 0.05  # bar
    assert not any("no log has a zero-flow stretch" in w for w in res.warnings)
    assert all(c.passed for c in res.checks) and "[[Checks]]" in res.report()


def test_friction_without_standstills_refuses_rather_than_write_wrong(machine, dry_no_rest):
    """No log shows its zero, one log's zero is 1 bar off: 1800 N between the logs that
    nothing in the fit can take. The fit says so and is not ok."""
    res = get_fitter("friction").fit(dry_no_rest, machine)
    assert not res.ok
    assert res.failure and "\n" not in res.failure
    # the two logs without the offset alone are consistent: they fit, within tolerance
    ok = get_fitter("friction").fit([dry_no_rest[0], dry_no_rest[2]], machine)
    assert ok.ok, ok.failure
    for k in ("d_c", "v_t0"):
        assert abs(ok.params[k].value / truth(machine, k) - 1.0) < TOL[k]


def test_friction_takes_a_zero_from_the_speeds_the_logs_share(machine):
    """The offset log without its standstill: its zero comes from its plateaus against the
    other logs' at the speeds they share, named in a warning, and the fit holds."""
    runs = (rm.ISSUE_19[0], replace(rm.ISSUE_19[1], rest=0.0), rm.ISSUE_19[2])
    res = get_fitter("friction").fit(rm.dry_runs(machine, runs), machine)
    assert res.ok, res.failure
    (w,) = [w for w in res.warnings if "speeds it shares" in w]
    assert w.startswith("dry_500Hz_offset.mcap: no standstill")
    zero = float(w.split("shares with them: ")[1].split(" ")[0])
    err = float(w.split("+/- ")[1].split(" ")[0])
    assert abs(zero - 1.0) < max(3 * err, 0.02)  # bar
    for k, tol in TOL.items():
        assert abs(res.params[k].value / truth(machine, k) - 1.0) < tol, (k, res.params[k].value)


def test_fit_cli_writes_right_values_or_exits_1_with_the_profile_untouched(run_cli, machine, dry, dry_no_rest, tmp_path):
    from imm_ident.profile import read_profile

    start = copy.deepcopy(machine)
    start.pop("friction")
    good = rm.write_logs(dry, tmp_path / "good")
    bad = rm.write_logs(dry_no_rest, tmp_path / "bad")
    prof = rm.write_profile(start, tmp_path / "machine.yaml")
    before = prof.read_bytes()
    r = run_cli("fit", "friction", *bad, "-p", prof)
    assert r.returncode == 1, r.stderr
    err = [ln for ln in r.stderr.splitlines() if ln.startswith("error:")]
    assert len(err) == 1 and "friction fit refused (" in err[0] and "left as it was" in err[0]
    assert prof.read_bytes() == before
    r = run_cli("fit", "friction", *good, "-p", prof)
    assert r.returncode == 0, r.stderr
    fr = read_profile(prof)["friction"]
    for k, tol in TOL.items():
        assert abs(fr[k]["value"] / truth(machine, k) - 1.0) < tol, (k, fr[k])


def test_oil_and_pump_on_the_issue_machine(machine, dry):
    """The recipe's order: pump (dry runs and cushions, the oil fitted alongside), the oil
    from the dry runs, the pump again. The supply line's beta1 came out 2.4-3.4 against 4
    when the pump speed, logged at half the base rate, was put on the grid by straight
    lines (a gain error on the pressure loop's oscillation)."""
    cush = rm.cushions(machine)
    prof = copy.deepcopy(machine)
    for k in ("eta_vol0", "eta_voln", "dead_time", "inertia", "d_c_mot", "d_v_mot", "eta_hm"):
        prof["pump"].pop(k, None)
    prof["oil"].pop("supply_line")

    def put(r):
        node = prof
        for k in r.section:
            node = node.setdefault(k, {})
        node.update(copy.deepcopy(r.section_values()))

    r = get_fitter("pump").fit(dry + cush, prof)
    assert r.ok, r.failure
    put(r)
    oil = get_fitter("bulk-modulus").fit(dry, prof)
    assert oil.ok, oil.failure
    b1 = oil.nested_params()["supply_line.beta1"]
    true_b1 = machine["oil"]["supply_line"]["beta1"]["value"]
    assert abs(b1["value"] - true_b1) < 3 * b1["stderr"] and abs(b1["value"] / true_b1 - 1) < 0.25, b1
    put(oil)
    r = get_fitter("pump").fit(dry + cush, prof)
    assert r.ok, r.failure
    assert abs(r.params["eta_voln"].value - machine["pump"]["eta_voln"]["value"]) < 0.005


def test_slow_channel_put_on_the_grid_by_a_cubic():
    """A 9 Hz oscillation logged at 125 Hz beside a 250 Hz base: a straight line between
    the samples loses 1.7 % of its amplitude, the cubic spline none that matters."""
    import pandas as pd

    from imm_ident.fitters.friction import slow_channels_cubic
    from imm_ident.logs.model import Channel

    w = 2 * math.pi * 9.0
    ts = np.arange(0, 2.0, 1 / 125)
    ch = Channel("pump_speed", ts, 20 * np.sin(w * ts))
    t = np.arange(0, 1.99, 1 / 250)
    df = pd.DataFrame({"pump_speed": np.interp(t, ts, ch.values)}, index=pd.Index(t))
    lin = np.abs(df["pump_speed"].to_numpy() - 20 * np.sin(w * t)).max()
    slow_channels_cubic(df, {"pump_speed": ch}, 250.0)
    cub = np.abs(df["pump_speed"].to_numpy() - 20 * np.sin(w * t)).max()
    assert lin > 0.2 and cub < 0.05 * lin


def test_bulk_modulus_without_v_t0_uses_its_default_and_widens_its_errors(run_cli, tmp_path):
    """The melt cushions without a melt sensor take the melt pressure from the force
    balance (1), which needs friction.v_t0. A friction fit that left it out does not block
    `fit bulk-modulus`: the sourced default is used, said, and its range widens the errors."""
    from imm_ident.logs import read_log, write_log
    from imm_ident.profile import read_profile

    root = Path(__file__).resolve().parents[2] / "datasets" / "demo-servo-01"
    logs = []
    for name in ("melt_cushion_small.mcap", "melt_cushion_large.mcap"):
        lg = read_log(root / name)
        lg.channels.pop("melt_pressure")
        logs.append(write_log(tmp_path / name, lg))
    prof = read_profile(root / "truth.yaml")
    res_full = get_fitter("bulk-modulus").fit([read_log(p) for p in logs], prof)
    del prof["friction"]["v_t0"]
    path = rm.write_profile(prof, tmp_path / "no_vt0.yaml")
    r = run_cli("fit", "bulk-modulus", *logs, "-p", path, "--json")
    assert r.returncode == 0, r.stderr
    import json

    out = json.loads(r.stdout)
    assert any("friction.v_t0 is not in the profile" in w and "default" in w and "machine-ranges.md" in w for w in out["warnings"])
    b0 = read_profile(path)["polymers"]["PP"]["bulk_modulus"]["beta0"]
    full = res_full.nested_params()["bulk_modulus.beta0"]
    true_b0 = read_profile(root / "truth.yaml")["polymers"]["PP"]["bulk_modulus"]["beta0"]["value"]
    assert b0["stderr"] > full["stderr"]  # the default's range is in the error
    assert abs(b0["value"] - true_b0) < 3 * b0["stderr"]


def test_defaults_agree_with_the_schema():
    """Every default names a parameter of the schema's glossary, in its unit and range;
    one that does not is refused by name."""
    from imm_ident.errors import ProfileError
    from imm_ident.fitters.core.upstream import Default, check_default, defaults

    assert set(defaults()) >= {"friction.v_t0", "oil.density"}
    with pytest.raises(ProfileError, match="friction.v_t0"):
        check_default(Default("friction.v_t0", 5.0, "mm/s", 1.0, 10.0, "wrong unit"))
    with pytest.raises(ProfileError, match="no parameter"):
        check_default(Default("friction.v_t1", 0.005, "m/s", 0.001, 0.01, "no such key"))
    with pytest.raises(ProfileError, match="outside its range"):
        check_default(Default("friction.v_t0", 0.05, "m/s", 0.001, 0.01, "value outside"))


def test_flow_valve_dead_zone_between_coarse_levels_says_so():
    """Levels 0.5 V apart bracket the 1.71 V dead zone between 1.5 V (no flow) and 2.0 V
    (flow): the stated error is at least the bracket's, 0.5 / sqrt(12) V."""
    from tests.helpers.valve_logs import measured, truth as valve_truth

    volts = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 6.0, 7.0, 8.0, 8.5, 9.0, 9.5, 10.0]
    log = measured("flow_valve_sweep", 1000.0, "none", voltages=volts)
    res = get_fitter("flow-valve").fit([log], valve_truth())
    dz = res.params["dead_zone_voltage"]
    assert dz.stderr >= 0.5 / math.sqrt(12) - 1e-12
    assert "1.5 V (no flow)" in dz.note and "2 V (flow)" in dz.note
    assert abs(dz.value - valve_truth()["flow_valve"]["dead_zone_voltage"]["value"]) < 2 * dz.stderr
    sat = res.params["saturation_voltage"]
    assert sat.stderr is not None and sat.stderr >= 0.5 / math.sqrt(12) - 1e-12 and "bracketed" in sat.note


def test_packing_parameter_at_the_edge_of_its_range():
    from imm_ident.fitters.filling import at_edge

    assert at_edge(1.0e-3, 1e-3, 1.0, log=True) and at_edge(1.05e-3, 1e-3, 1.0, log=True)
    assert at_edge(4.9, 5e-3, 5.0, log=True) and not at_edge(0.05, 1e-3, 1.0, log=True)
    assert at_edge(9.95, -10.0, 10.0, log=False) and not at_edge(0.0, -10.0, 10.0, log=False)
