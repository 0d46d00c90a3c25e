"""Parameter drift over a machine's profiles: `imm-ident trend` (issue 17).

A plant recalibrates its machines (nightly, monthly); each run leaves a profile. This
package orders the profiles of each machine by their time, follows every fitted
parameter through them, and raises an alarm when one has moved by more than its
standard errors allow.

The method (docs/fleet.md has it with the false-alarm figures):

- A profile's time is the latest `created` of its `fits` records (profile.md): the time
  of the calibration that last wrote into it. Profiles are grouped by `machine.id` and
  ordered by that time; the baseline is the first, or the one given.
- Every fitted scalar (`source: fit/...`) is one series, every fitted curve one series
  per knot of the baseline's curve (the later curves evaluated at those knots, their
  errors there as `knot_value` says). The deviation of profile
  i from the baseline b, scaled by the combined standard error, is

      z_i = (x_i - x_b) / sqrt(s_i^2 + s_b^2).

  All z_i share the baseline's own error: they are correlated (0.5 when the errors are
  equal), and a chart that took them for independent would alarm far too often.
- Two charts on z: an EWMA, w_i = lam z_i + (1 - lam) w_(i-1), w_0 = 0, with its exact
  standard deviation sd_i from the covariance of the z_i that the stated errors give
  (cov(z_i, z_j) = s_b^2 / (c_i c_j), c_i = sqrt(s_i^2 + s_b^2)), alarm at |w_i| > L sd_i;
  and a two-sided CUSUM, C+_i = max(0, C+_(i-1) + z_i - k), C-_i = max(0, C-_(i-1) - z_i - k),
  alarm at C > h.
- The limits L and h are calibrated by simulation for the series' length n: under no
  change, z_i = (u_i - u_b) / sqrt(2) with u iid N(0, 1) (equal errors); L and h are the
  (1 - alpha/2) quantiles of max_i |w_i| / sd_i and of max_i max(C+_i, C-_i) over
  `N_SIM` simulated series (a fixed seed: the same limits on every run). A parameter
  that does not change then raises an alarm anywhere in its series with probability at
  most alpha. The machine's false-alarm rate R (`false_alarm_rate`) is shared out over
  its P charted series (Bonferroni): alpha = R / P. So R is the probability that a
  machine none of whose parameters changes raises any alarm over its whole series.
- A parameter without a standard error (`stderr: null`, a curve without `y_stderr`)
  cannot be scaled: in the baseline it is not charted at all, in a later profile that
  point is left out of the series; either is listed with the profile's note, and never
  raises an alarm.

The package: `profiles` (reading, grouping, the series), `charts` (EWMA, CUSUM, limits,
alarms, symptoms), `machine` (one machine's trend, a fleet's), `outputs` (text, JUnit,
HTML).
"""

from imm_ident.trend.charts import (
    FALSE_ALARM_RATE,
    K,
    LAMBDA,
    N_SIM,
    SEED,
    Alarm,
    Symptom,
    chart,
    crossings,
    cusum,
    deviations,
    ewma,
    ewma_sd,
    limits,
    symptoms,
)
from imm_ident.trend.machine import MachineTrend, trend, trend_machine
from imm_ident.trend.outputs import fleet_page, junit_cases, machine_page, text, write_html
from imm_ident.trend.profiles import Dated, Machine, Track, Uncharted, group, knot_value, read_dated, tracks_of

__all__ = [
    "FALSE_ALARM_RATE", "K", "LAMBDA", "N_SIM", "SEED", "Alarm", "Symptom", "chart", "crossings", "cusum", "deviations",
    "ewma", "ewma_sd", "limits", "symptoms", "MachineTrend", "trend", "trend_machine", "fleet_page", "junit_cases",
    "machine_page", "text", "write_html", "Dated", "Machine", "Track", "Uncharted", "group", "knot_value", "read_dated",
    "tracks_of",
]
