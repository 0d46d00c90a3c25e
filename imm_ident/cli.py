"""The `imm-ident` command line (cli.md).

Commands are thin: each lives in `imm_ident.commands.<name>` with its typer options and
imports its heavy machinery (numpy, scipy, matplotlib, ...) only inside the function, so
that `imm-ident --help` stays fast. This module is the one place where the project's
exceptions become exit codes and one-line messages.
"""

from __future__ import annotations

import functools
import sys
from typing import Annotated, Callable, Optional

import typer

from imm_ident import __version__
from imm_ident.commands import calibrate, fit, init, inspect, plan, refine, schema, simulate, trend, validate
from imm_ident.errors import ImmIdentError

app = typer.Typer(
    name="imm-ident",
    help="Identify and calibrate hydraulic injection molding machines from measured logs.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # plain help text: rich's renderer costs more than the imports
)

_state = {"debug": False}


def _version(value: bool) -> None:
    if value:
        typer.echo(f"imm-ident {__version__}")
        raise typer.Exit(0)


@app.callback()
def _root(
    version: Annotated[
        Optional[bool],
        typer.Option("--version", callback=_version, is_eager=True, help="Print the version and exit."),
    ] = None,
    debug: Annotated[bool, typer.Option("--debug", help="Show tracebacks instead of one-line errors.")] = False,
) -> None:
    _state["debug"] = debug


def _exit_code(func: Callable[..., int | None]) -> Callable[..., None]:
    """Commands return their exit code (0 or 1, cli.md); typer wants an Exit for it."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        rv = func(*args, **kwargs)
        if rv:
            raise typer.Exit(int(rv))

    return wrapper


for _name, _func in (
    ("init", init.init),
    ("inspect", inspect.inspect),
    ("fit", fit.fit),
    ("validate", validate.validate),
    ("calibrate", calibrate.calibrate),
    ("refine", refine.refine),
    ("simulate", simulate.simulate),
    ("plan", plan.plan),
    ("schema", schema.schema),
    ("trend", trend.trend),
):
    app.command(_name)(_exit_code(_func))


def main(argv: list[str] | None = None) -> None:
    """Console entry point: run the app, map exceptions to the exit codes of cli.md."""
    args = sys.argv[1:] if argv is None else argv
    debug = "--debug" in args
    try:
        # standalone: typer itself reports usage errors (exit 2) and --help/--version
        app(args=args, prog_name="imm-ident")
    except ImmIdentError as exc:
        if debug:
            raise
        print(f"error: {exc}", file=sys.stderr)
        sys.exit(exc.exit_code)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        sys.exit(130)
    except Exception as exc:  # a bug: say so in one line, traceback with --debug
        if debug:
            raise
        print(f"internal error: {type(exc).__name__}: {exc} (rerun with --debug for the traceback)", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
