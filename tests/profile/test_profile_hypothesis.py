"""Property tests: any valid profile survives write -> read unchanged, for every YAML reader."""

from __future__ import annotations

import datetime
import math
import tempfile
from pathlib import Path

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from imm_ident.profile import read_profile, write_profile
from imm_ident.profile import schema as S
from imm_ident.profile.io import check_plain
from tests.helpers.profiles import same_typed

SETTINGS = settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])

BOUNDS = {
    "any": {},
    "positive": {"min_value": 0.0, "exclude_min": True},
    "nonnegative": {"min_value": 0.0},
    "efficiency": {"min_value": 0.0, "max_value": 1.0, "exclude_min": True},
    "flow_index": {"min_value": 0.0, "max_value": 1.5, "exclude_min": True, "exclude_max": True},
}

# text as people and fitters write it: any printable character, and a few awkward words
TEXT = st.one_of(
    st.text(st.characters(blacklist_categories=("Cs", "Cc")), min_size=1, max_size=12),
    st.sampled_from(["no", "yes", "on", "null", "~", "1e5", "0x1f", "2026-01-01", "12:30:00", "- x", "a: b", "#c", "'q'"]),
)
IDENT = st.from_regex(r"[A-Za-z0-9][A-Za-z0-9._-]{0,6}", fullmatch=True)


def floats(kind: str) -> st.SearchStrategy[float]:
    return st.floats(allow_nan=False, allow_infinity=False, **BOUNDS[kind])


@st.composite
def parameters(draw, unit: str, kind: str) -> dict:
    p = {"value": draw(floats(kind)), "unit": unit}
    extra = draw(st.sampled_from(["given", "none", "fit", "fit_null"]))
    if extra == "given":
        p["source"] = draw(st.sampled_from(["given", "default"]))
    elif extra == "fit":
        p["stderr"] = draw(floats("nonnegative"))
        if draw(st.booleans()):
            p["note"] = draw(TEXT)
        p["source"] = "fit/" + draw(st.sampled_from(["friction", "pump", "bulk_modulus"]))
    elif extra == "fit_null":
        p.update(stderr=None, note=draw(TEXT), source="fit/filling")
    return p


@st.composite
def curves(draw, model: type) -> dict:
    n = model.KNOTS or draw(st.integers(2, 6))
    y_kind = {"Curve_eta_hm": "efficiency", "Curve_flow_coefficient": "nonnegative"}.get(model.__name__, "positive")
    x = sorted(draw(st.lists(floats("any"), min_size=n, max_size=n, unique=True)))
    c = {"x": x, "y": draw(st.lists(floats(y_kind), min_size=n, max_size=n)),
         "x_unit": model.X_UNIT, "y_unit": model.Y_UNIT}
    if draw(st.booleans()):
        c["y_stderr"] = draw(st.lists(floats("nonnegative"), min_size=n, max_size=n))
    c["interpolation"] = draw(st.sampled_from(["linear", "pchip"]))
    if draw(st.booleans()):
        c["source"] = "fit/x"
    return c


@st.composite
def sections(draw, table: dict) -> dict:
    out = {}
    for name, spec in table.items():
        if not draw(st.booleans()):
            continue
        if isinstance(spec, tuple):
            out[name] = draw(parameters(spec[0], spec[1]))
        elif issubclass(spec, S.Curve):
            out[name] = draw(curves(spec))
        else:  # a group (bulk modulus polynomial, tait)
            table_of = {"BulkModulus": S.BULK_POLY, "Tait": S.TAIT}[spec.__name__]
            out[name] = draw(sections(table_of))
    return out


def ordered(section: dict, low: str, high: str, strict: bool = True) -> None:
    """Make the cross-field rules hold: low < high (or <=)."""
    if low in section and high in section:
        a, b = section[low]["value"], section[high]["value"]
        if a > b:
            section[low]["value"], section[high]["value"] = b, a
        if strict and section[low]["value"] == section[high]["value"]:
            del section[low]


@st.composite
def fits(draw) -> dict:
    return {
        "subsystem": draw(st.sampled_from(["friction", "pump", "flow_index"])),
        "logs": draw(st.lists(st.fixed_dictionaries({"path": TEXT, "sha256": st.from_regex(r"[0-9a-f]{64}", fullmatch=True)}),
                              max_size=2)),
        "method": draw(TEXT),
        "metrics": {"rmse": draw(st.floats()), "nrmse": draw(st.floats()), "r2": draw(st.floats()),
                    "n_samples": draw(st.integers(0, 10**9))},
        "warnings": draw(st.lists(TEXT, max_size=2)),
        "tool": "imm-ident 0.1.0",
        "created": draw(st.datetimes(min_value=datetime.datetime(1970, 1, 2)).map(
            lambda t: t.strftime("%Y-%m-%dT%H:%M:%SZ"))),
    }


