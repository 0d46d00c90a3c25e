"""The operating point of a plan: the profile's values, completed by nominal ones.

`operating_point(profile, have)` returns the profile as the simulator reads it, with
every fitted value the profile lacks taken from `nominal.yaml` (the list of keys it
took says so), the molds the `--have` injections name added with a fill start, fill
end and filling resistance read off those logs, and the `Parameter`s the plan designs
for: every fitted scalar, and each knot of the fitted curves, with its value, the scale
the criterion measures it in and its prior standard error.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import ProfileError

NOMINAL_FILE = Path(__file__).with_name("nominal.yaml")


@dataclass(frozen=True)
class Parameter:
    """One parameter the plan designs for (SI).

    key : dotted profile key; a curve knot is `section.curve.y[i]` (`pump.eta_hm.y[2]`)
    value : the operating point
    scale : what the criterion divides it by (|value|, or a typical size where that is 0)
    prior : standard error before any log (the profile's, else the nominal share of scale)
    unit : SI unit as the profile spells it
    assumed : the value is nominal (`nominal.yaml`), not the profile's
    """

    key: str
    value: float
    scale: float
    prior: float
    unit: str
    assumed: bool = False

    @property
    def section(self) -> str:
        parts = self.key.split(".")
        return ".".join(parts[:2]) if parts[0] in ("molds", "polymers") else parts[0]


@dataclass(frozen=True)
class OperatingPoint:
    """The profile completed for simulation, the parameters, and what was assumed."""

    profile: dict
    parameters: tuple[Parameter, ...]
    assumed: dict[str, str]  # key -> "value unit (source)"
    limits: dict[str, float]
    molds: tuple[str, ...]
    polymers: tuple[str, ...]
    notes: tuple[str, ...] = field(default=())

    def index(self, key: str) -> int:
        return [p.key for p in self.parameters].index(key)


@lru_cache(maxsize=1)
def nominal_table() -> dict[str, dict[str, Any]]:
    from ruamel.yaml import YAML

    return YAML(typ="safe").load(NOMINAL_FILE.read_text())


# ---- profile access by dotted key ------------------------------------------------------------
def _split(key: str) -> tuple[list[str], int | None]:
    """('pump.eta_hm.y[2]') -> (['pump', 'eta_hm'], 2); ('friction.d_c') -> (['friction', 'd_c'], None)."""
    if key.endswith("]"):
        head, _, idx = key[:-1].rpartition(".y[")
        return head.split("."), int(idx)
    return key.split("."), None


def _node(profile: Mapping, path: Sequence[str]) -> Any:
    """The entry at `path`, None where the profile has none."""
    node: Any = profile
    for part in path:
        if not isinstance(node, Mapping) or part not in node:
            return None
        node = node[part]
    return node


def get_value(profile: Mapping, key: str) -> float | None:
    path, knot = _split(key)
    node = _node(profile, path)
    if node is None:
        return None
    if knot is not None:
        return float(node["y"][knot])
    if isinstance(node, Mapping):
        node = node.get("value")
    return None if node is None else float(node)


def set_value(profile: dict, key: str, value: float, unit: str | None = None) -> None:
    """Write `value` at `key` in place (the sections on the way made where missing)."""
    path, knot = _split(key)
    node = profile
    for part in path[:-1]:
        node = node.setdefault(part, {})
    if knot is not None:
        node[path[-1]]["y"][knot] = float(value)
        return
    entry = node.get(path[-1])
    if isinstance(entry, dict):
        entry["value"] = float(value)
    else:
        node[path[-1]] = {"value": float(value), "unit": unit or "", "source": "given"}


def with_values(profile: dict, keys: Sequence[str], values: Sequence[float]) -> dict:
    """A copy of `profile` with `values` at `keys`."""
    out = copy.deepcopy(profile)
    for k, v in zip(keys, values):
        set_value(out, k, v)
    return out


def get_stderr(profile: Mapping, key: str) -> float | None:
    path, knot = _split(key)
    node = _node(profile, path)
    se = node.get("stderr") if isinstance(node, Mapping) else None
    if knot is not None:
        return float(se[knot]) if isinstance(se, Sequence) and knot < len(se) and se[knot] is not None else None
    return None if se is None else float(se)


def unit_of(drive: str, key: str) -> str:
    """The profile unit of `key` from the schema's glossary; a curve knot's y unit."""
    from imm_ident.profile import schema

    path, knot = _split(key)
    if knot is not None:
        return ""
    try:
        return schema.glossary_entry(drive, ".".join(path))[0]
    except (KeyError, AttributeError):
        return ""


# ---- the servo machine's parameters -------------------------------------------------------------
SERVO_SCALARS = ("friction.d_v", "friction.d_q", "friction.d_c", "friction.v_t0", "pump.eta_vol0", "pump.eta_voln",
                 "pump.inertia", "pump.d_c_mot", "pump.d_v_mot", "pump.dead_time", "oil.supply_line.beta0",
                 "oil.supply_line.beta1", "oil.supply_line.beta2")
POLYMER_SCALARS = ("flow_index", "bulk_modulus.beta0", "bulk_modulus.beta1", "bulk_modulus.beta2", "screw_stiffness")
MOLD_SCALARS = ("fill_start", "fill_end", "r_fz", "t_fz1", "t_fz2")
#: knots of a nominal eta_hm curve, as shares of the largest pressure
ETA_HM_KNOTS = (0.0, 0.25, 0.5, 1.0)
#: knots of a nominal r_no(x) curve over the filling stroke (shares from the fill end)
R_NO_KNOTS = (0.0, 0.1, 0.4, 0.7, 1.0)


def _nominal(drive: str, key: str) -> dict[str, Any]:
    table = nominal_table()[drive]
    generic = key
    parts = key.split(".")
    if parts[0] in ("molds", "polymers"):
        generic = ".".join([parts[0], "*", *parts[2:]])
    return table[generic]


def _limits(drive: str, profile: Mapping, given: Mapping[str, float]) -> dict[str, float]:
    """The machine's limits [SI]: `--limits` first, then the nominal table's."""
    table = nominal_table()[drive]
    lim = {k.split(".", 1)[1]: float(v["value"]) for k, v in table.items() if k.startswith("limits.")}
    c = lambda name: float(get_value(profile, f"constants.{name}"))  # noqa: E731
    if drive == "servo_pump":
        lim["stroke"] = lim.pop("stroke_share") * c("cylinder_volume_at_zero") / c("cylinder_area")
    else:
        lim["stroke"] = lim.pop("stroke_share") * c("actuator_volume_at_zero") / c("actuator_area")
    lim.update({k: float(v) for k, v in given.items()})
    if drive == "servo_pump" and "speed_max" not in lim:
        eta = get_value(profile, "pump.eta_voln") or _nominal(drive, "pump.eta_voln")["value"]
        lim["speed_max"] = lim["pump_speed_max"] * c("pump_displacement") * eta / (2.0 * c("cylinder_area"))
    return lim


def _share_base(of: str, profile: Mapping, lim: Mapping[str, float], mold_r_end: float | None) -> float:
    c = lambda name: float(get_value(profile, f"constants.{name}"))  # noqa: E731
    if (profile.get("machine") or {}).get("drive") == "valve":
        from imm_ident.plan.valve import share_base

        return share_base(of, profile)
    force = 2.0 * c("cylinder_area") * lim["pressure_max"]
    return {
        "force": force,
        "force_per_speed": force / lim["speed_max"],
        "force_per_speed_squared": force / lim["speed_max"] ** 2,
        "displacement": c("pump_displacement") / 4.0e-5,
        "r_no_end": mold_r_end if mold_r_end is not None else math.nan,
    }[of]


def _scalar(drive: str, profile: dict, key: str, lim, assumed: dict, r_end: float | None = None) -> Parameter | None:
    """The parameter at `key`: the profile's value, else the nominal one (recorded in `assumed`)."""
    nom = _nominal(drive, key)
    unit = unit_of(drive, key)
    v = get_value(profile, key)
    is_assumed = v is None
    if is_assumed:
        v = float(nom["value"]) if "value" in nom else float(nom["share"]) * _share_base(nom["of"], profile, lim, r_end)
        set_value(profile, key, v, unit)
        assumed[key] = f"{v:.4g} {unit} ({nom['source']})".replace("  ", " ")
    if float(nom.get("prior", 1.0)) == 0.0:
        return None  # held at its value: not designed for (nominal.yaml says why)
    scale = abs(v) if v != 0.0 else 1.0
    se = get_stderr(profile, key)
    prior = se if (se is not None and se > 0 and not is_assumed) else float(nom.get("prior", 1.0)) * scale
    return Parameter(key, float(v), scale, prior, unit, is_assumed)


def _curve(drive: str, profile: dict, key: str, nominal_key: str | None, xs: Sequence[float], ys: Sequence[float],
           x_unit: str, y_unit: str, assumed: dict, source: str) -> list[Parameter]:
    """One parameter per knot of the curve at `key` (made from xs, ys where the profile has none)."""
    path, _ = _split(key + ".y[0]")
    node: Any = profile
    for part in path[:-1]:
        node = node.setdefault(part, {})
    entry = node.get(path[-1])
    is_assumed = not (isinstance(entry, Mapping) and "y" in entry)
    if is_assumed:
        entry = {"x": [float(x) for x in xs], "y": [float(y) for y in ys], "x_unit": x_unit, "y_unit": y_unit,
                 "interpolation": "pchip", "source": "given"}
        node[path[-1]] = entry
        assumed[key] = f"{len(xs)} knots at {', '.join(f'{y:.3g}' for y in ys)} {y_unit} ({source})"
    else:
        entry = dict(entry, y=[float(y) for y in entry["y"]], x=[float(x) for x in entry["x"]])
        node[path[-1]] = entry
    prior_rel = float(_nominal(drive, nominal_key)["prior"]) if nominal_key else 1.0
    se = entry.get("stderr") if not is_assumed else None
    out = []
    for i, y in enumerate(entry["y"]):
        scale = abs(y) if y != 0 else 1.0
        prior = float(se[i]) if isinstance(se, Sequence) and se[i] else prior_rel * scale
        out.append(Parameter(f"{key}.y[{i}]", float(y), scale, prior, y_unit, is_assumed))
    return out


@dataclass(frozen=True)
class MoldGuess:
    """A mold's filling stroke and resistance as an injection log shows them (a nominal
    value for a plan, not a fit: `imm-ident fit filling` finds them properly)."""

    fill_start: float  # [m]
    fill_end: float  # [m]
    r_no: tuple[float, ...]  # [Pa s^n m^-n], median about each of R_NO_KNOTS
    polymer: str | None


def guess_mold(log: Any, profile: Mapping, n: float) -> MoldGuess:
    """The fill start (where the pressure first rises to a third of its filling level), the
    fill end (where the filling speed has fallen to a third of its peak) and the median
    filling resistance of eq. (23) inverted, with q_no = A_ac u during the filling."""
    from imm_ident.models.mold import filling_resistance_from_flow

    c = lambda name: float(get_value(profile, f"constants.{name}"))  # noqa: E731
    x = log["screw_position"]
    t, xs = x.t, x.values
    u = -np.gradient(xs, t)
    if "screw_velocity" in log:
        u = -log["screw_velocity"].at(t)
    k = max(1, int(round(0.005 / max(float(np.median(np.diff(t))), 1e-6))))
    u = np.convolve(u, np.ones(k) / k, mode="same")  # a 5 ms mean: the noise of a differentiated position
    A_ac = math.pi * c("screw_diameter") ** 2 / 4.0
    if "melt_pressure" in log:
        p = log["melt_pressure"].at(t)
    elif "cylinder_pressure" in log:
        p = log["cylinder_pressure"].at(t) * 2.0 * c("cylinder_area") / A_ac  # eq. (1) without friction
    else:
        raise ProfileError(f"{log.name}: an injection without melt or cylinder pressure gives no mold for a plan")
    u_max = float(np.max(u))
    if not u_max > 0:
        raise ProfileError(f"{log.name}: the screw never moves forward, no injection to read a mold from")
    i_peak = int(np.argmax(u > 0.8 * u_max))
    after = np.nonzero(u[i_peak:] < 0.3 * u_max)[0]
    i_end = i_peak + int(after[0]) if after.size else len(t) - 1
    moving = np.nonzero(u[:i_end] > 0.5 * u_max)[0]
    level = float(np.median(p[moving])) if moving.size else float(np.max(p[:i_end + 1]))
    rising = np.nonzero(p[: i_end + 1] > level / 3.0)[0]
    i_start = int(rising[0]) if rising.size else int(moving[0])
    fill = np.arange(i_start, i_end)
    fill = fill[u[fill] > 0.3 * u_max]
    r = filling_resistance_from_flow(A_ac * u[fill], p[fill] + c("ambient_pressure"), c("ambient_pressure"), n, c("nozzle_area"))
    ok = np.isfinite(r) & (r > 0)
    if not ok.any():
        raise ProfileError(f"{log.name}: no filling with pressure and speed to read a filling resistance from")
    x0, x1 = float(xs[i_start]), float(xs[i_end])
    share = (xs[fill][ok] - x1) / (x0 - x1)  # 0 at the fill end, 1 at the fill start
    r = r[ok]
    knots = []
    for k in R_NO_KNOTS:  # the median within 5 % of the stroke about each knot, else the nearest samples
        near = np.abs(share - k) <= 0.05
        knots.append(float(np.median(r[near])) if near.sum() >= 3 else float(r[int(np.argmin(np.abs(share - k)))]))
    return MoldGuess(x0, x1, tuple(knots), log.metadata.get("polymer"))


def _refresh(params: Sequence[Parameter], prof: Mapping) -> list[Parameter]:
    """The parameters at the values `prof` now holds (an assumed one's prior keeps its share)."""
    out = []
    for p in params:
        v = float(get_value(prof, p.key))
        scale = abs(v) if v != 0.0 else 1.0
        out.append(Parameter(p.key, v, scale, p.prior / p.scale * scale if p.assumed else p.prior, p.unit, p.assumed))
    return out


def operating_point(profile: Mapping, have: Sequence[Any] = (), limits: Mapping[str, float] | None = None, *,
                    fit_have: bool = True, say=lambda text: None) -> OperatingPoint:
    """The profile completed for the plan's simulations, with its parameters (module doc);
    with `fit_have` the values it lacks moved to what fits of the `--have` logs give
    (`imm_ident.plan.refit`)."""
    op = _operating_point(profile, have, limits)
    if not (fit_have and have):
        return op
    from imm_ident.plan.refit import refit

    assumed = dict(op.assumed)
    notes = refit(op.profile, have, assumed, say)
    return OperatingPoint(op.profile, tuple(_refresh(op.parameters, op.profile)), assumed, op.limits, op.molds,
                          op.polymers, op.notes + tuple(notes))


def _operating_point(profile: Mapping, have: Sequence[Any] = (), limits: Mapping[str, float] | None = None) -> OperatingPoint:
    drive = (profile.get("machine") or {}).get("drive")
    prof = copy.deepcopy(dict(profile))
    assumed: dict[str, str] = {}
    if drive == "valve":
        from imm_ident.plan.valve import valve_parameters

        lim = _limits(drive, prof, limits or {})
        params, notes = valve_parameters(prof, assumed)
        return OperatingPoint(prof, tuple(params), assumed, lim, (), (), tuple(notes))
    lim = _limits(drive, prof, limits or {})
    params: list[Parameter] = []
    for key in SERVO_SCALARS:
        p = _scalar(drive, prof, key, lim, assumed)
        if p is not None:
            params.append(p)
    p_top = lim["pressure_max"]
    params += _curve(drive, prof, "pump.eta_hm", "pump.eta_hm", [s * p_top for s in ETA_HM_KNOTS],
                     [_nominal(drive, "pump.eta_hm")["value"]] * len(ETA_HM_KNOTS), "Pa", "1", assumed,
                     _nominal(drive, "pump.eta_hm")["source"])
    notes: list[str] = []
    polymers = list((prof.get("polymers") or {}).keys())
    guesses: dict[str, list[MoldGuess]] = {}
    n_guess = get_value(prof, f"polymers.{polymers[0]}.flow_index") if polymers else None
    n_guess = n_guess or _nominal(drive, "polymers.*.flow_index")["value"]
    for log in have:
        mold = log.metadata.get("mold")
        if log.metadata.get("experiment") == "injection" and mold and mold not in (profile.get("molds") or {}):
            guesses.setdefault(mold, []).append(guess_mold(log, prof, n_guess))
        poly = log.metadata.get("polymer")
        if poly and poly not in polymers and log.metadata.get("experiment") in ("injection", "melt_cushion"):
            polymers.append(poly)
    for poly in polymers:
        for key in POLYMER_SCALARS:
            p = _scalar(drive, prof, f"polymers.{poly}.{key}", lim, assumed)
            if p is not None:
                params.append(p)
    for mold, gs in guesses.items():
        g = MoldGuess(float(np.median([x.fill_start for x in gs])), float(np.median([x.fill_end for x in gs])),
                      tuple(float(v) for v in np.median([x.r_no for x in gs], axis=0)), gs[0].polymer)
        m = prof.setdefault("molds", {}).setdefault(mold, {})
        m.setdefault("polymer", g.polymer or (polymers[0] if polymers else "unknown"))
        for key, v in (("fill_start", g.fill_start), ("fill_end", g.fill_end)):
            m[key] = {"value": v, "unit": "m", "source": "given"}
            assumed[f"molds.{mold}.{key}"] = f"{v * 1e3:.1f} mm (read off the --have injections of mold {mold})"
        m["_r_no"] = g.r_no
    molds = list((prof.get("molds") or {}).keys())
    for mold in molds:
        m = prof["molds"][mold]
        r_end = m.pop("_r_no", None)
        for key in ("fill_start", "fill_end"):
            if get_value(prof, f"molds.{mold}.{key}") is None:
                raise ProfileError(f"molds.{mold}.{key} is missing: a plan needs the mold's filling stroke (give it, or an "
                                   f"injection into mold {mold} with --have)")
        x0, x1 = get_value(prof, f"molds.{mold}.fill_start"), get_value(prof, f"molds.{mold}.fill_end")
        params += [p for p in (_scalar(drive, prof, f"molds.{mold}.{k}", lim, assumed) for k in ("fill_start", "fill_end")) if p]
        xs = [x1 + s * (x0 - x1) for s in R_NO_KNOTS]
        if r_end is None and "r_no_x" not in m:
            raise ProfileError(f"molds.{mold}.r_no_x is missing: a plan needs the mold's filling resistance (give it, or an "
                               f"injection into mold {mold} with --have)")
        params += _curve(drive, prof, f"molds.{mold}.r_no_x", None, xs, list(r_end or ()), "m", "Pa s^n m^-n",
                         assumed, f"eq. (23) inverted on the --have injections of mold {mold}, the median about each knot")
        r_end = float(prof["molds"][mold]["r_no_x"]["y"][0])
        for key in ("r_fz", "t_fz1", "t_fz2"):
            p = _scalar(drive, prof, f"molds.{mold}.{key}", lim, assumed, r_end=r_end)
            if p is not None:
                params.append(p)
    if not molds:
        notes.append("no mold in the profile or the --have logs: no injection can be planned, the molds' parameters "
                     "are not in this plan (give an injection into each mold with --have)")
    return OperatingPoint(prof, tuple(params), assumed, lim, tuple(molds), tuple(polymers), tuple(notes))
