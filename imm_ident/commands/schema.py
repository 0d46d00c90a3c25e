"""`imm-ident schema` (cli.md): print the profile's JSON Schema."""

from __future__ import annotations

import typer


def schema() -> int:
    """Print the JSON Schema of a machine profile (profile.md) on stdout.

    The same schema ships as imm_ident/profile/schema.json; editors find it through the
    `# yaml-language-server: $schema=...` comment at the top of a profile.
    """
    import json

    from imm_ident.profile import json_schema

    typer.echo(json.dumps(json_schema(), indent=2))
    return 0
