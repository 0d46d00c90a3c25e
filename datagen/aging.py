"""The aging scenario of demo-servo-01: a year of nightly recalibrations (issue 17).

    python -m datagen.aging                 # both series into datasets/demo-servo-01-aging/
    python -m datagen.aging --series aging --months 0 1 2 --jobs 1
    python -m datagen.aging --list          # the scenario, month by month

The bundled servo machine (`examples/demo-servo-01.yaml`) is recorded once a month for
`MONTHS` months. Every month runs the experiments the bundled recipe's fits read
(`recipes/demo-servo-01.yaml`: the dry runs, the melt cushion tests, the injections and
packing tests of both molds) through the simulator and the datasets' sensor layer with a
seed of its own, and is calibrated with that recipe's fits and options (no truth checks,
no validation: the point is the profile). The profile's `created` is the month's date
(SOURCE_DATE_EPOCH), so `imm-ident trend` orders the months as a plant would see them.

Two series:

- `aging`: from month `ONSET` on, the pump wears and the seals run dry: `pump.eta_voln`
  falls by `ETA_VOLN_STEP` a month and `friction.d_c` rises by `D_C_STEP` (relative to
  the new machine) a month. Everything else stays as it was.
- `stationary`: the same machine with nothing changed, other seeds. A trend over it must
  raise no alarm.

Only the profiles and a `scenario.yaml` (the true values month by month) are bundled; the
logs (about 7 MB a month) are made in `--work` (default `build/aging/`) and can be left
there or deleted. A month whose profile is already in the output is skipped, so an
interrupted run goes on where it stopped. Seeds and dates are fixed: a rerun gives the
same profiles.
"""

from __future__ import annotations

import argparse
import calendar
import datetime as dt
import os
import shutil
import sys
import zlib
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "datasets" / "demo-servo-01-aging"
WORK = ROOT / "build" / "aging"
RECIPE = ROOT / "recipes" / "demo-servo-01.yaml"

MACHINE = "demo-servo-01"
MONTHS = 12
#: first month (0-based) whose machine differs from the new one
ONSET = 6
#: the pump's volumetric efficiency at p_voln falls by this much a month from ONSET on [1]
#: (0.93 -> 0.912 over six months: an internal gear pump whose gap clearances open up)
ETA_VOLN_STEP = 0.003
#: the Coulomb friction rises by this share of the new machine's a month from ONSET on
#: (1500 N -> 1680 N over six months: seals running dry)
D_C_STEP = 0.02
#: the first recalibration, 2027-01-01T02:00:00Z: a nightly job on the first of the month
START = dt.datetime(2027, 1, 1, 2, 0, 0, tzinfo=dt.timezone.utc)
SERIES = ("aging", "stationary")


@dataclass(frozen=True)
class Month:
    """One recalibration of the scenario: its series, index, date and true values."""

    series: str
    index: int
    eta_voln: float
    d_c: float

    @property
    def name(self) -> str:
        return f"month-{self.index:02d}"

    @property
    def date(self) -> dt.datetime:
        y, m = divmod(START.month - 1 + self.index, 12)
        return START.replace(year=START.year + y, month=m + 1)

    @property
    def epoch(self) -> int:
        return calendar.timegm(self.date.utctimetuple())

    def seed(self, log_name: str) -> int:
        return 20270101 + zlib.crc32(f"{self.series}/{self.name}/{log_name}".encode())


def months(series: str, true_eta_voln: float, true_d_c: float) -> list[Month]:
    """The scenario: the true eta_voln and d_c of every month of a series."""
    out = []
    for k in range(MONTHS):
        worn = max(0, k - ONSET + 1) if series == "aging" else 0
        out.append(Month(series, k, true_eta_voln - ETA_VOLN_STEP * worn, true_d_c * (1.0 + D_C_STEP * worn)))
    return out


def _truth() -> dict:
    from datagen.bundled import load_profile

    return load_profile(MACHINE)


def _recipe_logs() -> tuple[dict, set[str]]:
    """The bundled recipe's fits and options, and the file names of the logs they read."""
    from imm_ident.recipe import load_recipe

    r = load_recipe(RECIPE)
    names = {p.name for paths in r.fits.values() for p in paths}
    return r, names


def _write_recipe(path: Path, recipe, constants: Path) -> None:
    """The month's recipe: the bundled one's fits and options on the month's logs."""
    from ruamel.yaml import YAML

    doc = {
        "machine": dict(recipe.machine),
        "constants": os.path.relpath(constants, path.parent),
        "fit": {key: [p.name for p in paths] for key, paths in recipe.fits.items()},
        "options": {key: dict(opts) for key, opts in recipe.options.items()},
        "output": "out/demo-servo-01.yaml",
    }
    y = YAML(typ="safe", pure=True)
    y.default_flow_style = None
    with open(path, "w", encoding="utf-8") as fh:
        fh.write(f"# {path.parent.name} of the {path.parent.parent.name} series (python -m datagen.aging)\n")
        y.dump(doc, fh)


