"""`imm-ident fit filling`: the mold model (23)-(25) of the servo-pump machine."""

from imm_ident.fitters.filling.fitter import *  # noqa: F401,F403
from imm_ident.fitters.filling.fitter import (  # noqa: F401
    FillingFitter,
    Prepared,
    at_edge,
    build_curve,
    compression_offset,
    find_fill_end,
    fit_packing,
    packing_pressure,
    position_bins,
    prepare,
    pressure_rise,
    profile_fill_end,
    select_knots,
)
