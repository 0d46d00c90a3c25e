"""`imm-ident fit bulk-modulus`: polymer bulk modulus (20) and screw stiffness, or the oil's.

[1] Fröhlich, Kemmetmüller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (the paper, seeds/001).

Two sections, chosen by the logs given (the fit command writes one section per run):

- **melt_cushion logs -> `polymers.<id>`**: `bulk_modulus` (beta0, beta1, beta2 of
  (20), absolute pressure) and `screw_stiffness` r_s (15). With the nozzle closed,
  q_no = 0 and (21) reads

      -v_s = dp_ac/dt (x_s0 + x_s + r_s (p_ac + beta_ac(p_ac))) / beta_ac(p_ac).

  Summed over blocks of samples this is "screw travel = integral of g(p, x) dp", so the
  pressure enters through differences over a block, not through a noisy derivative.
  The melt pressure is the `melt_pressure` channel when the log has one, else it comes
  from the cylinder pressure by the force balance (1) with the fitted friction (2), the
  screw-barrel friction (3)-(4) and the inertia of (5). Cushions of different volume
  separate r_s from beta (one cushion alone cannot: r_s is then taken from the profile,
  or left out with a warning). x_s0 is construction data (`constants.screw_dead_length`);
  with two cushion volumes it is also fitted as a check, reported, not written.
- **dry_run logs (no melt cushion) -> `oil`**: the effective bulk moduli (Remark 2) of
  `cylinder` and `supply_line`, from the volume balance (7), (12), (14) of the phases
  where the pump compresses the oil against the end stop (and every other delivering
  stretch, the pump taking oil back included), with the pump's volumetric efficiency
  (8) from the profile (`fit pump`); the same samples and generalised least squares as
  `fit pump` (imm_ident.fitters.pump.fit_volume_balance).
  Against the end stop both volumes see nearly the same pressure, so only their sum is
  determined: the cylinder's modulus is taken from the profile (a steel chamber, close
  to the oil's own), the supply line's (flexible hoses) is fitted. Melt cushion logs,
  where the chamber volume differs, would separate them, see docs/fitters-servo.md.

This module chooses between them; `polymer` and `oil` are the two fits, `cushions` makes
the melt cushions' samples, `plots` the figures.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any, Sequence

from imm_ident.errors import BadInput
from imm_ident.fitters.base import FitResult
from imm_ident.fitters.bulk_modulus.oil import fit_oil
from imm_ident.fitters.bulk_modulus.plots import plot_bulk_modulus
from imm_ident.fitters.bulk_modulus.polymer import fit_polymer

__all__ = ["BulkModulusFitter"]


class BulkModulusFitter:
    """Polymer bulk modulus (20) and screw stiffness from melt cushions; oil from dry runs."""

    subsystem = "bulk-modulus"
    experiments = ("melt_cushion", "dry_run")

    def __init__(self, *, polymer: str | None = None, t_block: float = 0.1) -> None:
        self.polymer = polymer
        self.t_block = t_block

    def fit(self, logs: Sequence[Any], profile: dict[str, Any]) -> FitResult:
        if not logs:
            raise BadInput("`imm-ident fit bulk-modulus` needs melt_cushion logs (polymer) or dry_run logs (oil)")
        for lg in logs:
            lg.require_experiment("melt_cushion", "dry_run")
        cushions = [lg for lg in logs if lg.experiment == "melt_cushion"]
        dry = [lg for lg in logs if lg.experiment == "dry_run"]
        if cushions:
            res = fit_polymer(cushions, profile, polymer=self.polymer, t_block=self.t_block)
            if dry:
                res = _with_warning(res, f"{len(dry)} dry_run log(s) not used: the oil section comes from a run with the dry runs alone (`imm-ident fit bulk-modulus DRY_RUNS`)")
            return res
        return fit_oil(dry, profile)

    def fit_sections(self, logs: Sequence[Any], profile: dict[str, Any]) -> list[FitResult]:
        """Both sections the logs allow (polymer from melt cushions, oil from dry runs)."""
        out = []
        cushions = [lg for lg in logs if lg.experiment == "melt_cushion"]
        dry = [lg for lg in logs if lg.experiment == "dry_run"]
        if cushions:
            out.append(fit_polymer(cushions, profile, polymer=self.polymer, t_block=self.t_block))
        if dry:
            out.append(fit_oil(dry, profile))
        return out

    def plot(self, result: FitResult, outdir: Path) -> list[Path]:
        return plot_bulk_modulus(result, outdir)


def _with_warning(res: FitResult, text: str) -> FitResult:
    return replace(res, warnings=tuple(res.warnings) + (text,))

