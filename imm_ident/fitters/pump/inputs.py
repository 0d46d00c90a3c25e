"""What the pump's volume balance takes from the profile besides the constants.

The oil's effective bulk moduli (Remark 2 of [1]: beta0, beta1, beta2 of a cavity), the
priors of values an earlier fit wrote with a standard error, and the coefficient of the
valve drop (13a) fully open.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).
"""

from __future__ import annotations

import math
from typing import Any

from imm_ident.fitters.core.access import has_value, value
from imm_ident.fitters.core.upstream import defaults

__all__ = ["ETA_PRIORS", "OIL_PRIORS", "oil_poly", "priors", "valve_drop_coefficient"]


def oil_poly(profile: dict[str, Any], cavity: str) -> tuple[float, float, float] | None:
    """beta0, beta1, beta2 of `oil.<cavity>` in the profile, or None when absent."""
    keys = [("oil", cavity, k) for k in ("beta0", "beta1", "beta2")]
    if not all(has_value(profile, k) for k in keys):
        return None
    return tuple(value(profile, k, needed_by="pump") for k in keys)  # type: ignore[return-value]


def priors(profile: dict[str, Any], paths: dict[str, tuple[str, ...]]) -> dict[str, tuple[float, float]]:
    """`fit_volume_balance`'s priors: {name: (value, stderr)} for each profile value of
    `paths` ({name: key path}) that carries a standard error (fitted by an earlier fit).
    A value without one (a data sheet's, a default) is not among them: it stays fixed."""
    out = {}
    for name, path in paths.items():
        node: Any = profile
        try:
            for k in path:
                node = node[k]
            value, err = float(node["value"]), float(node["stderr"])
        except (KeyError, TypeError, ValueError):
            continue
        if math.isfinite(err) and err > 0:
            out[name] = (value, err)
    return out


OIL_PRIORS = {f"{cav}_{k}": ("oil", cav, k) for cav in ("cylinder", "supply_line") for k in ("beta0", "beta1")}
ETA_PRIORS = {k: ("pump", k) for k in ("eta_vol0", "eta_voln")}


def valve_drop_coefficient(profile: dict[str, Any]) -> float | None:
    """k of the valve drop p_p - p_ci = k Q |Q| [Pa s^2/m^6], eq. (13a) fully open, or None."""
    keys = ("constants.valve_contraction", "constants.valve_area")
    if not all(has_value(profile, k) for k in keys):
        return None
    aA = value(profile, keys[0], needed_by="pump") * value(profile, keys[1], needed_by="pump")
    # the density enters the valve drop only; without one, the sourced default
    rho = value(profile, "oil.density", needed_by="pump", default=defaults()["oil.density"].value)
    return rho / (2.0 * aA * aA) if aA > 0 else None
