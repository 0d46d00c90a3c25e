"""The compiled simulator kernels shipped in imm_ident/sim/kernel_cache/ (imm_ident.sim._jit).

A fresh install must not compile (6-7 s of CPU for the servo kernel): the shipped cache
has to match the kernel sources, hold one signature per function, and load from another
directory than the one it was built in, without a single compilation.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from imm_ident.sim import _valve_kernel, servo_kernel  # before numba: its CPU target
from imm_ident.sim._jit import CACHE_DIR

import numba  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
REBUILD = "stale: run `python -m imm_ident.sim.build_cache` and commit imm_ident/sim/kernel_cache/"


def dispatchers(module):
    from numba.core.registry import CPUDispatcher

    return [f for f in vars(module).values() if isinstance(f, CPUDispatcher)]


def read_index(path: Path):
    with open(path, "rb") as f:
        version = pickle.load(f)
        stamp, overloads = pickle.loads(f.read())
    return version, stamp, overloads


def _skip_unless_the_cache_is_for_this_python():
    """The shipped cache serves Python 3.11 and the numba version that built it."""
    tag = f"py{sys.version_info.major}{sys.version_info.minor}"
    if tag != "py311":
        pytest.skip(f"the shipped cache is built for Python 3.11, this is {tag}")
    version = read_index(next(CACHE_DIR.glob("*.nbi")))[0]
    if version != numba.__version__:
        pytest.skip(f"the shipped cache is built by numba {version}, this is {numba.__version__}")


@pytest.mark.parametrize("module", [servo_kernel, _valve_kernel], ids=["servo", "valve"])
def test_shipped_cache_matches_the_kernel_sources(module):
    _skip_unless_the_cache_is_for_this_python()
    src = Path(module.__file__)
    digest = hashlib.sha256(src.read_bytes()).digest()
    funcs = dispatchers(module)
    assert funcs
    for f in funcs:
        code = f.py_func.__code__
        index = CACHE_DIR / f"{src.stem}.{f.py_func.__qualname__}-{code.co_firstlineno}.py311.nbi"
        assert index.exists(), f"{index.name} missing: {REBUILD}"
        version, stamp, overloads = read_index(index)
        assert version == numba.__version__, f"{index.name} built by numba {version}: {REBUILD}"
        assert stamp == digest, f"{index.name}: {REBUILD}"
        assert len(overloads) == 1, f"{index.name} holds {len(overloads)} signatures"
        (key,) = overloads
        assert key[1][1] == "generic", f"{index.name} built for CPU {key[1][1]!r}, not the generic target"


RUN = r"""
import json, sys
sys.path.insert(0, {root!r})
import imm_ident
assert imm_ident.__file__.startswith({root!r}), imm_ident.__file__
from imm_ident.profile import read_profile
from imm_ident.sim import servo, valve, servo_kernel, _valve_kernel
from numba.core.registry import CPUDispatcher
servo.run_experiment(read_profile({servo!r}), "injection", mold="A", polymer="PP")
valve.run_experiment(read_profile({valve!r}), "relief_valve_steps")
out = {{}}
for mod in (servo_kernel, _valve_kernel):
    for name, f in vars(mod).items():
        if isinstance(f, CPUDispatcher):
            out[name] = [sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()), len(f.overloads)]
print(json.dumps(out))
"""


def test_fresh_install_loads_the_kernels_without_compiling(tmp_path):
    _skip_unless_the_cache_is_for_this_python()
    # the package as a new install has it: no __pycache__, another directory
    shutil.copytree(ROOT / "imm_ident", tmp_path / "imm_ident", ignore=shutil.ignore_patterns("__pycache__"))
    before = sorted(p.name for p in (tmp_path / "imm_ident" / "sim" / "kernel_cache").iterdir())
    code = RUN.format(root=str(tmp_path), servo=str(ROOT / "examples" / "demo-servo-01.yaml"), valve=str(ROOT / "examples" / "demo-valve-01.yaml"))
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    stats = json.loads(r.stdout.strip().splitlines()[-1])
    for top in ("simulate_kernel", "integrate"):
        hits, misses, _ = stats[top]
        assert hits >= 1 and misses == 0, (top, stats[top])
    assert all(v[1] == 0 for v in stats.values()), stats
    # nothing was compiled, so nothing was added to the shipped cache
    assert sorted(p.name for p in (tmp_path / "imm_ident" / "sim" / "kernel_cache").iterdir()) == before
