"""The parameter vector of a compiled kernel, declared once as a table.

A kernel reads its parameters from one float64 vector by index (`P[I_MS]`); numba
compiles the index names as constants, so they must be plain module-level ints of the
kernel's module. `Layout` is the ordered table of the slots: the constant's name, how
many consecutive slots it spans, its unit, and the name of the value in the packer's
namespace (a field of the machine model, or a value derived from it) with where that
comes from in the profile or the seeds. From it:

- `Layout.define(namespace)` makes the index constants and `N_PAR` in the kernel's
  module (`Layout(...).define(globals())`), so no index is written by hand;
- `Layout.pack(values)` fills the vector from a mapping of those value names, so no
  slot is written by hand either: the packer and the kernel cannot disagree.
"""

from __future__ import annotations

from collections.abc import Mapping, MutableMapping
from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Slot:
    """One entry of a kernel's parameter vector.

    name : the index constant in the kernel's module (the first slot when width > 1)
    source : the value's name in the packer's namespace (`Layout.pack`)
    unit : SI unit of the value(s)
    doc : where the value comes from (profile key, equation, derivation)
    width : consecutive slots (a vector value of this many entries)
    """

    name: str
    source: str
    unit: str
    doc: str
    width: int = 1


class Layout:
    """An ordered table of `Slot`s: the index of each is the sum of the widths before it."""

    def __init__(self, *slots: Slot):
        names = [s.name for s in slots]
        if len(set(names)) != len(names):
            raise ValueError(f"duplicate slot names in {names}")
        self.slots = tuple(slots)
        index, i = {}, 0
        for s in slots:
            if s.width < 1:
                raise ValueError(f"slot {s.name} has width {s.width}")
            index[s.name] = i
            i += s.width
        self.index: dict[str, int] = index
        self.size = i

    def define(self, namespace: MutableMapping[str, Any], count: str = "N_PAR") -> None:
        """Set the index constants (ints) and the vector's length `count` in `namespace`."""
        namespace.update(self.index)
        namespace[count] = self.size

    def pack(self, values: Mapping[str, Any]) -> np.ndarray:
        """The parameter vector: each slot from `values[slot.source]` (a number, or a
        sequence of `width` numbers); a source missing from `values` is a KeyError."""
        P = np.zeros(self.size)
        for s in self.slots:
            i = self.index[s.name]
            if s.width == 1:
                P[i] = values[s.source]
            else:
                v = np.asarray(values[s.source], dtype=float)
                if v.shape != (s.width,):
                    raise ValueError(f"slot {s.name} takes {s.width} values, {s.source} has shape {v.shape}")
                P[i : i + s.width] = v
        return P
