"""One machine's trend and a fleet's: every series of each machine charted."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

from imm_ident.errors import BadInput
from imm_ident.trend.charts import Alarm, FALSE_ALARM_RATE, K, LAMBDA, chart, symptoms
from imm_ident.trend.profiles import Dated, Machine, Track, Uncharted, group, tracks_of


@dataclass
class MachineTrend:
    machine: str
    drive: str
    baseline: Dated
    profiles: list[Dated]
    tracks: list[Track]
    uncharted: list[Uncharted]
    false_alarm_rate: float
    alpha: float  # per charted series
    alarms: list[Alarm]
    symptoms: list[dict[str, Any]]
    unexplained: list[Alarm]

    def to_json(self) -> dict[str, Any]:
        def arr(a):
            return None if a is None else [float(v) for v in a]

        return {
            "machine": self.machine, "drive": self.drive,
            "baseline": {"profile": str(self.baseline.path), "created": self.baseline.created},
            "profiles": [{"profile": str(d.path), "created": d.created} for d in self.profiles],
            "false_alarm_rate": self.false_alarm_rate, "alpha_per_parameter": self.alpha,
            "chart": {"ewma_lambda": LAMBDA, "cusum_k": K},
            "alarms": [a.to_json() for a in self.alarms],
            "symptoms": self.symptoms,
            "unexplained": [a.parameter for a in self.unexplained],
            "parameters": [{
                "parameter": t.name, "unit": t.unit, "x": t.x, "x_unit": t.x_unit,
                "baseline": {"value": t.base_value, "stderr": t.base_stderr},
                "profiles": [str(d.path) for d in t.profiles], "value": arr(t.values), "stderr": arr(t.stderr),
                "z": arr(t.z), "ewma": arr(t.ewma), "ewma_limit": arr(t.ewma_limit), "ewma_L": t.L,
                "cusum_hi": arr(t.cusum_hi), "cusum_lo": arr(t.cusum_lo), "cusum_h": t.h,
                "dropped": [{"profile": str(p), "reason": r} for p, r in t.dropped],
                "alarm": None if t.alarm is None else t.alarm.to_json(),
            } for t in self.tracks],
            "not_charted": [{"parameter": u.parameter, "reason": u.reason} for u in self.uncharted],
        }


def trend_machine(machine: Machine, *, false_alarm_rate: float = FALSE_ALARM_RATE) -> MachineTrend:
    """Chart every fitted parameter of one machine's profiles."""
    tracks, uncharted = tracks_of(machine)
    alpha = false_alarm_rate / max(1, len(tracks))
    for t in tracks:
        chart(t, alpha)
    alarms = [t.alarm for t in tracks if t.alarm is not None]
    seen, unexplained = symptoms(alarms)
    return MachineTrend(machine.machine, machine.drive, machine.baseline, machine.profiles, tracks, uncharted,
                        false_alarm_rate, alpha, alarms, seen, unexplained)


def trend(paths: Sequence[str | Path], *, baseline: str | Path | None = None,
          false_alarm_rate: float = FALSE_ALARM_RATE) -> list[MachineTrend]:
    """`imm-ident trend`: every machine of the profiles given, charted."""
    if not 0.0 < false_alarm_rate < 1.0:
        raise BadInput(f"--false-alarm-rate must lie between 0 and 1, got {false_alarm_rate}")
    return [trend_machine(m, false_alarm_rate=false_alarm_rate) for m in group(paths, baseline)]
