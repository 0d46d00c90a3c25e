"""Reading and writing machine logs (logs.md): MCAP and CSV to one `Log` in SI."""

from imm_ident.logs.model import EXPERIMENTS, Channel, Log

__all__ = ["EXPERIMENTS", "Channel", "Log"]
