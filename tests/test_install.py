"""A non-editable install into a read-only site-packages, run by another user (issue 14).

The package is built as a wheel (no build isolation: offline, with this environment's
setuptools) and installed into a fresh venv whose dependencies come from this
environment's site-packages; the venv is then made read-only and user `nobody` runs a
simulation from another directory. numba cannot write beside the installed kernels, so
it must compile once into the user's cache and load from there on the next run; a run
that cannot use or write the cache fails here. Where no place is writable at all, the
simulation must still run and say why it compiles again.

Switching user needs root (as in CI) and `setpriv`; elsewhere the test is skipped, unless
IMM_IDENT_REQUIRE_OTHER_USER=1 (set by .ci/run), which turns the skip into a failure.
"""

from __future__ import annotations

import os
import shutil
import stat
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
VALVE = ROOT / "examples" / "demo-valve-01.yaml"
NOBODY = 65534  # uid and gid of nobody / nogroup (Debian, Ubuntu, Alpine, Fedora)

pytestmark = pytest.mark.slow


def _cannot(why: str) -> None:
    if os.environ.get("IMM_IDENT_REQUIRE_OTHER_USER") == "1":
        pytest.fail(f"cannot run the install test as another user: {why}")
    pytest.skip(f"cannot run as another user: {why}")


def as_nobody(cmd: list[str], *, env: dict[str, str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups", *cmd],
                          capture_output=True, text=True, env=env, cwd=cwd)


def interpreter_for_nobody(env: dict[str, str], cwd: Path) -> str:
    """A Python of this version that user nobody can run (this one may live under /root)."""
    want = f"{sys.version_info.major}.{sys.version_info.minor}"
    candidates = [getattr(sys, "_base_executable", sys.executable), sys.executable,
                  f"/usr/bin/python{want}", f"/usr/local/bin/python{want}"]
    for exe in dict.fromkeys(candidates):
        if not os.path.exists(exe):
            continue
        r = as_nobody([exe, "-c", "import sys; print('%d.%d' % sys.version_info[:2])"], env=env, cwd=cwd)
        if r.returncode == 0 and r.stdout.strip() == want:
            return exe
    _cannot(f"no Python {want} that user nobody may run (tried {', '.join(dict.fromkeys(candidates))})")
    raise AssertionError  # not reached


def compile_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("compiling the ")]


def readable_by_all(path: Path) -> None:
    for p in (path, *path.rglob("*")):
        mode = p.stat().st_mode
        p.chmod(mode | stat.S_IRUSR | stat.S_IRGRP | stat.S_IROTH | (0o111 if p.is_dir() or mode & 0o100 else 0))


def read_only(path: Path) -> None:
    for p in (path, *path.rglob("*")):
        if not p.is_symlink():
            p.chmod(p.stat().st_mode & ~(stat.S_IWUSR | stat.S_IWGRP | stat.S_IWOTH))


def wheel_venv(base: Path, exe: str) -> tuple[Path, Path]:
    """A wheel of this checkout, installed (not editable) into a fresh venv `base/venv`
    whose dependencies come from this environment's site-packages: its python and its
    site-packages."""
    dist = base / "dist"
    r = subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "-w", str(dist), str(ROOT)],
                       capture_output=True, text=True, cwd=base)
    assert r.returncode == 0, r.stdout + r.stderr
    (wheel,) = dist.glob("imm_ident-*.whl")
    venv = base / "venv"
    subprocess.run([exe, "-m", "venv", "--without-pip", str(venv)], check=True, capture_output=True, cwd=base)
    py = venv / "bin" / "python"
    r = subprocess.run([sys.executable, "-m", "pip", "--python", str(py), "install", "-q", "--no-deps", "--no-index", str(wheel)],
                       capture_output=True, text=True, cwd=base)
    assert r.returncode == 0, r.stdout + r.stderr
    site = Path(subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                               capture_output=True, text=True, check=True).stdout.strip())
    # the dependencies from this environment, after the venv's own site-packages
    deps = dict.fromkeys(sysconfig.get_paths()[k] for k in ("purelib", "platlib"))
    (site / "zz_imm_ident_test_deps.pth").write_text("".join(f"{d}\n" for d in deps))
    return py, site


