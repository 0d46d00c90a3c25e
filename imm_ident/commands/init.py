"""`imm-ident init --drive DRIVE [--machine ID] [-o FILE]` (cli.md): a starting profile.

Writes every given value the drive's simulator and fitters need, each with its unit,
what it is and where on the machine's data sheet it is found, as `value: null` (still
to be filled in; `validate` lists them, exit 1 until none is left). Where it goes:
`-o FILE` (`-o -`: stdout); without `-o`, `ID.yaml` in the current folder when
`--machine ID` is given (the file `fit` looks for), else stdout. An existing file is
never replaced without `--force`.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

_IDENT = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")  # profile.schema.Ident
DEFAULT_ID = "new-machine"


def init(
    drive: Annotated[str, typer.Option("--drive", help="The machine's drive: servo_pump (the paper) or valve (the thesis).",
                                       show_default=False)],
    machine: Annotated[Optional[str], typer.Option("--machine", help="The machine id, as the logs' metadata name it (machine: ...).")] = None,
    output: Annotated[Optional[Path], typer.Option("-o", "--output", help="Where to write it ('-' for stdout). Default: "
                                                   "MACHINE.yaml in the current folder with --machine, else stdout.")] = None,
    polymer: Annotated[Optional[list[str]], typer.Option("--polymer", help="Add a polymer section with this id (repeatable; servo_pump).")] = None,
    force: Annotated[bool, typer.Option("--force", help="Replace an existing file.")] = False,
) -> int:
    """Write a commented starting profile whose given values are to be filled in."""
    from imm_ident import registry
    from imm_ident.errors import BadInput

    if drive not in registry.drive_names():
        raise BadInput(f"--drive '{drive}' is not a drive ({' or '.join(registry.drive_names())})")
    polymers = list(dict.fromkeys(polymer or []))
    for name, what in [(machine, "--machine")] + [(p, "--polymer") for p in polymers]:
        if name is not None and not _IDENT.match(name):
            raise BadInput(f"{what} '{name}' is not an id (letters, digits, . _ -, starting with a letter or digit)")
    if polymers and not registry.drive(drive).molds:
        raise BadInput(f"--polymer: the {drive} machine's model uses no polymer data")
    if output is None and machine is not None:
        output = Path(f"{machine}.yaml")
    to_stdout = output is None or str(output) == "-"
    machine_id = machine or (None if to_stdout else output.stem if _IDENT.match(output.stem) else None) or DEFAULT_ID

    from imm_ident.profile.start import given_values, starting_profile

    text = starting_profile(drive, machine_id, polymers)
    todo = [g for g in given_values(drive, polymers) if g.required]
    if to_stdout:
        typer.echo(text, nl=False)
        return 0
    from imm_ident.profile.io import write_new_profile

    write_new_profile(output, text, overwrite=force)
    hint = f" (machine id '{machine_id}': change it to the logs' machine id)" if machine is None and machine_id == DEFAULT_ID else ""
    print(f"wrote {output}: {len(todo)} given values to fill in (value: null){hint}; "
          f"`imm-ident validate {output}` lists what is still missing", file=sys.stderr)
    return 0
