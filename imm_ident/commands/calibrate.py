"""`imm-ident calibrate` (cli.md)."""

from __future__ import annotations

from imm_ident.errors import NotImplementedYet


def calibrate() -> int:
    """Not implemented yet."""
    raise NotImplementedYet("'calibrate' is not implemented yet")
