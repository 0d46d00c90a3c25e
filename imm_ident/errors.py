"""The project's exceptions, each mapped to one exit code of the CLI contract (cli.md).

Every layer raises these; only `imm_ident.cli` turns them into a one-line message and an
exit code. A message names the file (and the line, key or channel) and what is wrong.
"""

from __future__ import annotations

from pathlib import Path


class ImmIdentError(Exception):
    """Base class. `exit_code` is the CLI exit code for this kind of failure."""

    exit_code = 2

    def __init__(self, message: str, *, path: str | Path | None = None) -> None:
        self.path = None if path is None else str(path)
        self.message = message
        super().__init__(f"{self.path}: {message}" if self.path else message)


class BadInput(ImmIdentError):
    """Unreadable or malformed file, missing channel, unknown unit, bad option: exit 2."""

    exit_code = 2


class LogError(BadInput):
    """A log that cannot be read as logs.md says."""


class ProfileError(BadInput):
    """A profile that breaks profile.md (unknown key, wrong unit, out of range, ...)."""


class RecipeError(BadInput):
    """A recipe that cannot be run (missing file, unknown fitter, unknown key, ...)."""


class FitFailed(ImmIdentError):
    """The fit ran but failed or is unusable; the profile is left as it was: exit 1."""

    exit_code = 1


class CheckFailed(ImmIdentError):
    """Done, but a check fell below its threshold: exit 1."""

    exit_code = 1


class SimulationError(ImmIdentError):
    """The simulation failed to converge; the message says where (time, state)."""

    exit_code = 1


class NotImplementedYet(BadInput):
    """A command of cli.md that this version does not provide yet."""