@st.composite
def profiles(draw) -> dict:
    drive = draw(st.sampled_from(S.DRIVES))
    prof: dict = {"schema": S.SCHEMA_ID, "machine": {"id": draw(IDENT), "drive": drive}}
    if drive == "servo_pump":
        tabs = {"constants": S.SERVO_CONSTANTS, "friction": S.SERVO_FRICTION, "pump": S.PUMP,
                "oil": {"density": ("kg/m^3", "positive", ""), "cylinder": S.BulkModulus, "supply_line": S.BulkModulus,
                        "vapour_pressure_upper": ("Pa", "positive", ""), "vapour_pressure_lower": ("Pa", "positive", "")}}
    else:
        tabs = {"constants": S.VALVE_CONSTANTS, "flow_valve": S.FLOW_VALVE, "relief_valve": S.RELIEF_VALVE,
                "friction": S.VALVE_FRICTION, "oil": {"density": ("kg/m^3", "positive", ""), "bulk_modulus": ("Pa", "positive", "")}}
    for name, tab in tabs.items():
        if draw(st.booleans()):
            prof[name] = draw(sections(tab))
    if "oil" in prof:
        ordered(prof["oil"], "vapour_pressure_lower", "vapour_pressure_upper")
    if "flow_valve" in prof:
        ordered(prof["flow_valve"], "dead_zone_voltage", "saturation_voltage")
    if draw(st.booleans()):
        poly_tab = {"flow_index": ("1", "flow_index", ""), "bulk_modulus": S.BulkModulus, "screw_stiffness": ("m/Pa", "nonnegative", ""),
                    "screw_friction": ("N s^n m^-(n+3)", "nonnegative", ""), "tait": S.Tait, "melt_temperature": ("K", "positive", "")}
        prof["polymers"] = draw(st.dictionaries(IDENT, sections(poly_tab), max_size=2))
    if draw(st.booleans()):
        mold_spec = {"fill_start": ("m", "nonnegative", ""), "fill_end": ("m", "nonnegative", ""),
                     "r_no_x": S.curve("r_no_x", "m", "Pa s^n m^-n", "positive"),
                     "r_fz": ("Pa s^n m^-n", "positive", ""), "t_fz1": ("s", "nonnegative", ""), "t_fz2": ("s", "nonnegative", ""),
                     "pressure_limit": ("Pa", "positive", "")}
        molds = draw(st.dictionaries(IDENT, sections(mold_spec), max_size=2))
        for m in molds.values():
            ordered(m, "fill_end", "fill_start")
            if draw(st.booleans()):
                m["polymer"] = draw(IDENT)
        prof["molds"] = molds
    if draw(st.booleans()):
        prof["fits"] = draw(st.lists(fits(), max_size=2))
    return prof


@SETTINGS
@given(profiles())
def test_any_valid_profile_survives_write_read(prof: dict):
    check_plain(prof)  # the generator makes valid profiles only
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "p.yaml"
        write_profile(p, prof)
        first = p.read_bytes()
        back = read_profile(p)
        same_typed(back, prof)
        # PyYAML, a YAML 1.1 reader, reads the same data, floats as floats
        same_typed(yaml.safe_load(first.decode()), prof)
        # written again over itself: byte for byte the same
        write_profile(p, back)
        assert p.read_bytes() == first


@SETTINGS
@given(st.floats())
def test_any_float_is_spelled_for_every_reader(x: float):
    from imm_ident.profile.io import float_text

    text = float_text(x)
    for got in (yaml.safe_load(text), float(text.replace(".inf", "inf").replace(".nan", "nan"))):
        assert type(got) is float
        assert (math.isnan(got) and math.isnan(x)) or repr(got) == repr(x)


FLAT_SECTIONS = {
    "servo_pump": {"constants": S.SERVO_CONSTANTS, "friction": S.SERVO_FRICTION, "pump": S.PUMP},
    "valve": {"constants": S.VALVE_CONSTANTS, "flow_valve": S.FLOW_VALVE, "relief_valve": S.RELIEF_VALVE,
              "friction": S.VALVE_FRICTION},
}


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(st.data())
def test_update_changes_only_the_keys_given(data):
    import copy

    from imm_ident.profile import ProfileInvalid, fits_record, update_profile

    from tests.helpers.profiles import SERVO, VALVE, comment_lines

    example = data.draw(st.sampled_from([SERVO, VALVE]))
    prof = read_profile(example)
    section = data.draw(st.sampled_from(sorted(FLAT_SECTIONS[prof["machine"]["drive"]])))
    values = data.draw(sections(FLAT_SECTIONS[prof["machine"]["drive"]][section]))
    record = fits_record(subsystem=section, logs=[], metrics={"rmse": 1.0, "nrmse": 0.1, "r2": 0.5, "n_samples": 10})
    expected = copy.deepcopy(prof)
    expected[section].update(values)
    expected["fits"].append(record)
    try:
        check_plain(expected)
    except ProfileInvalid:  # a generated value broke a cross-field rule
        return
    with tempfile.TemporaryDirectory() as d:
        p = Path(d) / "p.yaml"
        p.write_bytes(example.read_bytes())
        update_profile(p, (section,), values, record)
        same_typed(read_profile(p), expected)
        same_typed(yaml.safe_load(p.read_text()), expected)
        assert comment_lines(p.read_text()) == comment_lines(example.read_text())
        header = example.read_text().splitlines()[:10]  # comments, schema and machine
        assert p.read_text().splitlines()[:10] == header
        # every line outside the section and fits is as it was
        def outside(lines: list[str]) -> tuple[list[str], list[str]]:
            start = lines.index(f"{section}:")
            end = next(i for i in range(start + 1, len(lines)) if lines[i] and not lines[i].startswith((" ", "#")))
            fits_at = next(i for i, ln in enumerate(lines) if ln.startswith("fits:"))
            return lines[:start], lines[end:fits_at]

        assert outside(p.read_text().splitlines()) == outside(example.read_text().splitlines())
