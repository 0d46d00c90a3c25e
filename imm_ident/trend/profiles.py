"""The profiles of `imm-ident trend`: read with their times, grouped by machine, and
followed as one series per fitted scalar and per knot of a fitted curve."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import numpy as np

from imm_ident.errors import BadInput

#: sections that hold no fitted parameter
_NOT_FITTED = ("schema", "machine", "constants", "fits")



@dataclass(frozen=True)
class Dated:
    """One profile with its machine and its time."""

    path: Path
    machine: str
    drive: str
    created: str  # ISO 8601 UTC, the latest `created` of its fits records
    data: dict = field(repr=False, compare=False)

    @property
    def day(self) -> str:
        return self.created[:10]


def read_dated(path: str | Path) -> Dated:
    """A profile read and checked, with its time; BadInput when it has none."""
    from imm_ident.profile import read_profile

    path = Path(path)
    data = read_profile(path)
    times = [f["created"] for f in data.get("fits") or [] if f.get("created")]
    if not times:
        raise BadInput("no `created` time: the profile has no fits record (profile.md: fits[].created), "
                       "so it cannot be placed in a trend", path=path)
    m = data["machine"]
    # the ISO 8601 UTC texts of profile.md sort as their times do
    return Dated(path, str(m["id"]), str(m["drive"]), max(times), data)


@dataclass
class Machine:
    """The profiles of one machine: the baseline and the later ones, oldest first."""

    machine: str
    drive: str
    baseline: Dated
    profiles: list[Dated]


def group(paths: Sequence[str | Path], baseline: str | Path | None = None) -> list[Machine]:
    """The profiles grouped by machine id and ordered by time. Bad input (an empty list,
    a profile without a time, drives mixed under one id, a baseline of another machine)
    is BadInput naming the profile."""
    if not paths:
        raise BadInput("trend: no profiles given")
    seen: dict[Path, Dated] = {}
    for p in paths:
        d = read_dated(p)
        seen.setdefault(d.path.resolve(), d)
    by_id: dict[str, list[Dated]] = {}
    for d in seen.values():
        first = by_id.setdefault(d.machine, [d])[0]
        if d is not first:
            if d.drive != first.drive:
                raise BadInput(f"machine '{d.machine}' is drive '{d.drive}' here but '{first.drive}' in {first.path}: "
                               "profiles of different drives under one machine id", path=d.path)
            by_id[d.machine].append(d)
    base = read_dated(baseline) if baseline is not None else None
    if base is not None:
        if base.machine not in by_id:
            raise BadInput(f"baseline of machine '{base.machine}', but no profile given is of it", path=base.path)
        if base.drive != by_id[base.machine][0].drive:
            raise BadInput(f"baseline is drive '{base.drive}', the profiles of '{base.machine}' are "
                           f"'{by_id[base.machine][0].drive}'", path=base.path)
    out = []
    for mid, ds in by_id.items():
        ds.sort(key=lambda d: (d.created, str(d.path)))
        if base is not None and mid == base.machine:
            b, rest = base, [d for d in ds if d.path.resolve() != base.path.resolve()]
        else:
            b, rest = ds[0], ds[1:]
        out.append(Machine(mid, b.drive, b, rest))
    return sorted(out, key=lambda m: m.machine)


# ---------------------------------------------------------------------------------------
# series: one per fitted scalar and per knot of a fitted curve
# ---------------------------------------------------------------------------------------


def _fitted(data: dict) -> dict[str, dict]:
    """The fitted parameters and curves of a profile by dotted key, in file order."""
    out: dict[str, dict] = {}

    def walk(node: dict, prefix: str) -> None:
        for k, v in node.items():
            if not isinstance(v, dict) or (not prefix and k in _NOT_FITTED):
                continue
            key = f"{prefix}{k}"
            if ("value" in v and "unit" in v) or ("x" in v and "y" in v):
                if str(v.get("source", "")).startswith("fit/"):
                    out[key] = v
            else:
                walk(v, key + ".")

    walk(data, "")
    return out


def _why_no_error(node: dict) -> str:
    return f"stderr null ({node['note']})" if node.get("note") else "no standard error"


@dataclass
class Track:
    """One charted series: a fitted scalar, or one knot of a fitted curve."""

    machine: str
    name: str  # `pump.eta_voln`, or `pump.eta_hm[2]` for the baseline's third knot
    unit: str
    group: str  # the section (`pump`, `molds.A`) or, for a knot, the curve
    x: float | None  # a knot's abscissa [x_unit], None for a scalar
    x_unit: str | None
    base_value: float
    base_stderr: float
    profiles: list[Dated]  # the points charted (the baseline is not one)
    values: np.ndarray
    stderr: np.ndarray
    dropped: list[tuple[Path, str]] = field(default_factory=list)
    # the charts (`chart`)
    z: np.ndarray | None = None
    ewma: np.ndarray | None = None
    ewma_limit: np.ndarray | None = None  # L sd_i
    cusum_hi: np.ndarray | None = None
    cusum_lo: np.ndarray | None = None
    h: float = math.nan
    L: float = math.nan
    alarm: "Alarm | None" = None

    @property
    def label(self) -> str:
        return self.name if self.x is None else f"{self.name} (x = {self.x:.4g} {self.x_unit})"


@dataclass(frozen=True)
class Uncharted:
    """A fitted parameter that gets no chart, and why."""

    machine: str
    parameter: str
    reason: str


def _points(machine: Machine, key: str, at) -> tuple[list[Dated], list[float], list[float], list[tuple[Path, str]]]:
    """The value and error of `key` in each later profile (`at(node)` -> (value, stderr)
    or a reason it has none), and the profiles left out with their reason."""
    ps, vs, ss, dropped = [], [], [], []
    for d in machine.profiles:
        node = _fitted(d.data).get(key)
        got = "not in this profile" if node is None else at(node)
        if isinstance(got, str):
            dropped.append((d.path, got))
            continue
        ps.append(d)
        vs.append(got[0])
        ss.append(got[1])
    return ps, vs, ss, dropped


def knot_value(curve: dict, x: float) -> tuple[float, float]:
    """A curve's value at `x` (between its knots) and its standard error there.

    The error is the curve's `y_stderr` interpolated linearly, and, between two knots
    of a pchip curve, the interpolation's own uncertainty added in quadrature: the
    difference between the curve and the straight line through those knots (zero at a
    knot). Where a curve bends sharply between its knots (r_no,x near the fill end) the
    value at another profile's knot is not known better than that.
    """
    from imm_ident.models.curves import evaluate_curve

    y = float(evaluate_curve(curve, x))
    s = float(np.interp(x, curve["x"], curve["y_stderr"]))
    if curve.get("interpolation") == "pchip":
        s = math.hypot(s, y - float(np.interp(x, curve["x"], curve["y"])))
    return y, s


def tracks_of(machine: Machine) -> tuple[list[Track], list[Uncharted]]:
    """The series of one machine and the fitted parameters that get none."""

    tracks: list[Track] = []
    none: list[Uncharted] = []
    base = _fitted(machine.baseline.data)
    later = [k for d in machine.profiles for k in _fitted(d.data) if k not in base]
    for key in dict.fromkeys(later):
        none.append(Uncharted(machine.machine, key, f"not in the baseline {machine.baseline.path}"))
    for key, node in base.items():
        section = key.rsplit(".", 1)[0] if "." in key else key
        if "value" in node:
            if node.get("stderr") is None:
                none.append(Uncharted(machine.machine, key, f"{_why_no_error(node)} in the baseline"))
                continue

            def scalar(n: dict) -> tuple[float, float] | str:
                if "value" not in n:
                    return "a curve here, a scalar in the baseline"
                return _why_no_error(n) if n.get("stderr") is None else (float(n["value"]), float(n["stderr"]))

            ps, vs, ss, dropped = _points(machine, key, scalar)
            tracks.append(Track(machine.machine, key, str(node["unit"]), section, None, None, float(node["value"]),
                                float(node["stderr"]), ps, np.asarray(vs, float), np.asarray(ss, float), dropped))
            continue
        if not node.get("y_stderr"):
            none.append(Uncharted(machine.machine, key, "curve without y_stderr in the baseline"))
            continue
        for i, (xk, yk, sk) in enumerate(zip(node["x"], node["y"], node["y_stderr"])):

            def knot(n: dict, xk: float = float(xk)) -> tuple[float, float] | str:
                if "x" not in n:
                    return "a scalar here, a curve in the baseline"
                if not n.get("y_stderr"):
                    return "curve without y_stderr"
                if not n["x"][0] <= xk <= n["x"][-1]:
                    return "the knot lies outside this curve's knots"
                return knot_value(n, xk)

            ps, vs, ss, dropped = _points(machine, key, knot)
            tracks.append(Track(machine.machine, f"{key}[{i}]", str(node["y_unit"]), key, float(xk), str(node["x_unit"]),
                                float(yk), float(sk), ps, np.asarray(vs, float), np.asarray(ss, float), dropped))
    for t in [t for t in tracks if not t.profiles]:
        tracks.remove(t)
        none.append(Uncharted(machine.machine, t.name, "no later profile has it with a standard error"
                              + (f" ({t.dropped[0][1]})" if t.dropped else "")))
    return tracks, none
