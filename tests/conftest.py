"""Fixtures shared by the tests: the bundled data, the CLI run two ways.

- `repo_root`: the checkout; `servo_data`, `valve_data`: the bundled datasets' folders
  (datasets/demo-*-01); `servo_truth`, `valve_truth`: their true profiles, read and
  checked, a fresh mapping for each test.
- `run_cli(*args, cwd=None, env=None, timeout=600)`: `python -m imm_ident ARGS` through a
  real subprocess (what a user runs: the console entry, its exit code, stdout and
  stderr apart) of this checkout, from any `cwd`, without the caller's
  IMM_IDENT_PROFILE; `env` is added to the environment; arguments may be paths.
- `cli(*args)`: the same command in this process through `imm_ident.cli.main`, with the
  same exit codes and one-line errors; a `subprocess.CompletedProcess` too, and fast.
- `dry_logs`, `cushion_logs`: two clean dry runs and two clean melt cushions of the
  synthetic servo machine of tests/helpers/servo_machine.py, built once for the session
  and shared by the friction, pump and bulk-modulus round trips; read only (the tests
  measure them into new logs or copy what they change).

What test modules share that is not a fixture (generators of synthetic logs, reference
machines) is in tests/helpers/, imported as `tests.helpers.NAME`; no test module imports
another.

The long round trips (simulate or read the bundled logs, fit, recover; whole
calibrations) are marked `slow`, by module below or by their own marker: CI and the
README's test command run them; `-m "not slow"` leaves them out for a quick run.
"""

from __future__ import annotations

import copy
import os
import subprocess
import sys
from pathlib import Path

import pytest

# the shared helpers' asserts report their values as the tests' own do
pytest.register_assert_rewrite("tests.helpers")

ROOT = Path(__file__).resolve().parents[1]

#: modules of long round trips: every test in them is `slow`
SLOW_MODULES = ("test_servo_datasets", "test_valve_datasets", "test_robustness", "test_relief_valve_delay",
                "test_fleet")


def pytest_collection_modifyitems(config, items) -> None:
    for item in items:
        if item.path.stem in SLOW_MODULES:
            item.add_marker(pytest.mark.slow)


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def servo_data() -> Path:
    return ROOT / "datasets" / "demo-servo-01"


@pytest.fixture(scope="session")
def valve_data() -> Path:
    return ROOT / "datasets" / "demo-valve-01"


@pytest.fixture(scope="session")
def _truths() -> dict[str, dict]:
    from imm_ident.profile import read_profile

    return {m: read_profile(ROOT / "datasets" / m / "truth.yaml") for m in ("demo-servo-01", "demo-valve-01")}


@pytest.fixture
def servo_truth(_truths) -> dict:
    return copy.deepcopy(_truths["demo-servo-01"])


@pytest.fixture
def valve_truth(_truths) -> dict:
    return copy.deepcopy(_truths["demo-valve-01"])


@pytest.fixture(scope="session")
def run_cli():
    base = {k: v for k, v in os.environ.items() if k != "IMM_IDENT_PROFILE"}  # a test names its profile itself
    base["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))  # this checkout, from any cwd

    def run(*args, cwd: str | Path | None = None, env: dict[str, str] | None = None,
            timeout: float = 600) -> subprocess.CompletedProcess:
        return subprocess.run([sys.executable, "-m", "imm_ident", *map(str, args)], capture_output=True, text=True,
                              cwd=cwd, env={**base, **(env or {})}, timeout=timeout)

    return run


@pytest.fixture
def cli(capsys):
    from imm_ident.cli import main

    def call(*args) -> subprocess.CompletedProcess:
        try:
            main([str(a) for a in args])
            code = 0
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else (0 if e.code is None else 1)
        out = capsys.readouterr()
        return subprocess.CompletedProcess(list(args), code, out.out, out.err)

    return call


@pytest.fixture(scope="session")
def dry_logs() -> list:
    from tests.helpers.servo_machine import dry_run_logs

    return dry_run_logs()


@pytest.fixture(scope="session")
def cushion_logs() -> list:
    from tests.helpers.servo_machine import cushion_run_logs

    return cushion_run_logs()
