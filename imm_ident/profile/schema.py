"""The typed model of a machine profile (profile.md), one pydantic v2 model per section.

Every name of profile.md has one row in the tables below: its SI unit, spelled exactly as
profile.md spells it, its physical range and a one-line description (which also goes into
the JSON Schema, so an editor shows it). Unknown keys are refused everywhere
(``extra="forbid"``). A section may be incomplete (a starting profile holds only the
constants); what a simulator needs on top of a valid profile is checked by
`imm_ident.profile.check`.

Two drives, two top-level models: `ServoProfile` (the paper's servo-pump machine) and
`ValveProfile` (the thesis's valve machine), told apart by ``machine.drive``.
"""

from __future__ import annotations

import re
from typing import Annotated, Any, ClassVar, Literal, Optional, Union

from pydantic import (
    BaseModel,
    ConfigDict,
    Discriminator,
    Field,
    Strict,
    Tag,
    TypeAdapter,
    create_model,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

SCHEMA_ID = "imm-ident/profile/1"
DRIVES = ("servo_pump", "valve")

# physical ranges: name -> pydantic constraints (and the text an error message shows)
RANGES: dict[str, dict[str, float]] = {
    "any": {},
    "positive": {"gt": 0.0},
    "nonnegative": {"ge": 0.0},
    "efficiency": {"gt": 0.0, "le": 1.0},
    "flow_index": {"gt": 0.0, "lt": 1.5},
}

Float = Annotated[float, Strict(), Field(allow_inf_nan=False)]
NonNegFloat = Annotated[float, Strict(), Field(ge=0.0, allow_inf_nan=False)]
Source = Annotated[str, Field(pattern=r"^(given|default|fit/[a-z][a-z0-9_]*)$",
                              description="given, default, or fit/<subsystem>")]
Ident = Annotated[str, Field(min_length=1, pattern=r"^[A-Za-z0-9][A-Za-z0-9._-]*$")]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", populate_by_name=True)


def _check_unit(data: Any, key: str, expected: str) -> None:
    """A missing or wrong unit, reported before the field checks (nicer message)."""
    if not isinstance(data, dict):
        return
    if key not in data:
        raise PydanticCustomError("missing_unit", "missing {key} (expected '{expected}')",
                                  {"key": key, "expected": expected, "at": key})
    got = data[key]
    if got != expected:
        raise PydanticCustomError("wrong_unit", "wrong {key} '{got}': expected '{expected}'",
                                  {"key": key, "got": str(got), "expected": expected, "at": key})


class Parameter(_Strict):
    """A scalar: value [SI], unit, and when fitted stderr (or null with a note) and source.

    `value: null` marks a given value still to be filled in (a starting profile written
    by `imm-ident init`): its key and unit are checked, readers leave it out
    (`imm_ident.profile.io.strip_unfilled`), and `validate` lists it.
    """

    UNIT: ClassVar[str] = ""
    KIND: ClassVar[str] = "any"  # its physical range, a key of RANGES

    value: Optional[Float]
    unit: str
    stderr: Optional[NonNegFloat] = None
    note: str = None  # absent unless said; never null
    source: Source = None

    @model_validator(mode="before")
    @classmethod
    def _unit(cls, data: Any) -> Any:
        if cls.UNIT:
            _check_unit(data, "unit", cls.UNIT)
        return data

    @model_validator(mode="after")
    def _stderr_note(self) -> "Parameter":
        if self.value is None and (self.stderr is not None or (self.source or "").startswith("fit/")):
            raise PydanticCustomError("unfilled_fit", "value is null (still to be filled in), but the entry says it was fitted",
                                      {"at": "value"})
        if "stderr" in self.model_fields_set and self.stderr is None and not self.note:
            raise PydanticCustomError("stderr_note", "stderr is null without a note that says why",
                                      {"at": "stderr"})
        if self.source and self.source.startswith("fit/") and "stderr" not in self.model_fields_set:
            raise PydanticCustomError("fit_stderr", "a fitted parameter needs stderr (a float, or null with a note)",
                                      {"at": "value"})
        return self


class Curve(_Strict):
    """x, y knots held at the end values outside their range, with units and interpolation."""

    X_UNIT: ClassVar[str] = ""
    Y_UNIT: ClassVar[str] = ""
    KNOTS: ClassVar[Optional[int]] = None
    KIND: ClassVar[str] = "any"  # the physical range of its y, a key of RANGES

    x: list[Float] = Field(min_length=2)
    y: list[Float] = Field(min_length=2)
    x_unit: str
    y_unit: str
    y_stderr: list[NonNegFloat] = None
    interpolation: Literal["linear", "pchip"]
    source: Source = None
    note: str = None

    @model_validator(mode="before")
    @classmethod
    def _units(cls, data: Any) -> Any:
        if cls.X_UNIT:
            _check_unit(data, "x_unit", cls.X_UNIT)
            _check_unit(data, "y_unit", cls.Y_UNIT)
        return data

    @field_validator("x")
    @classmethod
    def _increasing(cls, x: list[float]) -> list[float]:
        for i in range(1, len(x)):
            if not x[i] > x[i - 1]:
                raise PydanticCustomError(
                    "not_increasing", "x must increase strictly: x[{i}] = {b} after x[{j}] = {a}",
                    {"i": i, "j": i - 1, "a": x[i - 1], "b": x[i]})
        return x

    @model_validator(mode="after")
    def _lengths(self) -> "Curve":
        if len(self.y) != len(self.x):
            raise PydanticCustomError("curve_length", "y has {ny} values for {nx} x values",
                                      {"ny": len(self.y), "nx": len(self.x), "at": "y"})
        if self.y_stderr is not None and len(self.y_stderr) != len(self.x):
            raise PydanticCustomError("curve_length", "y_stderr has {ny} values for {nx} x values",
                                      {"ny": len(self.y_stderr), "nx": len(self.x), "at": "y_stderr"})
        if self.KNOTS is not None and len(self.x) != self.KNOTS:
            raise PydanticCustomError("curve_knots", "needs exactly {k} knots, has {n}",
                                      {"k": self.KNOTS, "n": len(self.x), "at": "x"})
        return self


def _slug(text: str) -> str:
    s = text.replace("^-", "_inv").replace("^", "").replace("/", "_per_").replace(" ", "_")
    s = re.sub(r"[^A-Za-z0-9_]", "", s.replace("(", "_").replace(")", "_").replace("+", "p"))
    return re.sub(r"_+", "_", s).strip("_") or "1"


_CACHE: dict[tuple, type] = {}


def param(unit: str, kind: str = "any") -> type[Parameter]:
    """The Parameter model for one unit and range (one class per pair, shared)."""
    key = ("param", unit, kind)
    if key not in _CACHE:
        name = "Param_" + ("dimensionless" if unit == "1" else _slug(unit)) + ("" if kind == "any" else "_" + kind)
        cls = create_model(
            name,
            __base__=Parameter,
            value=(Optional[Annotated[float, Strict(), Field(allow_inf_nan=False, **RANGES[kind])]],
                   Field(..., description="the value in SI; null: still to be filled in")),
            unit=(Literal[unit], ...),  # type: ignore[valid-type]
        )
        cls.UNIT, cls.KIND = unit, kind
        _CACHE[key] = cls
    return _CACHE[key]


def curve(name: str, x_unit: str, y_unit: str, y_kind: str = "any", knots: int | None = None) -> type[Curve]:
    """The Curve model for one curve name of profile.md."""
    key = ("curve", name)
    if key not in _CACHE:
        cls = create_model(
            "Curve_" + name,
            __base__=Curve,
            y=(list[Annotated[float, Strict(), Field(allow_inf_nan=False, **RANGES[y_kind])]], Field(min_length=2)),
            x_unit=(Literal[x_unit], ...),  # type: ignore[valid-type]
            y_unit=(Literal[y_unit], ...),  # type: ignore[valid-type]
        )
        cls.X_UNIT, cls.Y_UNIT, cls.KNOTS, cls.KIND = x_unit, y_unit, knots, y_kind
        _CACHE[key] = cls
    return _CACHE[key]


# ---------------------------------------------------------------------------------------
# the names of profile.md: name -> (unit, range, description) or a curve/group model
# ---------------------------------------------------------------------------------------

SERVO_CONSTANTS = {
    "screw_diameter": ("m", "positive", "D_s, screw diameter"),
    "cylinder_area": ("m^2", "positive", "A_ci, piston area of one of the two injection cylinders"),
    "cylinder_volume_at_zero": ("m^3", "positive", "V_ci0, one chamber at x_s = 0 (it holds V_ci0 - A_ci x_s, eq. (12))"),
    "supply_line_volume": ("m^3", "positive", "V_p, volume between pump and servo valve (eq. (14))"),
    "pump_displacement": ("m^3/rev", "positive", "V_th, theoretical pump displacement (eq. (7))"),
    "moving_mass": ("kg", "positive", "m_s, screw, pistons and crosshead (eq. (5))"),
    "end_stop_position": ("m", "any", "x_s^stop, screw position of the front end stop (eq. (5))"),
    "screw_dead_length": ("m", "nonnegative", "x_s0, dead volume in front of the screw over A_ac (eq. (15))"),
    "wetted_length": ("m", "positive", "l_0, wetted screw length at x_s = 0 (eq. (4))"),
    "nozzle_area": ("m^2", "positive", "A_no, nozzle cross section (eq. (23))"),
    "valve_contraction": ("1", "efficiency", "alpha_sv, contraction coefficient of the servo valve (eq. (13))"),
    "valve_area": ("m^2", "positive", "A_sv, servo valve opening at full stroke (eq. (13))"),
    "ambient_pressure": ("Pa", "positive", "p0, ambient (absolute) pressure"),
}

VALVE_CONSTANTS = {
    "supply_pressure": ("Pa", "positive", "P_sup, constant supply pressure (thesis 6.2)"),
    "line_volume": ("m^3", "positive", "V_l, line volume between flow valve and orifice (6.4-6.6)"),
    "actuator_area": ("m^2", "positive", "A_a, piston area of the cylinders together (6.14-6.17)"),
    "actuator_volume_at_zero": ("m^3", "positive", "V_a0, the actuator holds V_a0 - A_a x_s (6.14)"),
    "moving_mass": ("kg", "positive", "m, moving mass of ram and screw (6.17)"),
    "relief_pressure_max": ("Pa", "positive", "highest relief valve setting (6.7)"),
    "ambient_pressure": ("Pa", "positive", "ambient (absolute) pressure"),
}

SERVO_FRICTION = {
    "d_v": ("N s/m", "nonnegative", "viscous cylinder friction (eq. (2))"),
    "d_q": ("N s^2/m^2", "nonnegative", "quadratic cylinder friction (eq. (2))"),
    "d_c": ("N", "nonnegative", "Coulomb cylinder friction (eq. (2))"),
    "v_t0": ("m/s", "positive", "transition velocity of the Coulomb term (eq. (2))"),
}

VALVE_FRICTION = {
    "coulomb_force": ("N", "nonnegative", "F_c, Coulomb friction force (thesis 6.18)"),
    "breakaway_velocity": ("m/s", "positive", "D_v, velocity band of the Coulomb term (6.18)"),
}

PUMP = {
    "eta_vol0": ("1", "efficiency", "volumetric efficiency at zero pressure rise (eq. (8))"),
    "eta_voln": ("1", "efficiency", "volumetric efficiency at p_voln (eq. (8))"),
    "p_voln": ("Pa", "positive", "absolute pressure of eta_voln (eq. (8))"),
    "eta_hm": curve("eta_hm", "Pa", "1", "efficiency"),
    "inertia": ("kg m^2", "positive", "J_p, motor and pump rotor (eq. (10))"),
    "d_c_mot": ("N m", "nonnegative", "Coulomb friction torque of motor and pump (eq. (11))"),
    "d_v_mot": ("N m s", "nonnegative", "viscous friction torque of motor and pump (eq. (11))"),
    "dead_time": ("s", "nonnegative", "t_dt, dead time of the speed set point"),
}

BULK_POLY = {
    "beta0": ("Pa", "positive", "beta0, bulk modulus at zero absolute pressure"),
    "beta1": ("1", "any", "beta1, slope d beta / d p"),
    "beta2": ("1/Pa", "any", "beta2, curvature"),
}

TAIT = {
    "b1": ("m^3/kg", "positive", "b1 (b1m) of the two-domain Tait equation (17)"),
    "b2": ("m^3 kg^-1 K^-1", "any", "b2 (b2m) (17)"),
    "b3": ("Pa", "positive", "b3 (b3m) (18)"),
    "b4": ("1/K", "any", "b4 (b4m) (18)"),
    "b5": ("K", "positive", "b5, transition temperature at zero pressure (19)"),
    "b6": ("K/Pa", "any", "b6, pressure shift of the transition (19)"),
    "b7": ("m^3/kg", "any", "b7 (17)"),
    "b8": ("1/K", "any", "b8 (17)"),
    "b9": ("1/Pa", "any", "b9 (17)"),
    "c1": ("1", "positive", "C, the universal Tait constant (0.0894)"),
}

FLOW_VALVE = {
    "dead_zone_voltage": ("V", "any", "command voltage below which the valve is shut (6.1)"),
    "saturation_voltage": ("V", "any", "command voltage above which the valve is wide open (6.1)"),
    "flow_coefficient": curve("flow_coefficient", "V", "m^3 s^-1 Pa^-0.5", "nonnegative"),
    "delay": ("s", "nonnegative", "tau, transport delay of the line (6.3)"),
    "orifice_coefficient": ("m^3 s^-1 Pa^-0.5", "positive", "C_v of the orifice into the actuator (6.13)"),
    "orifice_coefficient_packing": ("m^3 s^-1 Pa^-0.5", "nonnegative", "reduced C_v while packing (6.1.4.2)"),
    "leakage_coefficient": ("m^3 s^-1 Pa^-1", "nonnegative", "C_1, seal leakage (6.14)"),
}

RELIEF_VALVE = {
    "calibration": curve("calibration", "V", "Pa", "positive", knots=3),
    "natural_frequency": ("rad/s", "positive", "natural frequency of the pressure transient"),
    "damping_ratio": ("1", "positive", "damping ratio of the pressure transient"),
    "delay": ("s", "nonnegative", "delay of the pressure transient"),
}


def _section(name: str, table: dict[str, Any], doc: str, base: type = _Strict, **extra: Any) -> type[BaseModel]:
    fields: dict[str, Any] = {}
    for key, spec in table.items():
        if isinstance(spec, tuple):
            unit, kind, desc = spec
            fields[key] = (param(unit, kind), Field(None, description=f"{desc} [{unit}]"))
        else:
            fields[key] = (spec, None)
    fields.update(extra)
    model = create_model(name, __base__=base, __doc__=doc, **fields)
    return model


def _filled(model: BaseModel, name: str) -> Parameter | None:
    """The parameter `name` of a section, None when absent or still to be filled in."""
    par = getattr(model, name)
    return None if par is None or par.value is None else par


BulkModulus = _section("BulkModulus", BULK_POLY, "beta = beta0 + beta1 p + beta2 p^2, p absolute (Remark 2, eq. (20)).")
Tait = _section("Tait", TAIT, "Modified two-domain Tait coefficients, melt domain (eqs. (17)-(19)); given.")


class _ServoOilBase(_Strict):
    @model_validator(mode="after")
    def _vapour(self) -> Any:
        up, lo = _filled(self, "vapour_pressure_upper"), _filled(self, "vapour_pressure_lower")
        if up is not None and lo is not None and not lo.value < up.value:
            raise PydanticCustomError("vapour_order", "vapour_pressure_lower ({lo}) must be below vapour_pressure_upper ({up})",
                                      {"lo": lo.value, "up": up.value, "at": "vapour_pressure_lower"})
        return self


class _FlowValveBase(_Strict):
    @model_validator(mode="after")
    def _voltages(self) -> Any:
        dz, sat = _filled(self, "dead_zone_voltage"), _filled(self, "saturation_voltage")
        if dz is not None and sat is not None and not dz.value < sat.value:
            raise PydanticCustomError("voltage_order", "dead_zone_voltage ({a}) must be below saturation_voltage ({b})",
                                      {"a": dz.value, "b": sat.value, "at": "saturation_voltage"})
        return self


class _MoldBase(_Strict):
    @model_validator(mode="after")
    def _order(self) -> Any:
        fs, fe = _filled(self, "fill_start"), _filled(self, "fill_end")
        if fs is not None and fe is not None and not fe.value < fs.value:
            raise PydanticCustomError("fill_order", "fill_end ({fe}) must lie below fill_start ({fs}): injecting moves the screw down",
                                      {"fe": fe.value, "fs": fs.value, "at": "fill_end"})
        # eq. (24) puts no order on t_fz1 and t_fz2: either may be the longer
        return self


ServoConstants = _section("ServoConstants", SERVO_CONSTANTS, "Construction data of the servo-pump machine; given, never fitted.")
ValveConstants = _section("ValveConstants", VALVE_CONSTANTS, "Construction data of the valve machine; given, never fitted.")
ServoFriction = _section("ServoFriction", SERVO_FRICTION, "Cylinder friction, eq. (2) of the paper.")
ValveFriction = _section("ValveFriction", VALVE_FRICTION, "Coulomb friction of the ram, thesis 6.18.")
Pump = _section("Pump", PUMP, "Pump and servo motor, eqs. (7)-(11).")
ServoOil = _section(
    "ServoOil",
    {
        "density": ("kg/m^3", "positive", "oil density at p0"),
        "cylinder": BulkModulus,
        "supply_line": BulkModulus,
        "vapour_pressure_upper": ("Pa", "positive", "upper end of the cavitation range (absolute)"),
        "vapour_pressure_lower": ("Pa", "positive", "lower end of the cavitation range (absolute)"),
    },
    "Oil of the servo machine (Sec. 3.2.1); bulk moduli in absolute pressure.",
    base=_ServoOilBase,
)
ValveOil = _section(
    "ValveOil",
    {
        "density": ("kg/m^3", "positive", "oil density at p0"),
        "bulk_modulus": ("Pa", "positive", "the single effective bulk modulus of 6.4-6.16"),
    },
    "Oil of the valve machine.",
)
FlowValve = _section("FlowValve", FLOW_VALVE, "Proportional flow valve, thesis 6.1.3.1.", base=_FlowValveBase)
ReliefValve = _section("ReliefValve", RELIEF_VALVE, "Proportional relief valve, thesis 6.1.4.1.")
Polymer = _section(
    "Polymer",
    {
        "flow_index": ("1", "flow_index", "n, power-law flow index (eqs. (3), (23), Remark 5)"),
        "bulk_modulus": BulkModulus,
        "screw_stiffness": ("m/Pa", "nonnegative", "r_s, screw and non-return valve compliance (eq. (15))"),
        "screw_friction": ("N s^n m^-(n+3)", "nonnegative", "d~_s, melt film friction of the screw (eq. (4))"),
        "tait": Tait,
        "melt_temperature": ("K", "positive", "melt temperature"),
    },
    "A polymer (Sec. 3.3.1).",
)
Mold = _section(
    "Mold",
    {
        "fill_start": ("m", "nonnegative", "x_s,f0, screw position where the melt enters the cavity (eq. (23))"),
        "fill_end": ("m", "nonnegative", "x_s,fe, screw position at the fill end"),
        "r_no_x": curve("r_no_x", "m", "Pa s^n m^-n", "positive"),
        "r_fz": ("Pa s^n m^-n", "positive", "r_fz, resistance once frozen (eq. (24))"),
        "t_fz1": ("s", "nonnegative", "t_fz1, start of freezing after the fill end (eq. (24))"),
        "t_fz2": ("s", "nonnegative", "t_fz2, end of freezing after the fill end (eq. (24))"),
        "pressure_limit": ("Pa", "positive", "pressure that marks the fill end (Remark 4)"),
    },
    "A mold (Sec. 3.3.2).",
    base=_MoldBase,
    polymer=(Ident, Field(None, description="id of a polymer in `polymers`")),
)


class LogRef(_Strict):
    path: str = Field(min_length=1)
    sha256: str = Field(pattern=r"^[0-9a-f]{64}$")


Metric = Union[Annotated[int, Strict()], Annotated[float, Strict()], None]


class FitRecord(_Strict):
    """One fitter run that wrote into this profile."""

    subsystem: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    logs: list[LogRef]
    method: str
    metrics: dict[str, Metric]
    warnings: list[str]
    tool: str = Field(min_length=1)
    created: str = Field(pattern=r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?Z$")
    # the fitted parameters' correlations, `KEY:KEY` by their key paths (optional)
    correlations: dict[Annotated[str, Field(pattern=r"^[^:]+:[^:]+$")], Annotated[float, Strict(), Field(ge=-1.0, le=1.0)]] = None

    @field_validator("metrics")
    @classmethod
    def _required(cls, m: dict[str, Any]) -> dict[str, Any]:
        missing = [k for k in ("rmse", "nrmse", "r2", "n_samples") if k not in m]
        if missing:
            raise PydanticCustomError("metrics_missing", "metrics need {missing}", {"missing": ", ".join(missing)})
        return m


class ServoMachine(_Strict):
    id: Ident
    drive: Literal["servo_pump"]


class ValveMachine(_Strict):
    id: Ident
    drive: Literal["valve"]


class _ProfileBase(_Strict):
    schema_: Literal["imm-ident/profile/1"] = Field(alias="schema")


class ServoProfile(_ProfileBase):
    """A profile of the paper's servo-pump machine."""

    machine: ServoMachine
    constants: ServoConstants = None  # type: ignore[valid-type]
    friction: ServoFriction = None  # type: ignore[valid-type]
    pump: Pump = None  # type: ignore[valid-type]
    oil: ServoOil = None  # type: ignore[valid-type]
    polymers: dict[Ident, Polymer] = None  # type: ignore[valid-type]
    molds: dict[Ident, Mold] = None  # type: ignore[valid-type]
    fits: list[FitRecord] = Field(default_factory=list)


class ValveProfile(_ProfileBase):
    """A profile of the thesis's valve machine."""

    machine: ValveMachine
    constants: ValveConstants = None  # type: ignore[valid-type]
    flow_valve: FlowValve = None  # type: ignore[valid-type]
    relief_valve: ReliefValve = None  # type: ignore[valid-type]
    friction: ValveFriction = None  # type: ignore[valid-type]
    oil: ValveOil = None  # type: ignore[valid-type]
    polymers: dict[Ident, Polymer] = None  # type: ignore[valid-type]
    molds: dict[Ident, Mold] = None  # type: ignore[valid-type]
    fits: list[FitRecord] = Field(default_factory=list)


MODELS: dict[str, type[_ProfileBase]] = {"servo_pump": ServoProfile, "valve": ValveProfile}

# the order new top-level sections are inserted in
TOP_ORDER = ("schema", "machine", "constants", "flow_valve", "relief_valve", "friction", "pump", "oil",
             "polymers", "molds", "fits")


# ---------------------------------------------------------------------------------------
# where a given value is found: every name a user gives rather than a fit (construction
# data, the oil's and the material's data sheets), per drive, by key path. `polymers.*`
# stands for every polymer id. A given value the drive's model needs (profile.check) is
# written by `imm-ident init` as one to be filled in; the others there as optional.
# ---------------------------------------------------------------------------------------

_AMBIENT = "site: the ambient (absolute) pressure, 101325 Pa at sea level"
DATA_SHEET: dict[str, dict[str, str]] = {
    "servo_pump": {
        "constants.screw_diameter": "injection unit data: screw diameter (mm / 1000)",
        "constants.cylinder_area": "injection unit or hydraulic drawing: piston area of one injection cylinder "
                                   "on the side that injects (bore area minus rod area)",
        "constants.cylinder_volume_at_zero": "hydraulic drawing: oil volume of that chamber with the screw at "
                                             "x_s = 0 (stroke x piston area plus the dead volume of ports and pipes)",
        "constants.supply_line_volume": "hydraulic drawing: pipes, hoses and manifold between pump and servo valve",
        "constants.pump_displacement": "pump data sheet or name plate: displacement (cm^3/rev x 1e-6)",
        "constants.moving_mass": "injection unit drawing or the maker: mass of screw, pistons and crosshead",
        "constants.end_stop_position": "controller: screw position reading at the front end stop",
        "constants.screw_dead_length": "screw and nozzle drawing: melt volume in front of the screw tip at x_s = 0, "
                                       "over the screw cross section",
        "constants.wetted_length": "injection unit data: flighted screw length in melt at x_s = 0 (about L/D x D)",
        "constants.nozzle_area": "nozzle: bore diameter, as its cross section",
        "constants.valve_contraction": "servo valve data sheet: contraction (discharge) coefficient, about 0.6-0.7 "
                                       "for sharp-edged lands",
        "constants.valve_area": "servo valve data sheet: flow area fully open (from the rated flow at the rated "
                                "pressure drop)",
        "constants.ambient_pressure": _AMBIENT,
        "oil.density": "oil data sheet: density (mineral HLP 46 about 870 kg/m^3)",
        "oil.cylinder.beta0": "oil data sheet: bulk modulus (about 1.2e+9 Pa; the cylinder's, a steel chamber)",
        "oil.cylinder.beta1": "oil data sheet: slope of the bulk modulus over pressure (about 6)",
        "oil.cylinder.beta2": "oil data sheet: curvature of the bulk modulus over pressure (often 0)",
        "oil.vapour_pressure_upper": "oil data sheet: upper end of the air release / vapour pressure range (absolute)",
        "oil.vapour_pressure_lower": "oil data sheet: lower end of that range (absolute)",
        "pump.p_voln": "pump data sheet: the (absolute) pressure at which its volumetric efficiency is quoted",
        "polymers.*.screw_friction": "screw maker, or an estimate: melt-film friction of the screw (eq. (4))",
        "polymers.*.melt_temperature": "process sheet: melt temperature set point (deg C + 273.15)",
        **{f"polymers.*.tait.{b}": "material data sheet (pvT data): modified two-domain Tait coefficient, melt domain"
           for b in TAIT},
    },
    "valve": {
        "constants.supply_pressure": "hydraulic unit: the supply pump's pressure setting (gauge)",
        "constants.line_volume": "hydraulic drawing: line between flow valve and orifice (length x bore area, "
                                 "plus fittings and filter)",
        "constants.actuator_area": "injection cylinders: bore area of all cylinders together",
        "constants.actuator_volume_at_zero": "injection cylinders: oil volume at x_s = 0 (stroke x area plus dead volume)",
        "constants.moving_mass": "injection unit drawing or the maker: mass of ram and screw",
        "constants.relief_pressure_max": "relief valve data sheet: its highest setting (gauge, at full command)",
        "constants.ambient_pressure": _AMBIENT,
        "oil.bulk_modulus": "oil data sheet: bulk modulus, lowered for hoses and air (about 1.0e+9 Pa)",
        "flow_valve.orifice_coefficient_packing": "no experiment excites it: the reduced C_v with the ram against "
                                                  "the mold (thesis 6.1.4.2: 'nearly zero'), e.g. 1 % of C_v",
    },
}


def _entry_model(drive: str, dotted: str) -> tuple[Any, type]:
    """(field, model) of a parameter's or a curve's key path in the drive's profile
    model; `polymers.*` and `molds.*` stand for any id. KeyError for another path."""
    model: Any = MODELS[drive]
    parts = dotted.split(".")
    i = 0
    while i < len(parts):
        if not (isinstance(model, type) and issubclass(model, BaseModel)) or issubclass(model, (Parameter, Curve)):
            break
        field = model.model_fields.get(parts[i] if parts[i] != "schema" else "schema_")
        if field is None:
            break
        ann = field.annotation
        if getattr(ann, "__origin__", None) is dict or str(ann).startswith("dict["):
            ann = ann.__args__[1]
            i += 1  # the id
        i += 1
        model = ann
        if isinstance(model, type) and issubclass(model, (Parameter, Curve)):
            if i != len(parts):
                raise KeyError(dotted)
            return field, model
        if not (isinstance(model, type) and issubclass(model, BaseModel)):
            raise KeyError(dotted)
    raise KeyError(dotted)


def glossary_entry(drive: str, dotted: str) -> tuple[str, str]:
    """(unit, description) of a parameter's key path in the drive's profile model.

    `polymers.*` and `molds.*` stand for any id. KeyError for a path that is no parameter.
    """
    field, model = _entry_model(drive, dotted)
    if not issubclass(model, Parameter):
        raise KeyError(dotted)
    desc = (field.description or "").rsplit(" [", 1)[0]
    return model.UNIT, desc


def physical_range(drive: str, dotted: str) -> dict[str, float]:
    """The physical range of a parameter's value (a curve's y) at a key path, as the
    pydantic bounds of RANGES (`gt`, `ge`, `lt`, `le`; {} for any value). KeyError for a
    path that is neither."""
    return dict(RANGES[_entry_model(drive, dotted)[1].KIND])


def _drive_of(data: Any) -> str | None:
    if isinstance(data, dict):
        machine = data.get("machine")
        if isinstance(machine, dict):
            return machine.get("drive")
    return getattr(getattr(data, "machine", None), "drive", None)


Profile = Annotated[
    Union[Annotated[ServoProfile, Tag("servo_pump")], Annotated[ValveProfile, Tag("valve")]],
    Discriminator(_drive_of),
]


def json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a profile, as shipped in schema.json."""
    body = TypeAdapter(Profile).json_schema(by_alias=True)
    out: dict[str, Any] = {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "imm-ident machine profile (imm-ident/profile/1)",
        "description": "A machine profile of profile.md: construction data, fitted parameters "
                       "with their uncertainty, and where each value came from.",
    }
    out.update(body)
    return out
