"""The flow-index fitter (imm_ident.fitters.flow_index): simulate -> fit -> recover (issue
8 tolerances).

Synthetic injections of two molds at two speeds each (tests/helpers/injection.py: the
paper's (21), (23)-(25) with a prescribed velocity and packing pressure, seeded sensor
noise), with and without the melt sensor, and the bundled injections of
datasets/demo-servo-01 (made by the project's own simulator), through the fitter and
the command.
"""

from __future__ import annotations

import pytest

from imm_ident.errors import FitFailed, ProfileError
from imm_ident.fitters.flow_index import FlowIndexFitter

from tests.helpers.injection import injection_log, truth_profile, with_profile_gaps
from tests.helpers.process_logs import DATASET, bundled, logs, needs_dataset


@pytest.mark.parametrize("kind, tol", [("sensor", 0.02), ("nosensor", 0.04)])
def test_flow_index_recovers_n_from_two_molds_two_speeds(kind, tol):
    all_logs = list(logs("A", (0.04, 0.12), kind)) + list(logs("B", (0.05, 0.10), kind))
    res = FlowIndexFitter().fit(all_logs, truth_profile())
    n = res.params["flow_index"]
    assert res.section == ("polymers", "PP")
    assert abs(n.value - 0.35) < tol
    assert n.stderr is not None and 0 < n.stderr < tol
    assert res.metrics["n_bins"] >= 10


def test_flow_index_single_speed_refuses():
    with pytest.raises(FitFailed, match="two or more different speeds"):
        FlowIndexFitter().fit(list(logs("A", (0.04,), "sensor")), truth_profile())
    # two logs at the same speed are one speed too
    prof = truth_profile()
    same = [injection_log(prof, "A", 0.06, seed=s) for s in (1, 2)]
    with pytest.raises(FitFailed, match="two or more different speeds"):
        FlowIndexFitter().fit(same, prof)


def test_flow_index_missing_bulk_modulus_names_key_and_command():
    prof = with_profile_gaps(truth_profile(), "polymers.PP.bulk_modulus")
    with pytest.raises(ProfileError, match=r"polymers\.PP\.bulk_modulus.*imm-ident fit bulk-modulus"):
        FlowIndexFitter().fit(list(logs("A", (0.04,), "sensor")), prof)


# --------------------------------------------------------------------------------------
# the bundled dataset (datasets/demo-servo-01, made by the project's own simulator)
# --------------------------------------------------------------------------------------


@needs_dataset
def test_bundled_flow_index_cli(run_cli, tmp_path):
    import shutil

    prof = tmp_path / "profile.yaml"
    shutil.copy(DATASET / "truth.yaml", prof)
    r = run_cli("fit", "flow-index", *map(str, sorted(DATASET.glob("injection_A_*.mcap"))), "-p", str(prof), "--json", "--dry")
    assert r.returncode == 0, r.stderr
    import json

    out = json.loads(r.stdout)
    assert abs(out["params"]["flow_index"]["value"] - 0.35) < 0.02
    # a single speed: refused, exit 1, profile untouched
    before = prof.read_bytes()
    r = run_cli("fit", "flow-index", str(DATASET / "injection_A_slow.mcap"), "-p", str(prof))
    assert r.returncode == 1
    assert "two or more different speeds" in r.stderr
    assert "Traceback" not in r.stderr
    assert prof.read_bytes() == before


@needs_dataset
@pytest.mark.parametrize("drop_melt, tol", [(False, 0.02), (True, 0.04)])
def test_bundled_flow_index_both_molds(drop_melt, tol):
    """Molds A and B (B's fast log is the vendor CSV through its map), each and together."""
    from imm_ident.profile import read_profile

    prof = read_profile(DATASET / "truth.yaml")
    n_true = prof["polymers"]["PP"]["flow_index"]["value"]
    lg_a, lg_b = bundled("A", drop_melt=drop_melt), bundled("B", drop_melt=drop_melt)
    for lgs in (lg_a, lg_b, lg_a + lg_b):
        e = FlowIndexFitter().fit(lgs, prof).params["flow_index"]
        assert abs(e.value - n_true) < tol
        assert e.stderr is not None and e.stderr < tol / 2
