"""What every fitter returns and how it is found (fitters.md).

A fitter is a class configured in `__init__` and run by `fit(logs, profile)`, which
returns a frozen `FitResult`: data, not behaviour. The result knows how to print its
report, give JSON, draw its plots and render its profile section; `imm_ident.commands.fit`
does the I/O (reading logs, merging the section into the profile atomically).

`profile` passed to a fitter is the plain nested mapping of profile.md as YAML gives it
(`profile["constants"]["cylinder_area"]["value"]`), read and checked by `imm_ident.profile`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol, Sequence

from imm_ident.errors import BadInput



def nested_parameters(extra: dict[str, Any]) -> dict[str, dict[str, Any]]:
    """Parameter mappings ({value, unit, ...}) nested in a section's entries, by dotted
    name; the mappings themselves, not copies."""
    out: dict[str, dict[str, Any]] = {}

    def walk(prefix: str, node: Any) -> None:
        if isinstance(node, dict) and "value" in node and "unit" in node:
            out[prefix] = node
        elif isinstance(node, dict):
            for k, v in node.items():
                walk(f"{prefix}.{k}" if prefix else str(k), v)

    for k, v in extra.items():
        walk(k, v)
    return out


@dataclass(frozen=True)
class Estimate:
    """A fitted scalar parameter. `stderr` None means no error bar; `note` says why."""

    value: float
    unit: str
    stderr: float | None = None
    note: str | None = None
    source: str | None = None  # None: this fit's (`fit/<subsystem>`); else the value kept from before

    def to_profile(self, subsystem: str) -> dict[str, Any]:
        d: dict[str, Any] = {"value": float(self.value), "unit": self.unit}
        d["stderr"] = None if self.stderr is None or not math.isfinite(self.stderr) else float(self.stderr)
        if d["stderr"] is None or self.note:
            d["note"] = self.note or "no error bar could be had"
        d["source"] = self.source or f"fit/{subsystem}"
        return d


@dataclass(frozen=True)
class CurveEstimate:
    """A fitted curve with pointwise errors (profile.md curve)."""

    x: tuple[float, ...]
    y: tuple[float, ...]
    x_unit: str
    y_unit: str
    y_stderr: tuple[float, ...] | None = None
    interpolation: str = "linear"
    note: str | None = None

    def to_profile(self, subsystem: str) -> dict[str, Any]:
        d: dict[str, Any] = {
            "x": [float(v) for v in self.x],
            "y": [float(v) for v in self.y],
            "x_unit": self.x_unit,
            "y_unit": self.y_unit,
        }
        if self.y_stderr is not None:
            d["y_stderr"] = [float(v) for v in self.y_stderr]
        d["interpolation"] = self.interpolation
        if self.note:
            d["note"] = self.note
        d["source"] = f"fit/{subsystem}"
        return d


@dataclass(frozen=True)
class Segment:
    """A stretch of a log that a fitter used (plateau, stroke, step, ...)."""

    log: str
    t_start: float
    t_end: float
    label: str = ""


@dataclass(frozen=True)
class FitResult:
    """The outcome of one fitter run.

    `section` is where it writes, as a key path into the profile: ("friction",),
    ("polymers", "PP"), ("molds", "A"). `params` holds its scalar estimates and `curves`
    its curves, keyed by the profile names; `extra` holds non-parameter entries of the
    section (a mold's `polymer` id, say). Only the keys given here are written: others
    already in that section are kept.
    """

    subsystem: str
    section: tuple[str, ...]
    params: dict[str, Estimate]
    curves: dict[str, CurveEstimate] = field(default_factory=dict)
    extra: dict[str, Any] = field(default_factory=dict)
    method: str = ""
    metrics: dict[str, float] = field(default_factory=dict)
    correlations: dict[tuple[str, str], float] = field(default_factory=dict)
    warnings: tuple[str, ...] = ()
    segments: tuple[Segment, ...] = ()
    uses: tuple[str, ...] = ()  # profile values and channels it relied on
    ok: bool = True
    plot_data: Any = None  # whatever `plotter` needs; not serialised
    # the fitter's judgement of its own result (`imm_ident.fitters.core.checks`): every
    # check it ran, and the one-line reason when one failed (then ok is False)
    checks: tuple[Any, ...] = ()
    failure: str | None = None
    # the identifiability account (issue 15): the fit's least-squares problems as the fitter
    # recorded them (`fitters.core.sensitivity`; objectives, not serialised), and the
    # account `imm_ident.identifiability.account` makes of them, by parameter name
    problems: tuple[Any, ...] = ()
    identifiability: dict[str, Any] = field(default_factory=dict)
    # further sections the same estimation writes, in the same atomic write (the pump's
    # volume balance writes the oil moduli it fitted jointly with eta_vol): each with its
    # own `section`, `params` and `extra`; their metrics, warnings and checks are this one's
    also: tuple["FitResult", ...] = ()

    def section_values(self) -> dict[str, Any]:
        """The YAML-shaped entries this fit writes into its section."""
        out: dict[str, Any] = dict(self.extra)
        for name, est in self.params.items():
            out[name] = est.to_profile(self.subsystem.replace("-", "_"))
        for name, cur in self.curves.items():
            out[name] = cur.to_profile(self.subsystem.replace("-", "_"))
        return out

    def key_correlations(self) -> dict[str, float]:
        """The correlations between parameters this fit writes, `KEY:KEY` by their key
        paths (the `fits` record's `correlations`). A fitter's name is the parameter's
        own, a nested one's last part (`beta0` for `bulk_modulus.beta0`) when that is
        unique, or `ln_NAME` for a parameter fitted as its logarithm (to first order the
        same correlation); pairs of other names (nuisance parameters) are left out."""
        own = {n: n for n in (*self.params, *self.nested_params())}
        for dotted in self.nested_params():
            last = dotted.rsplit(".", 1)[-1]
            if sum(d.rsplit(".", 1)[-1] == last for d in self.nested_params()) == 1:
                own.setdefault(last, dotted)

        def key(name: str) -> str | None:
            found = own.get(name) or (own.get(name[3:]) if name.startswith("ln_") else None)
            return None if found is None else ".".join((*self.section, found))

        out: dict[str, float] = {}
        for (a, b), r in self.correlations.items():
            ka, kb = key(a), key(b)
            if ka and kb and ka != kb and math.isfinite(r):
                out[f"{ka}:{kb}"] = float(max(-1.0, min(1.0, r)))
        return out

    def more_sections(self) -> list[tuple[tuple[str, ...], dict[str, Any]]]:
        """(section, values) of each further section this fit writes (`also`)."""
        return [(r.section, r.section_values()) for r in self.also]

    def nested_params(self) -> dict[str, dict[str, Any]]:
        """Parameter mappings nested in `extra` (`bulk_modulus.beta0`, ...), by dotted name."""
        return nested_parameters(self.extra)

    def to_json(self) -> dict[str, Any]:
        return {
            "subsystem": self.subsystem,
            "section": ".".join(self.section),
            "ok": self.ok,
            "failure": self.failure,
            "method": self.method,
            "params": {k: {"value": v.value, "unit": v.unit, "stderr": v.stderr, "note": v.note} for k, v in self.params.items()},
            "curves": {k: c.to_profile(self.subsystem) for k, c in self.curves.items()},
            "metrics": self.metrics,
            "correlations": {f"{a}:{b}": c for (a, b), c in self.correlations.items()},
            "warnings": list(self.warnings),
            "segments": [s.__dict__ for s in self.segments],
            "uses": list(self.uses),
            "checks": [{"name": c.name, "passed": c.passed, "detail": c.detail} for c in self.checks],
            "identifiability": {k: a.to_json() for k, a in self.identifiability.items()},
            **({"also": [{"section": ".".join(r.section), "values": r.section_values()} for r in self.also]} if self.also else {}),
        }

    def report(self) -> str:
        """A text report in the manner of lmfit's fit_report."""
        lines = [f"[[Fit: {self.subsystem} -> {'.'.join(self.section)}]]"]
        if self.method:
            lines.append(f"    method       = {self.method}")
        for k, v in self.metrics.items():
            lines.append(f"    {k:<12} = {v:.6g}" if isinstance(v, float) else f"    {k:<12} = {v}")
        if self.segments:
            logs = sorted({s.log for s in self.segments})
            lines.append(f"    segments     = {len(self.segments)} in {len(logs)} log(s)")
        lines.append("[[Parameters]]")
        for name, e in self.params.items():
            if e.stderr is not None and math.isfinite(e.stderr) and e.value != 0:
                rel = abs(e.stderr / e.value) * 100
                lines.append(f"    {name:<22} {e.value: .6g} +/- {e.stderr:.3g} ({rel:.2f}%) [{e.unit}]")
            else:
                lines.append(f"    {name:<22} {e.value: .6g} +/- {'n/a' if e.stderr is None else e.stderr} [{e.unit}]" + (f"  ({e.note})" if e.note else ""))
        for name, d in self.nested_params().items():
            v, se = d.get("value"), d.get("stderr")
            err = "n/a" if se is None else f"{se:.3g}"
            lines.append(f"    {name:<22} {v: .6g} +/- {err} [{d.get('unit', '')}]" + (f"  ({d['note']})" if d.get("note") else ""))
        for r in self.also:
            for name, d in r.nested_params().items():
                v, se = d.get("value"), d.get("stderr")
                err = "n/a" if se is None else f"{se:.3g}"
                lines.append(f"    {'.'.join(r.section) + '.' + name:<22} {v: .6g} +/- {err} [{d.get('unit', '')}]" + (f"  ({d['note']})" if d.get("note") else ""))
        for name, c in self.curves.items():
            lines.append(f"    {name:<22} curve, {len(c.x)} knots over {min(c.x):.4g}..{max(c.x):.4g} [{c.x_unit}] -> [{c.y_unit}]")
        if self.correlations:
            lines.append("[[Correlations]] (unreported correlations are < 0.5)")
            for (a, b), r in sorted(self.correlations.items(), key=lambda kv: -abs(kv[1])):
                if abs(r) >= 0.5:
                    lines.append(f"    C({a}, {b}) = {r:+.4f}")
        if self.identifiability:
            lines.append("[[Identifiability]] (95 % intervals)")
            units = {k: e.unit for k, e in self.params.items()}
            lines.extend(f"    {a.line(k, units.get(k, ''))}" for k, a in self.identifiability.items())
            todo = [(k, a.next_experiment) for k, a in self.identifiability.items() if a.status != "determined" and a.next_experiment]
            if todo:
                lines.append("[[Next]] what would inform the parameters not determined")
                lines.extend(f"    {k}: {text}" for k, text in todo)
        if self.uses:
            lines.append("[[Uses]] " + ", ".join(self.uses))
        if self.warnings:
            lines.append("[[Warnings]]")
            lines.extend(f"    - {w}" for w in self.warnings)
        if self.checks:
            lines.append("[[Checks]]")
            lines.extend(f"    {c.line()}" for c in self.checks)
        if self.failure:
            lines.append(f"[[Refused]] {self.failure}")
        return "\n".join(lines)


class Fitter(Protocol):
    """The contract: configure in __init__, work in fit."""

    subsystem: str
    experiments: tuple[str, ...]  # the experiment kinds it takes

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult: ...

    def plot(self, result: FitResult, outdir: Path) -> list[Path]: ...


def get_fitter(subsystem: str, drive: str | None = None, **options: Any) -> Fitter:
    """The fitter the registry (`imm_ident.registry`) declares for `subsystem` (cli.md
    names) on a `drive` machine (None: the fitter's first entry), configured with
    `options`."""
    from imm_ident import registry

    try:
        entry = registry.fitter(subsystem, drive)
    except KeyError:
        if subsystem in registry.fitter_names():
            drives = ", ".join(d for f in registry.FITTERS if f.name == subsystem for d in f.drives)
            raise BadInput(f"fitter '{subsystem}' is not one of a {drive} machine (it fits {drives} machines)") from None
        raise BadInput(f"unknown subsystem '{subsystem}' (one of: {', '.join(registry.fitter_names())})") from None
    module = entry.implementation.split(":")[0]
    try:
        fitter_cls = registry.load(entry.implementation)
    except ModuleNotFoundError as exc:
        if exc.name == module:
            from imm_ident.errors import NotImplementedYet

            raise NotImplementedYet(f"fitter '{subsystem}' is not implemented yet") from None
        raise
    unknown = [k for k in options if k not in entry.options]
    if unknown:
        raise BadInput(f"fitter '{subsystem}' has no option {', '.join(unknown)} (its options: {', '.join(entry.options) or 'none'})")
    return fitter_cls(**options)


def dumps(obj: Any) -> str:
    """JSON with NaN/inf turned into null."""

    def clean(o: Any) -> Any:
        if isinstance(o, float) and not math.isfinite(o):
            return None
        if isinstance(o, dict):
            return {str(k): clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o

    return json.dumps(clean(obj), indent=2)