def test_installed_package_calibrates_the_valve_recipe_from_another_directory(tmp_path):
    """`pip install .` (not editable) into a fresh venv, then the README's valve
    calibration from a folder that is not the checkout: the wheel holds what a run needs,
    and nothing of the dataset tooling."""
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHON", "VIRTUAL_ENV"))}
    env["NUMBA_CACHE_DIR"] = str(tmp_path / "numba-cache")
    py, site = wheel_venv(tmp_path, sys.executable)
    work = tmp_path / "elsewhere"
    work.mkdir()
    where = subprocess.run([str(py), "-c", "import imm_ident; print(imm_ident.__file__)"], capture_output=True, text=True, env=env, cwd=work)
    assert where.stdout.strip().startswith(str(site)), where.stdout + where.stderr  # the installed copy, not this checkout
    assert not (site / "datagen").exists() and not (site / "imm_ident" / "datasets.py").exists()
    r = subprocess.run([str(py.parent / "imm-ident"), "calibrate", str(ROOT / "recipes" / "demo-valve-01.yaml"), "--out", "out"],
                       capture_output=True, text=True, env=env, cwd=work, timeout=1800)
    assert r.returncode == 0, r.stdout + r.stderr[-3000:]
    assert "demo-valve-01: PASS" in r.stdout, r.stdout
    assert (work / "out" / "demo-valve-01.yaml").is_file() and (work / "out" / "demo-valve-01-report.html").is_file()


def test_installed_read_only_package_runs_as_another_user_and_caches_its_kernel():
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        _cannot("not root")
    if shutil.which("setpriv") is None:
        _cannot("no setpriv")
    base = Path(tempfile.mkdtemp(prefix="imm-ident-install-"))
    try:
        base.chmod(0o755)
        env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "PYTHON", "VIRTUAL_ENV", "XDG_"))}
        env["PATH"] = "/usr/bin:/bin"
        exe = interpreter_for_nobody(env, base)

        py, site = wheel_venv(base, exe)
        venv = base / "venv"
        readable_by_all(venv)
        read_only(venv)
        cli = venv / "bin" / "imm-ident"
        assert cli.exists()
        r = as_nobody([str(py), "-c", "import numpy, numba, scipy, typer"], env=env, cwd=base)
        if r.returncode != 0:
            _cannot("this environment's packages are not readable by user nobody: " + r.stderr.strip().splitlines()[-1])

        work = base / "work"
        home = base / "home"
        for d in (work, home):
            d.mkdir()
            os.chown(d, NOBODY, NOBODY)
        shutil.copy(VALVE, work / VALVE.name)
        user_env = {**env, "HOME": str(home)}
        where = as_nobody([str(py), "-c", "import imm_ident; print(imm_ident.__file__)"], env=user_env, cwd=work)
        assert where.returncode == 0, where.stderr
        assert where.stdout.strip().startswith(str(site)), where.stdout  # the installed copy, not this checkout

        run = [str(cli), "simulate", VALVE.name, "-e", "relief_valve_steps", "-o"]
        first = as_nobody(run + ["first.csv"], env=user_env, cwd=work)
        assert first.returncode == 0, first.stderr
        assert compile_lines(first.stderr) and compile_lines(first.stderr)[0].startswith(
            "compiling the valve simulator's kernel (first run, about "), first.stderr
        assert len(compile_lines(first.stderr)) == 1, first.stderr
        # nothing written into the installed package; the cache went to the user's home
        assert not [p for p in site.rglob("*") if p.suffix in (".nbi", ".nbc")]
        assert any((home / ".cache").rglob("*integrate*.nbi")), sorted(map(str, home.rglob("*")))
        second = as_nobody(run + ["second.csv"], env=user_env, cwd=work)
        assert second.returncode == 0, second.stderr
        assert compile_lines(second.stderr) == [], "the second run compiled again: " + second.stderr
        assert (work / "first.csv").read_bytes() == (work / "second.csv").read_bytes()

        # no writable place at all (nobody's home does not exist): it still runs, and says
        # why it compiles
        nowhere = as_nobody(run + ["third.csv"], env={**env, "HOME": "/nonexistent"}, cwd=work)
        assert nowhere.returncode == 0, nowhere.stderr
        said = compile_lines(nowhere.stderr)
        assert len(said) == 1 and "no writable cache directory" in said[0] and "NUMBA_CACHE_DIR" in said[0], nowhere.stderr
        assert (work / "third.csv").read_bytes() == (work / "first.csv").read_bytes()
    finally:
        for p in (base, *base.rglob("*")):
            if p.is_dir() and not p.is_symlink():
                p.chmod(0o755)
        shutil.rmtree(base, ignore_errors=True)
