"""`imm-ident fit friction`: cylinder friction (2) of the servo-pump machine from dry runs.

- `fitter`: `FrictionFitter`, eq. (2) fitted to the strokes' forces, with its checks;
- `strokes`: a dry run's injection strokes, their friction force and plateaus;
- `plots`: the figures.

The servo fitters' toolkit that lived in this module is in `imm_ident.fitters.core`
(`signals`, `servo_logs`, `estimates`); its names stay importable from here.
"""

from imm_ident.fitters.core.offsets import PooledOffset, ZeroReading, offset_warnings, pool_offsets, runs
from imm_ident.fitters.core.servo_logs import Signals, quieter_velocity, slow_channels_cubic
from imm_ident.fitters.core.signals import despike, odd_window, quieter, smooth, velocity_noise
from imm_ident.fitters.core.stats import effective_samples_factor
from imm_ident.fitters.friction.fitter import FrictionFitter
from imm_ident.fitters.friction.strokes import UNITS, Plateau, StrokeData, StrokeInfo, balanced_subsample, stroke_samples

__all__ = [
    "UNITS", "FrictionFitter", "Plateau", "PooledOffset", "Signals", "StrokeData", "StrokeInfo", "ZeroReading", "balanced_subsample", "despike",
    "effective_samples_factor", "odd_window", "offset_warnings", "pool_offsets", "quieter", "quieter_velocity", "runs",
    "slow_channels_cubic", "smooth", "stroke_samples", "velocity_noise",
]
