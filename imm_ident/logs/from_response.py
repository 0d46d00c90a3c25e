"""A simulated `Response` as the machine's log: the one response-to-log adapter.

Both simulators (`imm_ident.sim.servo`, `imm_ident.sim.valve`) return a `Response`
with absolute pressures; a log holds canonical channels in SI with GAUGE pressures
(logs.md). Each simulator says which of its signals a log holds (its `LOG_CHANNELS`,
name -> SI unit) and which of them are pressures; this module does the conversion.
"""

from __future__ import annotations

from typing import Any, Collection, Iterable, Mapping

import numpy as np

from imm_ident.errors import BadInput
from imm_ident.logs.model import Channel, Log

#: the experiment words of logs.md a response's meta may carry into the log's metadata
METADATA_KEYS = ("experiment", "machine", "mold", "polymer")


def response_to_log(response: Any, names: Iterable[str], units: Mapping[str, str], *, pressures: Collection[str],
                    ambient_pressure: float, source: str, metadata: Mapping[str, Any] | None = None) -> Log:
    """The canonical `Log` of a simulated run.

    Parameters
    ----------
    response : an `imm_ident.sim.response.Response` (time [s], signals in SI, pressures
        absolute)
    names : the signals to log, in order; each must be in the response
    units : SI unit of each canonical channel
    pressures : the names that are pressures: logged as gauge, absolute minus
        `ambient_pressure`
    ambient_pressure : p0 [Pa]
    source : the channels' `source` (what made them)
    metadata : experiment words (experiment, machine, mold, polymer; None values are
        left out); those it does not give come from the response's meta

    Returns
    -------
    imm_ident.logs.Log, `format="sim"`, no path
    """
    md = {k: str(response.meta[k]) for k in METADATA_KEYS if response.meta.get(k)}
    md.update({str(k): str(v) for k, v in (metadata or {}).items() if v is not None})
    t = np.asarray(response.t, dtype=float)
    channels = {}
    for name in names:
        if name not in response.signals:
            raise BadInput(f"response has no signal '{name}'")
        values = np.asarray(response.signals[name], dtype=float)
        if name in pressures:
            values = values - float(ambient_pressure)  # logs hold gauge pressure
        channels[name] = Channel(name=name, t=t, values=values, source=source, unit=units.get(name, ""))
    return Log(path=None, format="sim", metadata=md, channels=channels)
