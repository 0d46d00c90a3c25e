"""The registry of drives and fitters (imm_ident/registry.py) agrees with the code and
the profile schema, and everything that lists fitters or drives is derived from it.

Each consistency check is a function returning its problems, run on the registry (no
problem) and on a copy broken on purpose (the problem is found), so that a check that
cannot fail would show here.
"""

from __future__ import annotations

import dataclasses
import inspect
import re
from typing import Any, Sequence

import pytest

from imm_ident import registry
from imm_ident.registry import Fitter


# ---- the profile schema, by dotted key ------------------------------------------------
def schema_kind(drive: str, key: str) -> str | None:
    """What the drive's profile model holds at `key` (`*` any id): "parameter",
    "curve" or "id" (a mold's polymer); None when the schema has no such key."""
    from imm_ident.profile import schema as S

    model: Any = S.MODELS[drive]
    parts = key.split(".")
    i = 0
    while i < len(parts):
        fields = getattr(model, "model_fields", None)
        if fields is None or parts[i] not in fields:
            return None
        ann = fields[parts[i]].annotation
        if getattr(ann, "__origin__", None) is dict:
            if i + 1 >= len(parts) or parts[i + 1] != "*":
                return None
            ann = ann.__args__[1]
            i += 1
        i += 1
        if isinstance(ann, type) and issubclass(ann, S.Parameter):
            return "parameter" if i == len(parts) else None
        if isinstance(ann, type) and issubclass(ann, S.Curve):
            return "curve" if i == len(parts) else None
        if i == len(parts):
            return "id" if parts[-1] == "polymer" else None
        model = ann
    return None


def given(drive: str, key: str) -> bool:
    """A value the user gives (a data sheet's, `schema.DATA_SHEET`) or one with a sourced
    default (`profile/defaults.yaml`)."""
    from imm_ident.fitters.core import upstream
    from imm_ident.profile import schema as S

    return key in S.DATA_SHEET[drive] or key in upstream.defaults_of(drive)


# ---- the checks ---------------------------------------------------------------------------
def class_problems(fitters: Sequence[Fitter]) -> list[str]:
    """Each entry's class resolves, calls itself by the entry's name, takes the entry's
    experiments and exactly its options."""
    out = []
    for f in fitters:
        try:
            cls = registry.load(f.implementation)
        except (ImportError, AttributeError) as exc:
            out.append(f"{f.name}: {f.implementation} does not resolve ({exc})")
            continue
        if cls.subsystem != f.name:
            out.append(f"{f.name}: {f.implementation} is the fitter '{cls.subsystem}'")
        if tuple(cls.experiments) != f.experiments:
            out.append(f"{f.name}: {f.implementation} takes {cls.experiments}, the entry says {f.experiments}")
        params = inspect.signature(cls).parameters
        options = tuple(k for k, p in params.items() if p.kind in (p.KEYWORD_ONLY, p.POSITIONAL_OR_KEYWORD))
        if options != f.options:
            out.append(f"{f.name}: {f.implementation} takes options {options}, the entry says {f.options}")
    return out


def schema_problems(fitters: Sequence[Fitter]) -> list[str]:
    """Every key an entry writes or reads is a key of the profile schema of each of its drives."""
    out = []
    for f in fitters:
        for d in f.drives:
            for what, keys in (("writes", f.writes), ("reads", f.reads), ("optional", f.optional)):
                out += [f"{f.name} ({d}) {what} {k}, which the {d} profile schema has not" for k in keys if schema_kind(d, k) is None]
    return out


def depends_problems(fitters: Sequence[Fitter]) -> list[str]:
    """Dependencies name fitters of the same drive, and no fitter depends on itself
    through others."""
    out = []
    names = {f.name for f in fitters}
    graph: dict[str, set[str]] = {}
    for f in fitters:
        graph.setdefault(f.name, set()).update(f.depends)
        for dep in f.depends:
            if dep not in names:
                out.append(f"{f.name} depends on '{dep}', which is no fitter")
            elif not any(set(g.drives) & set(f.drives) for g in fitters if g.name == dep):
                out.append(f"{f.name} depends on '{dep}', which fits none of its drives")
    done: set[str] = set()
    pending = set(graph)
    while pending:
        ready = {n for n in pending if graph[n] & names <= done}
        if not ready:
            out.append("dependencies in a circle: " + ", ".join(sorted(pending)))
            break
        done |= ready
        pending -= ready
    return out


def closure(fitters: Sequence[Fitter], name: str, drive: str) -> set[str]:
    """The fitters `name` depends on, directly or through others, on a `drive` machine."""
    deps: dict[str, tuple[str, ...]] = {f.name: f.depends for f in fitters if drive in f.drives}
    out: set[str] = set()
    todo = list(deps.get(name, ()))
    while todo:
        n = todo.pop()
        if n not in out:
            out.add(n)
            todo += deps.get(n, ())
    return out


