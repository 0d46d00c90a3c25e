"""The simulator kernels compiled the standard way (issue 14): `numba.njit(cache=True)` in
numba's own cache locations, `NUMBA_CACHE_DIR` honoured, the first compilation announced
on stderr and done once, nothing changed in the user's process at import, no compiled
binaries in the repository. tests/test_install.py runs an installed copy as another user.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SERVO = ROOT / "examples" / "demo-servo-01.yaml"
VALVE = ROOT / "examples" / "demo-valve-01.yaml"


def clean_env(**extra: str) -> dict[str, str]:
    """This process's environment without numba's settings, plus `extra`."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env.update(extra)
    return env


def python(code: str, env: dict[str, str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=cwd)


def compile_lines(stderr: str) -> list[str]:
    return [line for line in stderr.splitlines() if line.startswith("compiling the ")]


def test_importing_the_simulators_changes_neither_the_environment_nor_numbas_target(tmp_path):
    code = (
        "import os\n"
        "import imm_ident.sim.servo, imm_ident.sim.valve, imm_ident.sim.servo_kernel, imm_ident.sim._valve_kernel\n"
        "assert 'NUMBA_CPU_NAME' not in os.environ\n"
        "assert not any(k.startswith('NUMBA_') for k in os.environ), [k for k in os.environ if k.startswith('NUMBA_')]\n"
        "from numba.core import config\n"
        "assert config.CPU_NAME is None and config.CPU_FEATURES is None, (config.CPU_NAME, config.CPU_FEATURES)\n"
    )
    r = python(code, clean_env(), tmp_path)
    assert r.returncode == 0, r.stderr
    # the issue's own check, word for word
    r = python("import imm_ident.sim.servo; import os; assert 'NUMBA_CPU_NAME' not in os.environ", clean_env(), tmp_path)
    assert r.returncode == 0, r.stderr


def test_no_compiled_kernels_in_the_repository_or_the_package_data():
    files = subprocess.run(["git", "ls-files"], cwd=ROOT, capture_output=True, text=True, check=True).stdout.split()
    assert files, "git ls-files listed nothing"
    assert [f for f in files if f.endswith((".nbi", ".nbc"))] == []
    data = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    assert not [p for pats in data.values() for p in pats if "nbi" in p or "nbc" in p or "kernel_cache" in p]


STATS = r"""
import json, sys
from numba.core.registry import CPUDispatcher
from imm_ident.profile import read_profile
from imm_ident.sim import servo, valve, servo_kernel, _valve_kernel, warm_kernels
if sys.argv[1] == "warm":
    warm_kernels()
else:
    sp = read_profile(sys.argv[2])
    r = servo.run_experiment(sp, "injection", mold="A", options={"speed": "slow", "t_end": 0.5})
    servo.simulate(servo.ServoMachine.from_profile(sp, mold="A"), experiment="injection", inputs=servo.response_to_log(r))
    valve.run_experiment(read_profile(sys.argv[3]), "relief_valve_steps")
out = {}
for mod in (servo_kernel, _valve_kernel):
    for name, f in vars(mod).items():
        if isinstance(f, CPUDispatcher) and (f.stats.cache_hits or f.stats.cache_misses):
            out[mod.__name__ + "." + name] = [sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()), len(f.signatures)]
print(json.dumps(out))
"""


@pytest.mark.slow
def test_first_run_compiles_once_and_says_so_later_runs_load_from_numba_cache_dir(tmp_path):
    cache = tmp_path / "numba-cache"
    env = clean_env(NUMBA_CACHE_DIR=str(cache))
    # a fresh environment: warm_kernels compiles both kernels, each announced in one line
    r = subprocess.run([sys.executable, "-c", STATS, "warm"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    said = compile_lines(r.stderr)
    assert len(said) == 2, r.stderr
    assert said[0].startswith("compiling the servo simulator's kernels (first run, about ") and said[0].endswith(" s; cached after)")
    assert said[1].startswith("compiling the valve simulator's kernel (first run, about ") and said[1].endswith(" s; cached after)")
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    for top in ("imm_ident.sim.servo_kernel.simulate_kernel", "imm_ident.sim._valve_kernel.integrate"):
        assert stats[top] == [0, 1, 1], (top, stats[top])
    # numba's cache went where NUMBA_CACHE_DIR says, and nowhere into the package
    assert any(cache.rglob("*simulate_kernel*.nbi")) and any(cache.rglob("*integrate*.nbi"))
    # a fresh interpreter: a controller run, a replay of its log and a valve experiment
    # load the one entry point of each kernel from the cache and compile nothing
    r = subprocess.run([sys.executable, "-c", STATS, "run", str(SERVO), str(VALVE)], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert compile_lines(r.stderr) == [], r.stderr
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    assert stats["imm_ident.sim.servo_kernel.simulate_kernel"] == [1, 0, 1], stats
    assert stats["imm_ident.sim._valve_kernel.integrate"] == [1, 0, 1], stats
    assert all(misses == 0 for _, misses, _ in stats.values()), stats
    # and the command line says nothing either
    r = subprocess.run([sys.executable, "-m", "imm_ident", "simulate", str(VALVE), "-e", "relief_valve_steps", "-o", str(tmp_path / "x.csv")],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert compile_lines(r.stderr) == [], r.stderr
    assert (tmp_path / "x.csv").stat().st_size > 0
