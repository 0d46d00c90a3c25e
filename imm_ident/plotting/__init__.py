"""Figures, for the fitters and the validation alike (fitters.md 5).

`imm_ident.plotting.figures` has the generic helpers and the standard fit figure,
`imm_ident.plotting.valve` the figures of the valve-machine fitters. Importing this
package imports neither matplotlib nor a fitter: each figure function imports what it
draws with when it is called.
"""

from imm_ident.plotting.figures import data_model, figure, fit_figure, mark_segments, new_figure, pyplot, residuals, save, subplots
from imm_ident.plotting.valve import flow_valve_figures, friction_valve_figures, relief_valve_figures

__all__ = ["data_model", "figure", "fit_figure", "mark_segments", "new_figure", "pyplot", "residuals", "save", "subplots",
           "flow_valve_figures", "friction_valve_figures", "relief_valve_figures"]
