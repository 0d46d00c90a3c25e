"""`imm-ident validate` (cli.md)."""

from __future__ import annotations

from imm_ident.errors import NotImplementedYet


def validate() -> int:
    """Not implemented yet."""
    raise NotImplementedYet("'validate' is not implemented yet")
