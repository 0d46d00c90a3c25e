"""The profile's write lock (issue 18): concurrent writers into one profile keep every result.

Writers are real processes, started together: several at once through the write path
(`update_profile`, behind a barrier so that their read-merge-replaces overlap), and three
`imm-ident fit` commands at once into one valve profile.
"""

from __future__ import annotations

import errno
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest

from imm_ident.errors import ProfileError
from imm_ident.profile import read_profile, update_profile, write_profile
from imm_ident.profile import lock as L

ROOT = Path(__file__).resolve().parents[2]
VALVE = ROOT / "datasets" / "demo-valve-01"

# one writer: waits at the barrier, then merges its own polymers, one fits record each
WRITER = r"""
import sys, time
from pathlib import Path
from imm_ident.profile import fits_record, update_profile
path, who, n, barrier = Path(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3]), Path(sys.argv[4])
(barrier / f"ready-{who}").touch()
while not (barrier / "go").exists():
    time.sleep(0.001)
for j in range(n):
    update_profile(path, ("polymers", f"P{who}x{j}"),
                   {"flow_index": {"value": 0.3 + 0.001 * who, "unit": "1", "stderr": 0.01, "source": "fit/flow_index"}},
                   fits_record(subsystem="flow_index", logs=[], metrics={"rmse": 1.0, "nrmse": 0.01, "r2": 0.99, "n_samples": 100 * who + j}))
"""


def start_profile(tmp_path: Path) -> Path:
    p = tmp_path / "machine.yaml"
    shutil.copy(ROOT / "recipes" / "demo-valve-01.start.yaml", p)
    return p


def leftovers(folder: Path, keep: set[str]) -> list[str]:
    return sorted(q.name for q in folder.iterdir() if q.name not in keep)


