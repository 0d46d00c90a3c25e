"""`calibrate` batches on Dask distributed (issue 17): a LocalCluster started in the test,
and one real scheduler with two workers started as subprocesses."""

from __future__ import annotations

import json
import os
import re
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

distributed = pytest.importorskip("distributed")

from imm_ident import calibration  # noqa: E402
from imm_ident.batch import calibrate_many, run_record_path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
VALVE = ROOT / "datasets" / "demo-valve-01"

# a quick recipe of the bundled valve machine: the flow valve and the friction from one
# sweep (well under a second of fitting), no validation, no truth
RECIPE = """\
machine: {{id: {id}, drive: valve}}
constants: {constants}
fit:
  flow-valve: [{log}]
  friction: [{log}]
output: out/{id}.yaml
"""


def recipe(tmp: Path, mid: str, log: Path | None = None) -> Path:
    """A recipe for machine `mid` on a copy of a bundled sweep (its own file, so that a
    test may change it)."""
    d = tmp / mid
    d.mkdir(parents=True, exist_ok=True)
    if log is None:
        log = d / "sweep.mcap"
        shutil.copyfile(VALVE / "flow_valve_sweep_3.mcap", log)
    text = (ROOT / "recipes" / "demo-valve-01.start.yaml").read_text().replace("demo-valve-01", mid)
    (d / "start.yaml").write_text(text)
    p = d / "recipe.yaml"
    p.write_text(RECIPE.format(id=mid, constants="start.yaml", log=log.name))
    return p


@pytest.fixture(scope="module")
def cluster():
    """A LocalCluster of two single-threaded worker processes, for the module's tests."""
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        yield c


def test_two_machines_on_a_local_cluster_are_keyed_by_machine_and_warmed_once_per_worker(tmp_path, cluster, capfd):
    recipes = [str(recipe(tmp_path, m)) for m in ("press-1", "press-2")]
    results = calibrate_many(recipes, scheduler=cluster.scheduler_address, plots=False)
    assert [r.machine for r in results] == ["press-1", "press-2"]  # the given order
    assert all(r.code == 0 and r.outcome is not None and not r.resumed for r in results)
    for r in results:
        profile = tmp_path / r.machine / "out" / f"{r.machine}.yaml"
        assert profile.is_file()
        rec = json.loads(run_record_path(profile).read_text())
        assert rec["machine"] == r.machine and rec["summary"]["passed"]
        # the profile's fits records hold the sha256 the run record keys the log by
        log = str((tmp_path / r.machine / "sweep.mcap").resolve())
        assert rec["inputs"][log] in profile.read_text()
    err = capfd.readouterr().err
    assert re.search(r"\[1/2\] press-\d: PASS", err) and re.search(r"\[2/2\] press-\d: PASS", err)
    with distributed.Client(cluster.scheduler_address) as client:
        warmed = client.run(lambda dask_worker: getattr(dask_worker, "imm_ident_warmed", None))
        counts = client.run(lambda: __import__("imm_ident.fleet").fleet.WARMUPS)
    assert len(warmed) == 2 and all(w for w in warmed.values())
    assert all(n == 1 for n in counts.values())  # once per worker, though the batch ran twice on it


def test_resume_skips_an_up_to_date_machine_and_reruns_one_whose_log_changed(tmp_path, cluster, capfd):
    recipes = [str(recipe(tmp_path, m)) for m in ("press-1", "press-2")]
    first = calibrate_many(recipes, scheduler=cluster.scheduler_address, plots=False)
    assert [r.code for r in first] == [0, 0]
    before = (tmp_path / "press-1" / "out" / "press-1.yaml").stat().st_mtime_ns
    # press-2's log is re-recorded (another file with the same name): it must run again
    shutil.copyfile(VALVE / "flow_valve_sweep_1.mcap", tmp_path / "press-2" / "sweep.mcap")
    capfd.readouterr()
    again = calibrate_many(recipes, scheduler=cluster.scheduler_address, plots=False, resume=True)
    assert [r.resumed for r in again] == [True, False]
    assert again[0].code == 0 and again[0].record["summary"]["passed"]
    assert [c.name for c in again[0].cases()] == [c.name for c in first[0].cases()]
    assert (tmp_path / "press-1" / "out" / "press-1.yaml").stat().st_mtime_ns == before
    assert "press-1: skipped, profile up to date" in capfd.readouterr().err
    # a profile changed by hand is not up to date either
    p1 = tmp_path / "press-1" / "out" / "press-1.yaml"
    p1.write_text(p1.read_text() + "# edited\n")
    third = calibrate_many(recipes[:1], plots=False, resume=True)
    assert not third[0].resumed and third[0].code == 0