def reads_problems(fitters: Sequence[Fitter]) -> list[str]:
    """Every key an entry reads is written by a fitter it depends on (directly or through
    others), or is given (data sheet) or has a sourced default."""
    out = []
    for f in fitters:
        for d in f.drives:
            before = closure(fitters, f.name, d)
            for k in f.reads:
                by = {g.name for g in fitters if d in g.drives and k in g.writes}
                if not (by & before) and not given(d, k):
                    why = f"written by {', '.join(sorted(by))}, which it does not depend on" if by else "written by no fitter, and not given"
                    out.append(f"{f.name} ({d}) reads {k}: {why}")
    return out


def drive_problems(drives: Sequence[registry.Drive]) -> list[str]:
    """Each drive's entry points resolve; its required keys and the channels it names
    are those of the schema and of logs.md."""
    from imm_ident.logs.units import channel_kind
    from imm_ident.profile import schema as S
    from imm_ident.sim.sensors import SensorLayer

    out = []
    if sorted(d.name for d in drives) != sorted(S.MODELS):
        out.append(f"drives {[d.name for d in drives]}, the profile schema's {sorted(S.MODELS)}")
    for d in drives:
        for what in ("model", "simulate", "replay", "sensors"):
            try:
                registry.load(getattr(d, what))
            except (ImportError, AttributeError) as exc:
                out.append(f"{d.name}.{what}: {getattr(d, what)} does not resolve ({exc})")
        if not isinstance(registry.load(d.sensors), SensorLayer):
            out.append(f"{d.name}.sensors is no SensorLayer")
        out += [f"{d.name} requires {s}.{k}, which its profile schema has not"
                for s, ks in d.requires.items() for k in ks if schema_kind(d.name, f"{s}.{k}") is None]
        out += [f"{d.name}: '{c}' is no channel of logs.md" for c in (*d.outputs, *d.state) if channel_kind(c) is None]
    return out


# ---- the registry as it is ---------------------------------------------------------------
def test_every_fitter_class_resolves_with_its_name_experiments_and_options():
    assert class_problems(registry.FITTERS) == []


def test_every_key_a_fitter_reads_or_writes_is_in_the_profile_schema_of_its_drive():
    assert schema_problems(registry.FITTERS) == []


def test_the_dependencies_are_fitters_of_the_same_drive_and_acyclic():
    assert depends_problems(registry.FITTERS) == []


def test_what_a_fitter_reads_comes_from_a_fitter_it_depends_on_or_is_given():
    assert reads_problems(registry.FITTERS) == []


def test_the_drives_resolve_and_name_schema_keys_and_channels():
    assert drive_problems(registry.DRIVES) == []


def test_one_entry_per_fitter_and_drive():
    pairs = [(f.name, d) for f in registry.FITTERS for d in f.drives]
    assert len(pairs) == len(set(pairs))
    assert all(set(f.drives) <= set(registry.drive_names()) for f in registry.FITTERS)


# ---- the checks find what they are for ----------------------------------------------------
def _broken(name: str, drive: str | None = None, **change: Any) -> tuple[Fitter, ...]:
    """The registry's fitters with the entry `name` (of `drive`) changed."""
    return tuple(dataclasses.replace(f, **change) if f.name == name and (drive is None or drive in f.drives) else f
                 for f in registry.FITTERS)


def test_the_checks_find_a_broken_registry():
    assert any("does not resolve" in p for p in class_problems(_broken("pump", implementation="imm_ident.fitters.pump:NoSuch")))
    assert any("is the fitter 'pump'" in p for p in class_problems(_broken("bulk-modulus", implementation="imm_ident.fitters.pump:PumpFitter")))
    assert any("takes options" in p for p in class_problems(_broken("filling", options=("polymer", "mold"))))
    assert any("pump.eta_vol" in p for p in schema_problems(_broken("pump", writes=("pump.eta_vol",))))
    assert any("friction.d_v" in p for p in schema_problems(_broken("friction", "valve", writes=("friction.d_v",))))
    assert any("circle" in p for p in depends_problems(_broken("friction", "servo_pump", depends=("filling",))))
    assert any("no fitter" in p for p in depends_problems(_broken("pump", depends=("pomp",))))
    assert any("flow-valve" in p for p in depends_problems(_broken("pump", depends=("flow-valve",))))
    # filling without flow-index before it: the flow index it reads comes from nowhere
    no_n = _broken("filling", depends=("friction", "pump", "bulk-modulus"))
    assert "filling (servo_pump) reads polymers.*.flow_index: written by flow-index, which it does not depend on" in reads_problems(no_n)
    assert any("not given" in p for p in reads_problems(_broken("pump", reads=("pump.inertia",), writes=())))
    bad_drive = (dataclasses.replace(registry.DRIVES[0], outputs=("screw_posn",)), registry.DRIVES[1])
    assert any("screw_posn" in p for p in drive_problems(bad_drive))
    bad_keys = (registry.DRIVES[0], dataclasses.replace(registry.DRIVES[1], requires={"oil": ("bulk_modulous",)}))
    assert any("oil.bulk_modulous" in p for p in drive_problems(bad_keys))