def test_parallel_writers_keep_every_result(tmp_path: Path):
    prof = start_profile(tmp_path)
    barrier = tmp_path / "barrier"
    barrier.mkdir()
    writers, each = 6, 4
    procs = [subprocess.Popen([sys.executable, "-c", WRITER, str(prof), str(i), str(each), str(barrier)],
                              stderr=subprocess.PIPE, text=True) for i in range(writers)]
    deadline = time.monotonic() + 120
    while len(list(barrier.glob("ready-*"))) < writers and time.monotonic() < deadline:
        time.sleep(0.01)
    (barrier / "go").touch()
    errs = [p.communicate(timeout=300)[1] for p in procs]
    assert [p.returncode for p in procs] == [0] * writers, errs
    data = read_profile(prof)
    assert sorted(data["polymers"]) == sorted(f"P{i}x{j}" for i in range(writers) for j in range(each))
    assert len(data["fits"]) == writers * each
    # every record once, each writer's in its own order
    stamps = [f["metrics"]["n_samples"] for f in data["fits"]]
    assert sorted(stamps) == sorted(100 * i + j for i in range(writers) for j in range(each))
    for i in range(writers):
        assert [s % 100 for s in stamps if s // 100 == i] == list(range(each))
    assert data["constants"] == read_profile(ROOT / "recipes" / "demo-valve-01.start.yaml")["constants"]
    assert leftovers(tmp_path, {"machine.yaml", "barrier"}) == []  # no lock or temp file left


def test_parallel_fit_commands_keep_every_section(tmp_path: Path):
    prof = start_profile(tmp_path)
    sweeps = [str(VALVE / "flow_valve_sweep_1.mcap"), str(VALVE / "flow_valve_sweep_2.mcap")]
    steps = [str(VALVE / "relief_valve_steps_2V.csv"), str(VALVE / "relief_valve_steps_5V.mcap")]
    runs = [["flow-valve", *sweeps], ["relief-valve", *steps], ["friction", *sweeps]]
    env = dict(os.environ, SOURCE_DATE_EPOCH="0")
    procs = [subprocess.Popen([sys.executable, "-m", "imm_ident", "fit", *r, "-p", str(prof)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True) for r in runs]
    errs = [p.communicate(timeout=600)[1] for p in procs]
    assert [p.returncode for p in procs] == [0, 0, 0], errs
    assert all(f"into {prof}" in e for e in errs)
    data = read_profile(prof)
    assert sorted(f["subsystem"] for f in data["fits"]) == ["flow_valve", "friction", "relief_valve"]
    assert data["flow_valve"]["dead_zone_voltage"]["source"] == "fit/flow_valve"
    assert data["flow_valve"]["orifice_coefficient_packing"]["source"] == "default"  # the start profile's, kept
    assert data["relief_valve"]["delay"]["source"] == "fit/relief_valve"
    assert data["friction"]["coulomb_force"]["source"] == "fit/friction"
    assert leftovers(tmp_path, {"machine.yaml"}) == []


HOLDER = r"""
import sys, time
from imm_ident.profile.lock import profile_lock
with profile_lock(sys.argv[1]):
    print("held", flush=True)
    time.sleep(float(sys.argv[2]))
"""


def test_a_held_lock_is_waited_for_then_refused_in_one_line(tmp_path: Path, monkeypatch):
    prof = start_profile(tmp_path)
    before = prof.read_bytes()
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(prof), "30"], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        monkeypatch.setattr(L, "TIMEOUT", 0.3)
        t0 = time.monotonic()
        with pytest.raises(ProfileError, match=r"machine\.yaml: another imm-ident has been writing it for 0\.3 s "
                                               r"\(lock file .*\.machine\.yaml\.lock\); try again"):
            update_profile(prof, ("friction",), {"coulomb_force": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
        assert time.monotonic() - t0 >= 0.3
    finally:
        holder.kill()
        holder.wait()
    assert prof.read_bytes() == before


def test_a_writer_waits_for_the_holder_and_then_merges(tmp_path: Path):
    prof = start_profile(tmp_path)
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(prof), "1.0"], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    t0 = time.monotonic()
    update_profile(prof, ("friction",), {"coulomb_force": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    waited = time.monotonic() - t0
    holder.wait(timeout=60)
    assert waited > 0.2  # it did wait for the holder
    assert read_profile(prof)["friction"]["coulomb_force"]["value"] == 1.0
    assert leftovers(tmp_path, {"machine.yaml"}) == []


def test_a_stale_lock_file_of_a_killed_writer_blocks_nothing(tmp_path: Path):
    prof = start_profile(tmp_path)
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(prof), "60"], stdout=subprocess.PIPE, text=True)
    assert holder.stdout.readline().strip() == "held"
    holder.kill()  # as a crash would: the file stays, the OS drops the lock
    holder.wait()
    stale = tmp_path / ".machine.yaml.lock"
    assert stale.exists() and "safe to delete" in stale.read_text()
    update_profile(prof, ("friction",), {"coulomb_force": {"value": 2.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    assert read_profile(prof)["friction"]["coulomb_force"]["value"] == 2.0
    assert leftovers(tmp_path, {"machine.yaml"}) == []


def test_whole_writes_take_the_lock_too(tmp_path: Path, monkeypatch):
    prof = start_profile(tmp_path)
    data = read_profile(prof)
    holder = subprocess.Popen([sys.executable, "-c", HOLDER, str(prof), "30"], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "held"
        monkeypatch.setattr(L, "TIMEOUT", 0.2)
        with pytest.raises(ProfileError, match="another imm-ident has been writing it"):
            write_profile(prof, data)
    finally:
        holder.kill()
        holder.wait()


def test_a_folder_that_cannot_be_written_says_so_as_before(tmp_path: Path, monkeypatch):
    """The lock file goes beside the profile; a folder refusing it gives the message a
    refused temporary file gave (the tests run as root, which no chmod stops)."""
    prof = start_profile(tmp_path)
    before = prof.read_bytes()
    real_open = os.open

    def refuse(path, flags, mode=0o777, **kw):
        if str(path).endswith(".lock"):
            raise PermissionError(errno.EACCES, "Permission denied", str(path))
        return real_open(path, flags, mode, **kw)

    monkeypatch.setattr(L.os, "open", refuse)
    with pytest.raises(ProfileError, match=r"machine\.yaml: cannot write beside it: Permission denied$"):
        update_profile(prof, ("friction",), {"coulomb_force": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    assert prof.read_bytes() == before


def test_a_read_only_profile_reads_without_the_lock(tmp_path: Path):
    """Readers take no lock: a read-only profile in a folder that holds a lock file of a
    running writer still reads, and its own errors are its own."""
    prof = start_profile(tmp_path)
    prof.chmod(0o444)
    with L.profile_lock(prof):
        assert read_profile(prof)["machine"]["id"] == "demo-valve-01"
    bad = tmp_path / "bad.yaml"
    bad.write_text(prof.read_text().replace("line_volume:", "line_volumes:"))
    bad.chmod(0o444)
    with pytest.raises(ProfileError, match=r"bad\.yaml: line \d+: constants\.line_volumes: unknown key"):
        update_profile(bad, ("friction",), {"coulomb_force": {"value": 1.0, "unit": "N", "stderr": 0.1, "source": "fit/friction"}})
    assert leftovers(tmp_path, {"machine.yaml", "bad.yaml"}) == []


def test_the_lock_of_a_symlinked_profile_is_its_targets(tmp_path: Path):
    prof = start_profile(tmp_path)
    link = tmp_path / "sub"
    link.mkdir()
    (link / "p.yaml").symlink_to(prof)
    assert L.lock_path(link / "p.yaml") == tmp_path / ".machine.yaml.lock"
