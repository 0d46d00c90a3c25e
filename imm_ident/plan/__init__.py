"""`imm-ident plan`: which experiments to run on a machine, and what they will determine (issue 16).

    plan = make_plan(profile, have=[log, ...], limits={...}, budget_s=3600, criterion="d")
    write_plan(plan, out_dir)          # DIR/plan.yaml: a recipe plus the experiment sheet
    plan.to_json()

The steps: the operating point (`operating`: the profile's values, nominal ones where it
has none, the molds of the `--have` injections; `refit`: moved to what fits of the
`--have` logs give), the candidates (`candidates`, the valve machine's in `valve`), the
Fisher information of the prior, of the `--have` logs and of each candidate (`fisher`),
the greedy choice (`design`), and the sheet (`sheet`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Sequence

import numpy as np

from imm_ident.errors import BadInput, ProfileError
from imm_ident.plan.candidates import Candidate
from imm_ident.plan.operating import OperatingPoint, Parameter

__all__ = ["Plan", "PlannedExperiment", "make_plan"]


@dataclass(frozen=True)
class PlannedExperiment:
    step: int
    candidate: Candidate
    informs: tuple[str, ...]


@dataclass(frozen=True)
class Plan:
    machine: dict[str, str]
    criterion: str
    budget_s: float
    experiments: tuple[PlannedExperiment, ...]
    parameters: tuple[Parameter, ...]
    stderr_prior: np.ndarray  # [SI], the profile's or nominal
    stderr_before: np.ndarray  # [SI], prior and --have logs
    stderr_after: np.ndarray  # [SI], with the plan
    not_informed: tuple[tuple[str, str], ...]  # (key, why)
    assumed: dict[str, str]
    notes: tuple[str, ...]
    have: tuple[str, ...]
    candidates: int
    seconds: dict[str, float] = field(default_factory=dict)

    @property
    def duration_s(self) -> float:
        return float(sum(e.candidate.duration_s for e in self.experiments))

    def to_json(self) -> dict[str, Any]:
        from imm_ident.plan.sheet import plan_json

        return plan_json(self)


def _prior_information(op: OperatingPoint) -> np.ndarray:
    return np.diag([(p.scale / p.prior) ** 2 for p in op.parameters])


def make_plan(profile: Mapping, *, have: Sequence[Any] = (), limits: Mapping[str, float] | None = None,
              budget_s: float = 3600.0, criterion: str = "d", limits_path: str = "--limits",
              fit_have: bool = True, progress=None) -> Plan:
    """The plan for the machine of `profile` (module doc). `progress(text)` hears of each step."""
    import time

    from imm_ident.plan import candidates as cands
    from imm_ident.plan import design, fisher
    from imm_ident.plan.operating import operating_point

    say = progress or (lambda text: None)
    if criterion not in ("d", "a"):
        raise BadInput(f"--criterion '{criterion}' is not d or a")
    drive = (profile.get("machine") or {}).get("drive")
    t0 = time.perf_counter()
    op = operating_point(profile, have, limits, fit_have=fit_have, say=say)
    cands.check_limits(op.limits, drive, limits_path)
    candidates = cands.servo_candidates(op) if drive == "servo_pump" else cands.valve_candidates(op)
    if not candidates:
        raise BadInput(f"{limits_path}: no experiment fits within the machine's limits")
    shortest = min(c.duration_s for c in candidates)
    if budget_s < shortest:
        raise BadInput(f"--budget {budget_s / 60:g} min is shorter than any experiment (the shortest, "
                       f"{min(candidates, key=lambda c: c.duration_s).name}, takes {shortest / 60:.1f} min)")
    F_prior = _prior_information(op)
    F_have = np.zeros_like(F_prior)
    for log in have:
        say(f"information of {log.name}")
        F_have += fisher.log_information(op, drive, log)
    t1 = time.perf_counter()
    infos = []
    for c in candidates:
        say(f"sensitivities of {c.name}")
        infos.append(fisher.candidate_information(op, drive, c))
    t2 = time.perf_counter()
    F0 = F_prior + F_have
    steps = design.greedy(F0, infos, [c.duration_s for c in candidates], budget_s, criterion)
    F = F0 + sum((infos[s.index] for s in steps), np.zeros_like(F0))
    scales = np.array([p.scale for p in op.parameters])
    se_prior = design.stderr(F_prior) * scales
    se_before = design.stderr(F0) * scales
    se_after = design.stderr(F) * scales
    planned = []
    for k, s in enumerate(steps):
        own = infos[s.index]
        informs = tuple(p.key for j, p in enumerate(op.parameters)
                        if own[j, j] >= F_prior[j, j] and s.stderr_after[j] < (1.0 - design.MIN_GAIN) * s.stderr_before[j])
        planned.append(PlannedExperiment(k + 1, candidates[s.index], informs))
    not_informed = _not_informed(op, F, F_prior, infos, se_after, se_prior)
    machine = {str(k): str(v) for k, v in (profile.get("machine") or {}).items()}
    return Plan(machine, criterion, float(budget_s), tuple(planned), op.parameters, se_prior, se_before, se_after,
                tuple(not_informed), dict(op.assumed), op.notes, tuple(getattr(l, "name", "") for l in have),
                len(candidates), {"have": t1 - t0, "candidates": t2 - t1, "design": time.perf_counter() - t2})


#: a parameter whose standard error the plan and the --have logs bring below this share
#: of its prior's is informed
INFORMED = 0.5


def _not_informed(op: OperatingPoint, F: np.ndarray, F_prior: np.ndarray, infos: Sequence[np.ndarray],
                  se_after: np.ndarray, se_prior: np.ndarray) -> list[tuple[str, str]]:
    """The parameters the plan leaves near their prior, each with the reason."""
    out = []
    total = sum(infos, np.zeros_like(F))
    C = np.linalg.pinv(F, hermitian=True)
    d = np.sqrt(np.clip(np.diag(C), 1e-300, None))
    R = C / np.outer(d, d)
    for j, p in enumerate(op.parameters):
        if se_after[j] <= INFORMED * se_prior[j]:
            continue
        if total[j, j] < 1e-3 * F_prior[j, j]:
            why = "no candidate experiment excites it within the machine's limits"
        else:
            r = R[j].copy()
            r[j] = 0.0
            k = int(np.argmax(np.abs(r)))
            if abs(r[k]) > 0.9:
                why = f"correlated with {op.parameters[k].key} ({r[k]:+.2f}) in every candidate"
            else:
                why = f"the candidates inform it little: its standard error only falls to {se_after[j] / se_prior[j]:.0%} of the prior's"
        out.append((p.key, why))
    return out
