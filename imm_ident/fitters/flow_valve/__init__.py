"""`imm-ident fit flow-valve` (the module moved into this package; split into its steps next)."""

from imm_ident.fitters.flow_valve.fitter import *  # noqa: F401,F403
