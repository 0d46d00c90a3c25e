"""`imm-ident simulate` (cli.md)."""

from __future__ import annotations

from imm_ident.errors import NotImplementedYet


def simulate() -> int:
    """Not implemented yet."""
    raise NotImplementedYet("'simulate' is not implemented yet")