# ---- what is derived from it ---------------------------------------------------------------
def test_fit_help_lists_exactly_the_registry_fitters(cli):
    r = cli("fit", "--help")
    assert r.returncode == 0
    text = " ".join(r.stdout.split())
    listed = re.search(r"What to fit: (.*?)\.", text).group(1).split(", ")
    assert listed == list(registry.fitter_names())


def test_recipe_fitters_and_depends_are_the_registry_ones():
    from imm_ident import recipe

    assert recipe.FITTERS == registry.fitter_names()
    assert recipe.DEPENDS == {f.name: f.depends for f in registry.FITTERS}
    assert set(recipe.DEPENDS["filling"]) == {"friction", "pump", "bulk-modulus", "flow-index"}


@pytest.mark.parametrize("f", registry.FITTERS, ids=lambda f: f"{f.name}-{f.drives[0]}")
def test_the_missing_message_names_the_fitter_that_writes_a_key(f):
    from imm_ident.fitters.core.access import provider_hint

    for key in f.writes:
        concrete = key.replace("*", "X")
        assert provider_hint(concrete) == f"run `imm-ident fit {f.name}` first", key


def test_given_values_are_not_sent_to_a_fitter():
    from imm_ident.fitters.core.access import provider_hint

    assert provider_hint("constants.cylinder_area").startswith("it is construction data")
    assert provider_hint("oil.density") == "add it to the oil section (oil data sheet)"
    assert provider_hint("polymers.PP") == "add it to the polymer's section (data sheet)"
    assert provider_hint("polymers.PP.bulk_modulus") == "run `imm-ident fit bulk-modulus` first"


def test_the_fitter_of_each_drive_is_the_registry_one(servo_truth, valve_truth):
    from imm_ident.fitters.base import get_fitter
    from imm_ident.fitters.friction import FrictionFitter
    from imm_ident.fitters.friction_valve import ValveFrictionFitter

    assert type(get_fitter("friction", servo_truth["machine"]["drive"])) is FrictionFitter
    assert type(get_fitter("friction", valve_truth["machine"]["drive"])) is ValveFrictionFitter
    from imm_ident.errors import BadInput

    with pytest.raises(BadInput, match="'pump' is not one of a valve machine"):
        get_fitter("pump", "valve")
    with pytest.raises(BadInput, match="has no option v_move"):
        get_fitter("friction", "valve", v_move=1e-3)


def test_required_keys_outputs_and_kinds_come_from_the_drives():
    from imm_ident.commands import simulate
    from imm_ident.profile.check import REQUIRED
    from imm_ident.replay import STATE
    from imm_ident.validation import OUTPUTS

    for d in registry.DRIVES:
        assert REQUIRED[d.name] == d.requires
        assert OUTPUTS[d.name] == d.outputs
        assert STATE[d.name] == d.state
    assert simulate.SERVO_KINDS == registry.drive("servo_pump").experiments
    assert simulate.VALVE_KINDS == registry.drive("valve").experiments


def test_the_valve_simulator_needs_no_key_the_drive_does_not_declare(valve_truth):
    """The valve machine builds from the drive's declared keys alone (every other
    parameter of the true profile dropped), and fails naming a declared key when one
    of them is missing."""
    import pytest

    from imm_ident.errors import ProfileError
    from imm_ident.sim.valve import ValveMachine

    declared = registry.drive("valve").requires
    kept = {k: v for k, v in valve_truth.items() if k not in declared}
    for section, keys in declared.items():
        kept[section] = {key: val for key, val in valve_truth.get(section, {}).items() if key in keys}
    ValveMachine.from_profile(kept)
    for section, keys in declared.items():
        for key in keys:
            if key == "ambient_pressure" or key not in kept[section]:
                continue  # ambient pressure has its sea-level default
            broken = {k: dict(v) if isinstance(v, dict) else v for k, v in kept.items()}
            del broken[section][key]
            with pytest.raises(ProfileError, match=f"{section}.{key}"):
                ValveMachine.from_profile(broken)


def test_the_registry_imports_nothing_heavy():
    import subprocess
    import sys

    code = "import sys, imm_ident.registry, imm_ident.commands.fit\nprint(','.join(m for m in ('numpy', 'pydantic', 'imm_ident.fitters') if m in sys.modules))"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == ""