def make_month(month: Month, work: Path, out: Path) -> Path:
    """Record and calibrate one month; the bundled profile it wrote."""
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    from datagen import bundled as D
    from imm_ident.calibration import calibrate_recipe

    target = out / month.series / f"{month.name}.yaml"
    recipe, names = _recipe_logs()
    profile = _truth()
    profile["pump"]["eta_voln"]["value"] = month.eta_voln
    profile["friction"]["d_c"]["value"] = month.d_c
    mdir = work / month.series / month.name
    mdir.mkdir(parents=True, exist_ok=True)
    for plan in D.PLANS:
        if plan.machine != MACHINE or plan.name not in names:
            continue
        log = D.record_log(plan, D.simulate(plan, profile), seed=month.seed(plan.name))
        # write_plan puts the log under <dir>/<machine>/<name>; the month's folder is flat
        for p in D.write_plan(plan, log, mdir / "_tmp"):
            os.replace(p, mdir / p.name)
    shutil.rmtree(mdir / "_tmp", ignore_errors=True)
    _write_recipe(mdir / "recipe.yaml", recipe, ROOT / "recipes" / "demo-servo-01.start.yaml")
    # relative paths into the profile's fits records: the month's folder, not this host's
    os.chdir(work)
    os.environ["SOURCE_DATE_EPOCH"] = str(month.epoch)
    o = calibrate_recipe(Path(month.series) / month.name / "recipe.yaml", plots=False)
    if not all(f.ok for f in o.fits):
        raise RuntimeError(f"{month.series}/{month.name}: a fit failed: {o.summary()}")
    target.parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(o.profile_path, target)
    return target


def write_scenario(out: Path, series: dict[str, list[Month]]) -> Path:
    """`scenario.yaml`: what changed when, the true values of every month."""
    lines = [
        "# The aging scenario of demo-servo-01 (python -m datagen.aging): the true values",
        "# of the two parameters that change, month by month; everything else is",
        "# examples/demo-servo-01.yaml.",
        f"machine: {MACHINE}",
        f"onset: {ONSET}            # first month (0-based) that differs from the new machine",
        f"eta_voln_step: {ETA_VOLN_STEP}   # pump.eta_voln falls by this a month from the onset",
        f"d_c_step: {D_C_STEP}        # friction.d_c rises by this share of the new machine's a month",
        "series:",
    ]
    for name, ms in series.items():
        lines.append(f"  {name}:")
        for m in ms:
            lines.append(f"    - {{profile: {name}/{m.name}.yaml, created: '{m.date:%Y-%m-%dT%H:%M:%SZ}', "
                         f"pump.eta_voln: {m.eta_voln:.4f}, friction.d_c: {m.d_c:.1f}}}")
    path = out / "scenario.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m datagen.aging", description=__doc__.split("\n")[0])
    ap.add_argument("--out", type=Path, default=OUT, help="where the profiles go (default: datasets/demo-servo-01-aging/)")
    ap.add_argument("--work", type=Path, default=WORK, help="where the logs are made (default: build/aging/)")
    ap.add_argument("--series", nargs="+", choices=SERIES, default=list(SERIES))
    ap.add_argument("--months", nargs="+", type=int, help="only these months (0-based)")
    ap.add_argument("--jobs", type=int, default=2, help="months made at once, in processes")
    ap.add_argument("--list", action="store_true", help="print the scenario and exit")
    args = ap.parse_args(argv)
    truth = _truth()
    eta, d_c = truth["pump"]["eta_voln"]["value"], truth["friction"]["d_c"]["value"]
    series = {s: months(s, eta, d_c) for s in SERIES}
    if args.list:
        for s, ms in series.items():
            for m in ms:
                print(f"{s}\t{m.name}\t{m.date:%Y-%m-%d}\teta_voln {m.eta_voln:.4f}\td_c {m.d_c:.1f}")
        return 0
    out, work = args.out.resolve(), args.work.resolve()
    todo = [m for s in args.series for m in series[s]
            if (args.months is None or m.index in args.months) and not (out / m.series / f"{m.name}.yaml").exists()]
    write_scenario(out, series)
    with ProcessPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        for m, path in zip(todo, pool.map(make_month, todo, [work] * len(todo), [out] * len(todo))):
            print(f"{m.series}/{m.name}: {path}", file=sys.stderr, flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
