"""`imm-ident schema` (cli.md)."""

from __future__ import annotations

from imm_ident.errors import NotImplementedYet


def schema() -> int:
    """Not implemented yet."""
    raise NotImplementedYet("'schema' is not implemented yet")
