"""The oil compliance fitted jointly with the volumetric efficiency (8), and written.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

In the volume balance (7), (12), (14) the pump's leakage and the compliance of the oil
it compresses trade off: against the end stop only eta_vol(p) / C(p) is seen, with
C = 2 (V_ci0 - A_ci x_s) / beta_ci + V_p / beta_p (Remark 2). The melt cushions, where
the screw moves at high pressure, separate eta_vol from C, and cushions of different
volume the cylinder's share of C from the supply line's. So the moduli the profile lacks
are estimated with eta_vol in one fit (`volume_balance.fit_volume_balance`), and what
that fit determines is written, both sections at once: `pump` and `oil`.

- A modulus the profile gives (a data sheet's, `source: given`) stays fixed; one a
  `bulk-modulus` fit wrote (with a stderr) is held to its value within its stderr; one
  this joint fit wrote before (`source: fit/pump`) is fitted afresh, so that running
  `fit pump` again does not count the same logs twice.
- eta_voln is undetermined when its standard error exceeds `ETA_VOLN_UNDETERMINED`:
  then neither it nor the moduli are written, and the warning names what would
  determine it (the cylinder's modulus from the oil's data sheet, melt cushion logs).
"""

from __future__ import annotations

import math
from typing import Any

from imm_ident.fitters.base import Estimate, FitResult
from imm_ident.fitters.pump.inputs import OIL_PRIORS, oil_poly, priors

__all__ = ["CAVITIES", "ETA_VOLN_UNDETERMINED", "ETA_VOLN_WEAK", "joint_oil", "joint_priors", "modulus_source", "undetermined_warning", "unknown_moduli", "unwritten_bounds"]

CAVITIES = ("cylinder", "supply_line")
UNITS = {"beta0": "Pa", "beta1": "1", "beta2": "1/Pa"}
# 0.02: a 95 % interval of +/- 0.04, as wide as the whole range of industrial gear pumps'
# volumetric efficiency at rated pressure (0.90-0.98, shared/spec/machine-ranges.md,
# section 6): such a value says nothing of the pump
ETA_VOLN_UNDETERMINED = 0.02
# half the bundled recipes' tolerance of eta_voln (0.005): above it, a warning names the
# value that would determine it better
ETA_VOLN_WEAK = 0.0025
OWN = "fit/pump"


def modulus_source(profile: dict[str, Any], cavity: str) -> str | None:
    """The `source` of `oil.<cavity>.beta0` in the profile (None when absent)."""
    node = ((profile.get("oil") or {}).get(cavity) or {}).get("beta0")
    return node.get("source") if isinstance(node, dict) else None


def unknown_moduli(profile: dict[str, Any]) -> dict[str, tuple[float, float, float] | None]:
    """Each cavity's (beta0, beta1, beta2) the balance holds, None for one it fits: absent
    from the profile, or written by this joint fit before."""
    return {c: None if modulus_source(profile, c) == OWN else oil_poly(profile, c) for c in CAVITIES}


def joint_priors(profile: dict[str, Any]) -> dict[str, tuple[float, float]]:
    """The priors of the moduli an earlier `bulk-modulus` fit wrote (not this one's own)."""
    own = {c for c in CAVITIES if modulus_source(profile, c) == OWN}
    return {k: v for k, v in priors(profile, OIL_PRIORS).items() if k.rsplit("_beta", 1)[0] not in own}


def joint_oil(values: dict[str, float], stderr: dict[str, float | None], at_bound: tuple[str, ...], fitted: list[str]) -> tuple[FitResult | None, list[str]]:
    """The `oil` section of the moduli of `fitted` cavities, each written when none of its
    parameters is at a bound and each has a standard error; and a note per one left out."""
    extra: dict[str, Any] = {}
    notes = []
    for cav in fitted:
        names = [f"{cav}_beta0", f"{cav}_beta1"]
        bad = [n for n in names if n in at_bound or stderr.get(n) is None or not math.isfinite(stderr[n])]
        if bad:
            notes.append(f"oil.{cav} not written: {', '.join(bad)} " + ("at a bound of the fit" if set(bad) & set(at_bound) else "without a standard error"))
            continue
        sec = {k: Estimate(values[f"{cav}_{k}"], UNITS[k], stderr[f"{cav}_{k}"]).to_profile("pump") for k in ("beta0", "beta1")}
        sec["beta2"] = Estimate(values[f"{cav}_beta2"], UNITS["beta2"], None, "not fitted: the joint fit is linear in pressure").to_profile("pump")
        extra[cav] = sec
    if not extra:
        return None, notes
    return FitResult(subsystem="pump", section=("oil",), params={}, extra=extra), notes


def unwritten_bounds(checks: list[Any]) -> list[Any]:
    """The volume balance's checks when eta_voln is undetermined and nothing of it or the
    oil is written: a co-fitted modulus at a bound is then one more sign of the trade-off
    (the warning says so), not a value written wrong; it is kept as a passed check."""
    from dataclasses import replace

    return [replace(c, passed=True, detail=c.detail + " (oil not written)") if not c.passed and c.name == "bounds" and "eta_vol" not in c.detail else c
            for c in checks]


def undetermined_warning(value: float, stderr: float | None, fitted: list[str], corr: dict[tuple[str, str], float], cushions: bool = True) -> str:
    """The one line that says eta_voln is not determined and what would determine it."""
    se = "no standard error" if stderr is None else f"+/- {stderr:.2g}"
    worst = max(((abs(r), a if b == "eta_voln" else b) for (a, b), r in corr.items() if "eta_voln" in (a, b) and "beta" in a + b), default=None)
    why = f" (correlation {worst[0]:.2f} with {worst[1].replace('_beta', '.beta')})" if worst else ""
    if "cylinder" in fitted:
        todo = ("give oil.cylinder in the profile (a steel chamber: the oil's data-sheet modulus, about 1.2e9 Pa rising "
                "about 6 Pa/Pa), then " + ("the cushions separate" if cushions else "melt_cushion logs would separate") + " eta_vol from the supply line's")
    else:
        todo = "add melt_cushion logs (the screw moving at high pressure separates eta_vol from the supply line's compliance) or give oil.supply_line"
    return (f"eta_voln = {value:.4g} {se} is not determined by these logs: it trades with the oil compliance fitted alongside "
            f"({', '.join('oil.' + c for c in fitted)}){why}; eta_voln, p_voln and the oil not written; {todo}")
