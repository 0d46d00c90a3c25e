"""What a simulation returns: one object with named signals (python-control style)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Response:
    """Time `t` [s] and named signals in SI (pressures absolute unless named `_gauge`).

    `events` maps an event name (`end_stop`, `melt_contact`, `fill_end`, `switch_over`,
    ...) to the time it happened [s]; `phases` lists (name, t_start, t_end).
    """

    t: np.ndarray
    signals: dict[str, np.ndarray]
    events: dict[str, float] = field(default_factory=dict)
    phases: tuple[tuple[str, float, float], ...] = ()
    meta: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]

    def to_pandas(self):
        import pandas as pd

        return pd.DataFrame(self.signals, index=pd.Index(self.t, name="time"))

    def plot(self, names: list[str] | None = None, ax=None):
        """One axis per signal, phases shaded; returns the figure.

        A matplotlib `Figure` on an Agg canvas of its own: it needs no display and leaves
        pyplot and the process's backend alone; `fig.savefig(...)` writes it, a notebook
        shows it when it is a cell's value.
        """
        from imm_ident.plotting import subplots

        names = list(self.signals) if names is None else names
        fig, axes = subplots(len(names), 1, sharex=True, squeeze=False, figsize=(8, 1.8 * len(names)))
        for a, name in zip(axes[:, 0], names):
            a.plot(self.t, self.signals[name], lw=1)
            a.set_ylabel(name, fontsize=8)
            for i, (_, t0, t1) in enumerate(self.phases):
                a.axvspan(t0, t1, color=f"C{i % 10}", alpha=0.08)
        axes[-1, 0].set_xlabel("time [s]")
        fig.tight_layout()
        return fig
