"""The replay of `validate` on zoo machines (issue 19): the true profile passes on its own
machine's held-out logs (zero errors, rates, rests as the zoo draws them), a wrong one
does not, and a simulation that fails is that log's failed validation, never a crash."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from datagen import zoo
from datagen import bundled as ds

SEED = 3
#: a servo and a valve member of a seed the zoo benchmark does not use, and the issue's
#: valve machine (coarse flow-valve levels)
MEMBERS = (0, 1, "issue19-valve")


def held_out(key, out: Path):
    """A member's validation logs written as the zoo writes them, read back; with the
    member and the thresholds its recipe would hold."""
    from imm_ident.logs import read_log

    m = zoo.member(SEED, key)
    m = replace(m, logs=[s for s in m.logs if s.plan.validation])
    held = []
    for spec in m.logs:
        clean = ds.simulate(spec.plan, m.design.profile)
        log = ds.record_log(spec.plan, clean, layer=spec.layer, seed=spec.seed, t0_ns=spec.t0_ns, units=m.transducers.units)
        (path,) = ds.write_plan(spec.plan, log, out, units=m.transducers.units)
        held.append((spec, log, read_log(path)))
    return m, held, zoo.min_fit(m, [(s, log) for s, log, _ in held])


@pytest.fixture(scope="module", params=MEMBERS, ids=str)
def member(request, tmp_path_factory):
    return held_out(request.param, tmp_path_factory.mktemp("zoo"))


def test_the_truth_passes_on_its_own_held_out_logs(member):
    from imm_ident.replay import validate_log

    m, held, thresholds = member
    assert held
    for spec, _, log in held:
        v = validate_log(m.design.profile, log, min_fit=thresholds)
        figures = {c.channel: round(c.overall.fit_percent, 1) for c in v.channels}
        assert v.error is None, (spec.plan.name, v.error)
        assert v.passed, (m.name, spec.plan.name, figures, thresholds, spec.offsets)
        assert set(thresholds) <= set(figures)
        # the zero errors the zoo drew, as far as the log's rest shows them beyond its noise
        for name, offset in spec.offsets.items():
            if name in v.offsets:
                assert v.offsets[name] == pytest.approx(offset, abs=0.2e5), name


def test_a_wrong_profile_fails_on_the_same_logs(member):
    from imm_ident.replay import validate_log

    m, held, thresholds = member
    wrong = m.design.profile
    if m.drive == "servo_pump":  # a pump delivering a fifth less: every stroke slower
        wrong = _scaled(wrong, ("constants", "pump_displacement"), 0.8)
    else:  # a flow valve opening a third less
        wrong = _scaled(wrong, ("flow_valve", "flow_coefficient"), 0.67)
    results = [validate_log(wrong, log, min_fit=thresholds) for _, _, log in held]
    assert not any(r.passed for r in results), [{c.channel: c.overall.fit_percent for c in r.channels} for r in results]


def _scaled(profile: dict, path: tuple[str, ...], factor: float) -> dict:
    import copy

    out = copy.deepcopy(profile)
    node = out
    for k in path:
        node = node[k]
    if "value" in node:
        node["value"] *= factor
    else:  # a curve: scale its values
        node["y"] = [factor * y for y in node["y"]]
    return out


def test_thresholds_are_the_bundled_ones_where_the_noise_allows(member):
    m, held, thresholds = member
    for name, bundled in zoo.MIN_FIT[m.drive].items():
        ceilings = [c for s, log, _ in held if (c := zoo.noise_ceiling(m.design.profile, log, s.layer, name)) is not None]
        assert thresholds[name] == min(bundled, max(0.0, np.floor(min(ceilings) - zoo.NOISE_MARGIN + 0.5)))
        if min(ceilings) >= bundled + zoo.NOISE_MARGIN - 0.5:
            assert thresholds[name] == bundled


def test_a_failed_simulation_is_a_failed_validation_naming_the_log(member, monkeypatch, tmp_path, capsys):
    from imm_ident.cli import main
    from imm_ident.profile import write_profile
    from imm_ident.replay import validate_log

    m, held, _ = member
    spec, _, log = held[0]
    if m.drive == "servo_pump":
        from imm_ident.sim import servo as sim

        real = sim.simulate

        def broken(*a, **k):  # the kernel gives up half way: NaN from there on
            r = real(*a, **k)
            r.signals["cylinder_pressure"][r.signals["cylinder_pressure"].size // 2:] = np.nan
            return r

        monkeypatch.setattr(sim, "simulate", broken)
    else:
        from imm_ident.sim.valve import ValveMachine

        def broken(self, *a, **k):
            raise FloatingPointError("overflow in the line pressure")

        monkeypatch.setattr(ValveMachine, "simulate", broken)
    v = validate_log(m.design.profile, log)
    assert not v.passed and v.channels == [] and v.error
    profile = tmp_path / "truth.yaml"
    write_profile(profile, m.design.profile)
    with pytest.raises(SystemExit) as exc:
        main(["validate", str(profile), "--log", str(log.path)])
    assert exc.value.code == 1
    out = capsys.readouterr()
    line = next(s for s in out.out.splitlines() if "replay failed" in s)
    assert line.startswith(str(log.path)) and "Traceback" not in out.err


def test_a_profile_without_an_undetermined_value_replays_with_the_fitters_default(member):
    """Values a fit may leave out (servo: friction.v_t0; valve: friction.breakaway_velocity,
    and the relief valve's transient when no step rises freely) replay with their sourced
    defaults, each named in a warning."""
    import copy

    from imm_ident.fitters.core.upstream import defaults
    from imm_ident.replay import validate_log

    m, held, _ = member
    keys = {"servo_pump": ["friction.v_t0"],
            "valve": ["friction.breakaway_velocity", "relief_valve.natural_frequency", "relief_valve.damping_ratio",
                      "relief_valve.delay"]}[m.drive]
    prof = copy.deepcopy(m.design.profile)
    for key in keys:
        section, name = key.split(".")
        del prof[section][name]
    v = validate_log(prof, held[0][2])
    assert v.error is None and v.channels
    for key in keys:
        (w,) = [w for w in v.warnings if f"{key} is not in the profile" in w]
        d = defaults()[key]
        assert f"{d.value:g} {d.unit}" in w
