"""`imm-ident fit filling`: the mold model (23)-(25) of the servo-pump machine.

[1] Froehlich, Kemmetmueller, Kugi: Control-oriented modeling of servo-pump driven
    injection molding machines in the filling and packing phase (seeds/001).

From one or more `injection` logs into one mold:

1. the melt pressure p_ac (melt sensor, else force balance (1), see `melt`), with the
   pressure before the melt contact taken as ambient (22), which removes a constant
   sensor offset;
2. the fill start x_s,f0: where the screw touches the melt; the first part of the rise
   is pure compression (q_no is negligible at low pressure), so (21) with q_no = 0,
   integrated back from each early sample to p0, gives x_s,f0 from every sample;
3. the flow into the mold q_no from (21) solved for it, and the pointwise resistance
   r_no = (p_ac - p0) / (q_no / A_no)^n from (23);
4. the fill end x_s,fe: from the mold volume when given (x_s,fe = x_s,f0 - V_mo / A_ac),
   from a given pressure limit (Remark 4), else where the resistance stops following the
   screw position and starts to follow time, (25): a change-point fit of a smooth
   ln r_no,x(x) before against (24) after, over a grid of candidate fill ends above the
   lowest point of every log (each log passes the fill end), then the chi-square profile
   of the packing fit of step 6 over the fill end;
5. r_no,x(x) over the filling stroke: robust medians of ln r_no in position bins of all
   logs together, knots chosen adaptively (a knot is added where the pchip through the
   knots so far misses the bins by more than their error), pchip, pointwise errors;
6. r_fz, t_fz1, t_fz2 of (24) by lmfit on the screw position after the fill end ((21)
   integrated with the measured pressure, unsmoothed; one position offset per log), with
   r_no,t(t_fe) = r_no,x(x_s,fe) (continuity of (25)) fitted too and written as the end
   knot of r_no,x; the melt's compressibility 1/beta of the bulk-modulus fit corrected by
   a constant and a pressure-linear term fitted alongside; the fill end freed within
   20 um; in packing the force balance (1) on the precise cylinder pressure is combined
   with the melt sensor (inverse-variance weights) when the profile has friction.

Modules, one step each: `injection` (1-3: `prepare` per log, and the mold's fill start), `fill_end` (4),
`curve` (5), `packing` (6), `fitter` (the `FillingFitter` that runs them in order and
puts the result together), `plot` (its figure).
"""


from imm_ident.fitters.filling.curve import Bins, ResistanceCurve, build_curve, position_bins, select_knots
from imm_ident.fitters.filling.fill_end import (
    ChangePoint,
    FillEnd,
    ProfileMinimum,
    crossing_time,
    find_fill_end,
    locate_fill_end,
    profile_fill_end,
    set_fill_end,
)
from imm_ident.fitters.filling.fitter import FillingFitter
from imm_ident.fitters.filling.packing import R_UNIT, PackingFit, PackingWindow, at_edge, fit_packing, packing_windows
from imm_ident.fitters.filling.plot import FillingPlotData, plot_filling
from imm_ident.fitters.filling.injection import (
    MAX_REL_FLOW_SD,
    FillStart,
    Prepared,
    compression_offset,
    fill_start,
    packing_pressure,
    prepare,
    pressure_rise,
)

__all__ = [
    "MAX_REL_FLOW_SD", "R_UNIT", "Bins", "ChangePoint", "FillEnd", "FillStart", "FillingFitter", "FillingPlotData",
    "PackingFit", "PackingWindow", "Prepared", "ProfileMinimum", "ResistanceCurve", "at_edge", "build_curve",
    "compression_offset", "crossing_time", "fill_start", "find_fill_end", "fit_packing", "locate_fill_end",
    "packing_pressure", "packing_windows", "plot_filling", "position_bins", "prepare", "pressure_rise",
    "profile_fill_end", "select_knots", "set_fill_end",
]
