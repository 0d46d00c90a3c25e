"""The shared profile access of the fitters (imm_ident/fitters/core/access.py)."""

import pytest

from imm_ident.errors import ProfileError
from imm_ident.fitters.core import access


def test_value_reads_entries_and_bare_numbers():
    profile = {"friction": {"d_c": {"value": 250.0, "unit": "N"}, "d_v": 3}}
    assert access.value(profile, "friction.d_c", needed_by="pump") == 250.0
    assert access.value(profile, ("friction", "d_v"), needed_by="pump") == 3.0
    assert access.has_value(profile, "friction.d_c") and not access.has_value(profile, "friction.d_q")


def test_missing_value_names_key_command_and_provider():
    with pytest.raises(ProfileError) as e:
        access.value({"friction": {}}, "friction.d_q", needed_by="pump")
    msg = str(e.value)
    assert "friction.d_q" in msg and "`imm-ident fit pump`" in msg and "`imm-ident fit friction`" in msg
    with pytest.raises(ProfileError, match="construction data"):
        access.constant({}, "screw_diameter", "filling")
    with pytest.raises(ProfileError, match="fit bulk-modulus"):
        access.value({}, "polymers.pp.bulk_modulus.beta0", needed_by="filling")


def test_missing_value_with_default_and_non_numbers():
    assert access.value({}, "friction.v_t0", needed_by="x", default=0.01) == 0.01
    assert not access.has_value({"a": {"b": {"value": None}}}, "a.b")
    assert not access.has_value({"a": {"b": {"value": True}}}, "a.b")
    assert not access.has_value({"a": {"b": "text"}}, "a.b")


def test_ambient_pressure_defaults_to_sea_level():
    assert access.ambient({}) == 101325.0
    assert access.ambient({"constants": {"ambient_pressure": {"value": 95000.0}}}) == 95000.0
