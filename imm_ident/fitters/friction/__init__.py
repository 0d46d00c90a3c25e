"""`imm-ident fit friction`: cylinder friction (2) of the servo-pump machine from dry runs."""

from imm_ident.fitters.friction.fitter import *  # noqa: F401,F403
from imm_ident.fitters.friction.fitter import __all__  # noqa: F401
