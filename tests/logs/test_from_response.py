"""The one response-to-log adapter (imm_ident.logs.from_response), on a hand-made response."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.errors import BadInput
from imm_ident.logs.from_response import response_to_log
from imm_ident.sim.response import Response

T = np.array([0.0, 0.001, 0.002])
R = Response(t=T, signals={"screw_position": np.array([0.1, 0.2, 0.3]), "cylinder_pressure": np.array([1.0e5, 2.0e5, 3.0e5])},
             meta={"machine": "m-1", "experiment": "dry_run", "mold": "", "solver": "x"})
UNITS = {"screw_position": "m", "cylinder_pressure": "Pa"}


def test_pressures_become_gauge_and_the_rest_is_kept():
    log = response_to_log(R, ["screw_position", "cylinder_pressure"], UNITS, pressures=("cylinder_pressure",),
                          ambient_pressure=1.0e5, source="test")
    assert list(log.channels) == ["screw_position", "cylinder_pressure"]
    np.testing.assert_array_equal(log["cylinder_pressure"].values, [0.0, 1.0e5, 2.0e5])
    np.testing.assert_array_equal(log["screw_position"].values, [0.1, 0.2, 0.3])
    np.testing.assert_array_equal(log["screw_position"].t, T)
    assert log["cylinder_pressure"].unit == "Pa" and log["cylinder_pressure"].source == "test"
    assert log.format == "sim" and log.path is None


def test_metadata_given_wins_over_the_responses_and_none_is_left_out():
    log = response_to_log(R, ["screw_position"], UNITS, pressures=(), ambient_pressure=1.0e5, source="test",
                          metadata={"experiment": "injection", "polymer": None, "mold": "A"})
    # the response's empty mold and its non-experiment words (solver) stay out
    assert log.metadata == {"machine": "m-1", "experiment": "injection", "mold": "A"}


def test_a_signal_the_response_lacks_is_named():
    with pytest.raises(BadInput, match="melt_pressure"):
        response_to_log(R, ["melt_pressure"], UNITS, pressures=(), ambient_pressure=1.0e5, source="test")