def test_a_bad_recipe_and_a_failing_fit_fail_their_machine_not_the_batch(tmp_path, cluster):
    good = recipe(tmp_path, "press-1")
    broken = recipe(tmp_path, "press-2")
    (broken.parent / "sweep.mcap").write_bytes(b"not an mcap file")
    typo = good.parent / "typo.yaml"
    typo.write_text(good.read_text().replace("friction:", "frictionn:"))
    results = calibrate_many([str(good), str(broken), str(typo)], scheduler=cluster.scheduler_address, plots=False)
    assert results[0].code == 0
    assert results[1].code == 1 and not results[1].outcome.passed  # the fits failed: exit 1, machine only
    assert "fit flow-valve" in {c.name for c in results[1].cases() if c.failure}
    assert results[2].code == 2 and "unknown fitter 'frictionn'" in results[2].error
    assert not (broken.parent / "out" / "press-2.yaml").exists()


def test_two_recipes_writing_one_profile_are_refused_before_anything_runs(tmp_path):
    a = recipe(tmp_path, "press-1")
    b = tmp_path / "press-1" / "copy.yaml"
    b.write_text(a.read_text())
    with pytest.raises(calibration.BadInput, match="same profile"):
        calibrate_many([str(a), str(b)], plots=False)
    assert not (tmp_path / "press-1" / "out").exists()


def test_a_task_that_raises_is_retried_then_reported_as_its_machines_failure(tmp_path, monkeypatch):
    """Workers in this process (threads), so that the test can make a task raise."""
    real = calibration.calibrate_recipe
    calls: dict[str, int] = {}

    def flaky(path, **kw):
        mid = Path(path).parent.name
        calls[mid] = calls.get(mid, 0) + 1
        if mid == "press-1" and calls[mid] == 1:
            raise RuntimeError("worker lost its file system")  # once: the retry succeeds
        if mid == "press-2":
            raise RuntimeError("always broken")
        return real(path, **kw)

    monkeypatch.setattr(calibration, "calibrate_recipe", flaky)
    recipes = [str(recipe(tmp_path, m)) for m in ("press-1", "press-2")]
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None) as c:
        results = calibrate_many(recipes, scheduler=c.scheduler_address, plots=False, retries=1)
    assert calls == {"press-1": 2, "press-2": 2}
    assert results[0].code == 0 and results[0].outcome.passed
    assert results[1].code == 1 and results[1].outcome is None
    assert "internal error (2 attempts): RuntimeError: always broken" in results[1].error
    # the same without a cluster: the same retries, the same result
    calls.clear()
    serial = calibrate_many(recipes, plots=False, retries=0)
    assert calls == {"press-1": 1, "press-2": 1}
    assert [r.code for r in serial] == [1, 1]
    assert "internal error (1 attempt): RuntimeError: worker lost" in serial[0].error


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_calibrate_through_a_real_scheduler_and_two_workers(tmp_path):
    """`dask scheduler` and two `dask worker ADDRESS` as subprocesses on 127.0.0.1, and
    `imm-ident calibrate --scheduler` as a subprocess too."""
    dask = Path(sys.executable).with_name("dask")
    if not dask.is_file():
        dask = shutil.which("dask")
    assert dask, "the dask command line (installed with distributed) is missing"
    port = _free_port()
    address = f"tcp://127.0.0.1:{port}"
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    procs = [subprocess.Popen([str(dask), "scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)]
    try:
        for i in range(2):
            procs.append(subprocess.Popen([str(dask), "worker", address, "--nthreads", "1", "--host", "127.0.0.1",
                                           "--no-dashboard", "--name", f"w{i}"],
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env))
        with distributed.Client(address, timeout=60) as client:
            client.wait_for_workers(2, timeout=120)
        recipes = [str(recipe(tmp_path, m)) for m in ("press-1", "press-2")]
        junit = tmp_path / "junit.xml"
        r = subprocess.run([sys.executable, "-m", "imm_ident", "calibrate", *recipes, "--scheduler", address, "--no-plots",
                            "--junit", str(junit)], capture_output=True, text=True, timeout=600, env=env)
        assert r.returncode == 0, r.stderr
        assert "press-1: PASS" in r.stdout and "press-2: PASS" in r.stdout
        assert re.search(r"\[2/2\] press-\d: PASS", r.stderr)
        assert junit.read_text().count("<testsuite ") == 2
        for m in ("press-1", "press-2"):
            assert (tmp_path / m / "out" / f"{m}.yaml").is_file()
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()


def test_an_unreachable_scheduler_is_exit_2_and_writes_nothing(tmp_path):
    rp = recipe(tmp_path, "press-1")
    t0 = time.monotonic()
    r = subprocess.run([sys.executable, "-m", "imm_ident", "calibrate", str(rp), "--scheduler", f"tcp://127.0.0.1:{_free_port()}"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:" in r.stderr
    assert "Traceback" not in r.stderr
    assert not (tmp_path / "press-1" / "out").exists()
    assert time.monotonic() - t0 < 110


def test_jobs_and_scheduler_together_are_refused(tmp_path):
    rp = recipe(tmp_path, "press-1")
    r = subprocess.run([sys.executable, "-m", "imm_ident", "calibrate", str(rp), "--jobs", "2", "--scheduler", "tcp://127.0.0.1:1"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 2 and "give one of them" in r.stderr
