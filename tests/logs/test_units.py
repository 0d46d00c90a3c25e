"""The unit table of logs.md: kinds, conversions to SI, and the errors for bad units."""

from __future__ import annotations

import math

import numpy as np
import pytest

from imm_ident.errors import LogError
from imm_ident.logs.units import CHANNEL_KIND, SI_UNIT, from_si, lookup, time_unit, to_si, unit_for


@pytest.mark.parametrize(
    "symbol, raw, si",
    [
        ("bar", 1.0, 1e5),
        ("mbar", 250.0, 2.5e4),
        ("kPa", 3.0, 3e3),
        ("MPa", 2.5, 2.5e6),
        ("psi", 1.0, 6894.757293168361),
        ("mm", 12.0, 0.012),
        ("um", 5.0, 5e-6),
        ("in", 1.0, 0.0254),
        ("mm/s", -50.0, -0.05),
        ("rpm", 1500.0, 25.0),
        ("rad/s", 2 * math.pi, 1.0),
        ("kN", 2.0, 2000.0),
        ("N m", 3.0, 3.0),
        ("N*m", 3.0, 3.0),
        ("Nm", 3.0, 3.0),
        ("mV", 500.0, 0.5),
        ("ms", 20.0, 0.02),
        ("degC", 20.0, 293.15),
        ("cm^3", 1.0, 1e-6),
        ("l", 2.0, 2e-3),
        ("cm^3/s", 10.0, 1e-5),
        ("l/min", 60.0, 1e-3),
        ("%", 50.0, 0.5),
    ],
)
def test_to_si(symbol, raw, si):
    u = lookup(symbol)
    assert u is not None, symbol
    assert to_si(np.array([raw]), u)[0] == pytest.approx(si, rel=1e-12)
    assert from_si(np.array([si]), u)[0] == pytest.approx(raw, rel=1e-12)


def test_every_canonical_channel_has_a_kind_with_an_si_unit():
    assert set(CHANNEL_KIND.values()) <= set(SI_UNIT)
    for name, kind in CHANNEL_KIND.items():
        assert unit_for(name, SI_UNIT[kind]).is_si, name


def test_every_unit_listed_in_logs_md_is_known():
    listed = "Pa kPa MPa bar mbar psi m mm um in m/s mm/s rev/s rpm rad/s N kN N*m Nm V mV s ms K degC m^3 cm^3 l m^3/s cm^3/s l/min"
    for sym in listed.split() + ["N m"]:
        assert lookup(sym) is not None, sym


def test_no_unit_means_si():
    u = unit_for("cylinder_pressure", None)
    assert u.is_si and u.symbol == "Pa"
    assert unit_for("cylinder_pressure", "  ").is_si


def test_unknown_unit_names_channel_and_unit():
    with pytest.raises(LogError, match=r"channel 'cylinder_pressure': unknown unit 'furlong'") as e:
        unit_for("cylinder_pressure", "furlong", path="a.csv")
    assert str(e.value).startswith("a.csv: ")


def test_unit_of_the_wrong_kind():
    with pytest.raises(LogError, match=r"'bar' is a pressure unit, but 'screw_position' is a length"):
        unit_for("screw_position", "bar")


def test_time_unit_must_be_time():
    assert time_unit("ms").factor == 1e-3
    with pytest.raises(LogError, match="not a time unit"):
        time_unit("mm")


def test_temperature_offset_round_trip():
    u = lookup("degF")
    assert to_si(np.array([32.0]), u)[0] == pytest.approx(273.15)
    assert to_si(np.array([212.0]), u)[0] == pytest.approx(373.15)
