"""How the kernels are compiled (imm_ident/sim/_compile.py): a kernel whose helpers live in
other files notices that numba's cached machine code is older than their sources and is
compiled afresh (numba itself checks only the kernel's own file)."""

from __future__ import annotations

import importlib
import os
import subprocess
import sys
from pathlib import Path

from imm_ident.sim._compile import source_stamp

ROOT = Path(__file__).resolve().parents[2]


def test_source_stamp_follows_every_file(tmp_path, monkeypatch):
    for name in ("stamp_a", "stamp_b"):
        (tmp_path / f"{name}.py").write_text("X = 1\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    a, b = importlib.import_module("stamp_a"), importlib.import_module("stamp_b")
    first = source_stamp(a, b)
    assert first == source_stamp(a, b) and 0 <= first < 2**56
    (tmp_path / "stamp_b.py").write_text("X = 2\n")
    assert source_stamp(a, b) != first
    assert source_stamp(a) != source_stamp(b)


def _python(code: str, cache: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if not k.startswith("NUMBA_")}
    env["NUMBA_CACHE_DIR"] = str(cache)
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT)


def test_kernel_cached_before_its_helpers_changed_is_compiled_again(tmp_path):
    run = (
        "import numpy as np\n"
        "from imm_ident.sim import _valve_kernel as k\n"
        "{patch}"
        "status, *_ = k.run(0.0, 1e-4, 0, 1, np.zeros(k.N_PAR), (np.zeros(1),) * 3, (np.zeros(1),) * 3,"
        " np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(k.N_CTL),"
        " (np.zeros(1),) * 2, (np.zeros(1),) * 2, (np.zeros(1),) * 2, np.zeros(1), np.zeros(6), True, 0)\n"
        "print(status, len(k.integrate.signatures))\n"
    )
    first = _python(run.format(patch=""), tmp_path)
    assert first.returncode == 0, first.stderr
    assert first.stdout.split() == ["0", "1"] and "first run" in first.stderr
    # a helper's source changed since: the process sees another stamp than the cached code has
    changed = _python(run.format(patch="k.SOURCE_STAMP += 1\n"), tmp_path)
    assert changed.returncode == 0, changed.stderr
    assert changed.stdout.split() == ["0", "1"], changed.stdout
    assert "its sources changed since numba cached it" in changed.stderr
    # and the cache now holds the new code: the same sources load it without a word
    again = _python(run.format(patch="k.SOURCE_STAMP += 1\n"), tmp_path)
    assert again.returncode == 0 and again.stdout.split() == ["0", "1"]
    assert "compiling" not in again.stderr, again.stderr
