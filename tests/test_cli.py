"""The CLI shell: version, help, exit codes, and a light start-up."""

from __future__ import annotations

import subprocess
import sys

from imm_ident import __version__


def test_version(run_cli):
    r = run_cli("--version")
    assert r.returncode == 0
    assert r.stdout.strip() == f"imm-ident {__version__}"


def test_help_lists_every_command_of_the_contract(run_cli):
    r = run_cli("--help")
    assert r.returncode == 0
    for cmd in ("inspect", "fit", "validate", "calibrate", "simulate", "schema"):
        assert cmd in r.stdout


def test_help_stays_light():
    code = (
        "import sys\n"
        "from imm_ident.cli import main\n"
        "try:\n    main(['--help'])\nexcept SystemExit:\n    pass\n"
        "heavy = [m for m in ('matplotlib', 'scipy', 'lmfit', 'pandas', 'numba') if m in sys.modules]\n"
        "print('heavy=' + ','.join(heavy))\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip().splitlines()[-1] == "heavy="


def test_unknown_option_is_exit_2(run_cli):
    r = run_cli("--no-such-option")
    assert r.returncode == 2


def test_unknown_subsystem_is_one_line_exit_2(run_cli, tmp_path):
    r = run_cli("fit", "no-such-thing", "x.mcap", "-p", str(tmp_path / "p.yaml"))
    assert r.returncode == 2
    assert "unknown subsystem 'no-such-thing'" in r.stderr
    assert "Traceback" not in r.stderr


def test_fit_option_must_be_key_value(run_cli, tmp_path):
    r = run_cli("fit", "filling", "x.mcap", "-p", str(tmp_path / "p.yaml"), "-O", "no_equals_sign")
    assert r.returncode == 2
    assert "bad --option 'no_equals_sign'" in r.stderr


def test_fit_options_parse_numbers_and_booleans():
    from imm_ident.commands.fit import parse_options

    assert parse_options(["mold_volume=4.0e-5", "robust=true", "name=B"]) == {"mold_volume": 4.0e-5, "robust": True, "name": "B"}


def test_fit_option_the_fitter_does_not_take_is_one_line_exit_2(run_cli, tmp_path):
    """A misspelt -O is refused by name (it used to be swallowed by some fitters), the
    profile left as it was."""
    import shutil
    from pathlib import Path

    data = Path(__file__).resolve().parents[1] / "datasets" / "demo-servo-01"
    prof = tmp_path / "p.yaml"
    shutil.copy(data / "truth.yaml", prof)
    before = prof.read_bytes()
    r = run_cli("fit", "friction", str(data / "dry_run_1.mcap"), "-p", str(prof), "-O", "outlier_sigmaa=4")
    assert r.returncode == 2
    assert "fitter 'friction' has no option outlier_sigmaa" in r.stderr and "outlier_sigma" in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1
    assert prof.read_bytes() == before
