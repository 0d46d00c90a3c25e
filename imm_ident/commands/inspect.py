"""`imm-ident inspect` (cli.md)."""

from __future__ import annotations

from imm_ident.errors import NotImplementedYet


def inspect() -> int:
    """Not implemented yet."""
    raise NotImplementedYet("'inspect' is not implemented yet")
