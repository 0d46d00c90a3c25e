"""The atomic profile write (imm_ident/profile/writing.py) and its lock, on small inputs.

`atomic_write` writes beside the file, fsyncs and renames over it: a failure at any step
leaves the old file byte for byte and no temporary file behind. The lock is held around
the whole read-merge-replace of `update_profile`, so writers at the same time each keep
their result. A folder that cannot be written is a one-line error naming the file (the
tests run as root, which no chmod stops: the refusal comes from the OS calls)."""

from __future__ import annotations

import errno
import os
import threading
import time
from pathlib import Path

import pytest

from imm_ident.errors import ProfileError
from imm_ident.profile import lock as L
from imm_ident.profile import fits_record, read_profile, update_profile, write_profile
from imm_ident.profile import writing as W

OLD = "schema: imm-ident/profile/1\n# the old text, with a comment and odd spacing:   \nmachine: {id: m1, drive: servo_pump}\n"
NEW = "a new text\n" * 2000  # several buffers: a write torn half-way is visible


def left_in(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


@pytest.fixture
def old_file(tmp_path: Path) -> Path:
    p = tmp_path / "m.yaml"
    p.write_bytes(OLD.encode())
    p.chmod(0o640)
    return p


def test_the_new_text_replaces_the_old_with_its_mode_and_nothing_beside_it(old_file: Path):
    W.atomic_write(old_file, NEW)
    assert old_file.read_bytes() == NEW.encode()
    assert old_file.stat().st_mode & 0o777 == 0o640
    assert left_in(old_file.parent) == ["m.yaml"]


def test_a_new_file_gets_the_umask_mode(tmp_path: Path):
    old = os.umask(0o027)
    try:
        W.atomic_write(tmp_path / "n.yaml", NEW)
    finally:
        os.umask(old)
    assert (tmp_path / "n.yaml").stat().st_mode & 0o777 == 0o640  # 0o666 & ~0o027, not mkstemp's 0o600


def test_through_a_symlink_the_target_is_replaced_and_the_link_kept(old_file: Path):
    link = old_file.parent / "link.yaml"
    link.symlink_to(old_file.name)
    W.atomic_write(link, NEW)
    assert link.is_symlink() and os.readlink(link) == "m.yaml"
    assert old_file.read_bytes() == NEW.encode()
    assert left_in(old_file.parent) == ["link.yaml", "m.yaml"]


class Torn(Exception):
    pass


def _fail_in_write(monkeypatch):
    """The temporary file's write stops half-way (a full disk, say)."""
    real = os.fdopen

    class Half:
        def __init__(self, f):
            self.f = f

        def __enter__(self):
            return self

        def __exit__(self, *exc):
            self.f.close()

        def write(self, text):
            self.f.write(text[: len(text) // 2])
            self.f.flush()
            raise Torn("no space left on device")

    monkeypatch.setattr(W.os, "fdopen", lambda *a, **k: Half(real(*a, **k)))


def _fail_at(name: str, exc: BaseException):
    def install(monkeypatch):
        def fail(*a, **k):
            raise exc

        monkeypatch.setattr(W.os, name, fail)

    return install


@pytest.mark.parametrize("failure", [
    pytest.param(_fail_in_write, id="write"),
    pytest.param(_fail_at("fsync", Torn("I/O error")), id="fsync"),
    pytest.param(_fail_at("chmod", Torn("operation not permitted")), id="chmod"),
    pytest.param(_fail_at("replace", Torn("device busy")), id="rename"),
    pytest.param(_fail_at("replace", KeyboardInterrupt()), id="interrupt"),
])
def test_a_failure_mid_write_leaves_the_old_file_byte_for_byte(old_file: Path, monkeypatch, failure):
    stat_before = old_file.stat()
    failure(monkeypatch)
    with pytest.raises((Torn, KeyboardInterrupt)):
        W.atomic_write(old_file, NEW)
    monkeypatch.undo()
    assert old_file.read_bytes() == OLD.encode()
    assert old_file.stat().st_ino == stat_before.st_ino  # the very file, not a copy renamed back
    assert left_in(old_file.parent) == ["m.yaml"]  # the temporary file is removed


def _profile(tmp_path: Path) -> Path:
    p = tmp_path / "m.yaml"
    write_profile(p, {"schema": "imm-ident/profile/1", "machine": {"id": "m1", "drive": "servo_pump"}})
    return p


UNITS = {"d_v": "N s/m", "d_q": "N s^2/m^2", "d_c": "N", "v_t0": "m/s"}
KEYS = tuple(UNITS)
METRICS = {"rmse": 1.0, "nrmse": 0.01, "r2": 0.99, "n_samples": 100}


def test_concurrent_writers_each_keep_their_result(tmp_path: Path, monkeypatch):
    """Four writers, each its own key of one section, each several times; every read is
    slowed down so that, without the lock around the read-merge-replace, a writer would
    rename a merge over another's and lose it."""
    prof = _profile(tmp_path)
    real_read = W._read_text

    def slow_read(path):
        text = real_read(path)
        time.sleep(0.01)
        return text

    monkeypatch.setattr(W, "_read_text", slow_read)
    rounds = 5
    start = threading.Barrier(len(KEYS))
    errors: list[BaseException] = []

    def writer(i: int, key: str) -> None:
        try:
            start.wait()
            for r in range(rounds):
                rec = fits_record(subsystem="friction", logs=[], method=f"{key} round {r}", metrics=METRICS)
                update_profile(prof, ("friction",), {key: {"value": float(100 * i + r), "unit": UNITS[key]}}, rec)
        except BaseException as exc:  # noqa: BLE001 - reported below
            errors.append(exc)

    threads = [threading.Thread(target=writer, args=(i, k)) for i, k in enumerate(KEYS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    assert not errors, errors
    got = read_profile(prof)
    assert {k: got["friction"][k]["value"] for k in KEYS} == {k: float(100 * i + rounds - 1) for i, k in enumerate(KEYS)}
    methods = sorted(f["method"] for f in got["fits"])
    assert methods == sorted(f"{k} round {r}" for k in KEYS for r in range(rounds))  # no record lost either
    assert left_in(tmp_path) == ["m.yaml"]  # neither temporary files nor the lock file stay


def test_the_lock_is_held_from_the_read_to_the_rename(tmp_path: Path, monkeypatch):
    """While update_profile reads and while it renames, another taker of the lock waits."""
    prof = _profile(tmp_path)
    seen: list[str] = []

    def try_the_lock(when):
        try:
            with L.profile_lock(prof, timeout=0.05):
                seen.append(f"{when}: free")
        except ProfileError as exc:
            seen.append(f"{when}: held")
            assert "\n" not in str(exc) and "m.yaml" in str(exc) and "another imm-ident" in str(exc)

    real_read, real_replace = W._read_text, W.os.replace

    def reading(path):
        try_the_lock("read")
        return real_read(path)

    def renaming(src, dst):
        try_the_lock("rename")
        return real_replace(src, dst)

    monkeypatch.setattr(W, "_read_text", reading)
    monkeypatch.setattr(W.os, "replace", renaming)
    update_profile(prof, ("friction",), {"d_c": {"value": 1.0, "unit": "N"}})
    assert seen == ["read: held", "rename: held"]
    monkeypatch.undo()
    try_the_lock("after")
    assert seen[-1] == "after: free"
    assert left_in(tmp_path) == ["m.yaml"]


def _refuse_beside(monkeypatch, err: int, *, what: str):
    """The folder refuses new files: the lock file's open, or the temporary file."""
    real_open, real_mkstemp = os.open, W.tempfile.mkstemp

    def open_(path, flags, mode=0o777, **kw):
        if what == "lock" and flags & os.O_CREAT:
            raise OSError(err, os.strerror(err), str(path))
        return real_open(path, flags, mode, **kw)

    def mkstemp(*a, **k):
        raise OSError(err, os.strerror(err))

    monkeypatch.setattr(L.os, "open", open_)
    if what == "temp":
        monkeypatch.setattr(W.tempfile, "mkstemp", mkstemp)


@pytest.mark.parametrize("what", ["lock", "temp"])
@pytest.mark.parametrize("err", [errno.EROFS, errno.EACCES])
def test_a_folder_that_cannot_be_written_is_one_line_naming_the_file(tmp_path: Path, monkeypatch, err, what):
    prof = _profile(tmp_path)
    before = prof.read_bytes()
    _refuse_beside(monkeypatch, err, what=what)
    with pytest.raises(ProfileError) as got:
        update_profile(prof, ("friction",), {"d_c": {"value": 1.0, "unit": "N"}})
    monkeypatch.undo()
    assert str(got.value) == f"{prof}: cannot write beside it: {os.strerror(err)}"
    assert prof.read_bytes() == before
    assert left_in(tmp_path) == ["m.yaml"]


def test_the_command_line_says_it_in_one_line_with_exit_2(tmp_path: Path, monkeypatch, cli):
    """`imm-ident init -o` into a read-only folder: exit 2, one line on stderr, no file."""
    out = tmp_path / "new.yaml"
    _refuse_beside(monkeypatch, errno.EROFS, what="lock")
    r = cli("init", "--drive", "valve", "-o", out)
    assert r.returncode == 2
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and str(out) in lines[0] and "Read-only file system" in lines[0], r.stderr
    assert left_in(tmp_path) == []


def test_more_sections_are_written_in_the_same_write(tmp_path: Path):
    """One fit that writes two sections (the pump and the oil it fitted with eta_vol):
    both are there after one write, and when the second is invalid neither is."""
    prof = _profile(tmp_path)
    log = tmp_path / "a.mcap"
    log.write_bytes(b"log")
    pump = {"eta_voln": {"value": 0.93, "unit": "1", "stderr": 0.001, "source": "fit/pump"}}
    oil = {"supply_line": {"beta0": {"value": 6e8, "unit": "Pa", "stderr": 1e6, "source": "fit/pump"}}}
    update_profile(prof, ("pump",), pump, fits_record(subsystem="pump", logs=[log], method="m", metrics=METRICS), more=[(("oil",), oil)])
    got = read_profile(prof)
    assert got["pump"]["eta_voln"]["value"] == 0.93
    assert got["oil"]["supply_line"]["beta0"]["value"] == 6e8
    assert len(got["fits"]) == 1
    before = prof.read_bytes()
    bad = {"supply_line": {"beta0": {"value": 6e8, "unit": "m", "stderr": 1e6, "source": "fit/pump"}}}  # a wrong unit
    with pytest.raises(ProfileError):
        update_profile(prof, ("pump",), {"eta_voln": {"value": 0.5, "unit": "1", "stderr": 0.1, "source": "fit/pump"}}, more=[(("oil",), bad)])
    assert prof.read_bytes() == before
    assert left_in(tmp_path) == ["a.mcap", "m.yaml"]
