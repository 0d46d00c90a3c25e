"""Channel maps (source, unit, scale, offset, time) and the NAME.map.yaml / NAME.meta.yaml sidecars."""

from __future__ import annotations

import numpy as np
import pytest

from imm_ident.errors import LogError
from imm_ident.logs import load_map, read_log, read_logs


def _csv(path, header="time [s],PRESS,Pos [mm]", rows=("0,10,100", "0.01,20,90", "0.02,30,80"), meta=()):
    path.write_text("".join(f"# {k}: {v}\n" for k, v in meta) + header + "\n" + "\n".join(rows) + "\n")
    return path


def test_scale_offset_then_unit(tmp_path):
    p = _csv(tmp_path / "a.csv")
    cmap = {"channels": {"cylinder_pressure": {"source": "PRESS", "unit": "bar", "scale": 2.0, "offset": -1.0},
                         "screw_position": {"source": "Pos"}}}
    log = read_log(p, channel_map=cmap)
    # value_SI = SI(raw * scale + offset)
    np.testing.assert_allclose(log["cylinder_pressure"].values, [19e5, 39e5, 59e5])
    # no unit in the map: the header's unit holds
    np.testing.assert_allclose(log["screw_position"].values, [0.1, 0.09, 0.08])
    assert log["cylinder_pressure"].unit == "bar"
    assert "PRESS" not in log and "Pos" not in log


def test_map_naming_a_missing_source(tmp_path):
    p = _csv(tmp_path / "a.csv")
    m = tmp_path / "m.yaml"
    m.write_text("channels:\n  cylinder_pressure: {source: Druck, unit: bar}\n")
    with pytest.raises(LogError, match=r"names source 'Druck' for 'cylinder_pressure', which the log does not have"):
        read_log(p, channel_map=m)


@pytest.mark.parametrize(
    "text, message",
    [
        ("channels:\n  screw_position: {source: Pos, unit: bar}\n", "unit 'bar' is a pressure unit"),
        ("channels:\n  screw_position: {source: Pos, unit: parsec}\n", "unknown unit 'parsec'"),
        ("channels:\n  screw_position: {source: Pos, scale: fast}\n", "'scale' must be a number"),
        ("channels:\n  screw_position: {src: Pos}\n", "unknown key 'src'"),
        ("chanels: {}\n", "unknown key 'chanels'"),
        ("channels: [1, 2\n", "not valid YAML"),
    ],
)
def test_bad_maps(tmp_path, text, message):
    m = tmp_path / "m.yaml"
    m.write_text(text)
    with pytest.raises(LogError, match=message) as e:
        load_map(m)
    assert str(m) in str(e.value)


def test_sidecars_override_the_log_and_the_command_map(tmp_path):
    p = _csv(tmp_path / "run7.csv", meta=[("experiment", "injection"), ("machine", "wrong"), ("mold", "B")])
    (tmp_path / "run7.map.yaml").write_text(
        "channels:\n  cylinder_pressure: {source: PRESS, unit: MPa}\nmetadata: {machine: press-7}\n"
    )
    (tmp_path / "run7.meta.yaml").write_text("experiment: dry_run\n")
    given = {"channels": {"cylinder_pressure": {"source": "PRESS", "unit": "bar"},
                          "screw_position": {"source": "Pos"}},
             "metadata": {"machine": "from-command", "polymer": "PP"}}
    log = read_log(p, channel_map=given)
    np.testing.assert_allclose(log["cylinder_pressure"].values, [10e6, 20e6, 30e6])  # sidecar map: MPa
    np.testing.assert_allclose(log["screw_position"].values, [0.1, 0.09, 0.08])  # command map still applies
    assert log.metadata == {"experiment": "dry_run", "machine": "press-7", "mold": "B", "polymer": "PP"}


def test_one_map_for_all_logs(tmp_path):
    a = _csv(tmp_path / "a.csv")
    b = _csv(tmp_path / "b.csv", rows=("0,1,5", "0.5,2,6"))
    m = tmp_path / "m.yaml"
    m.write_text("channels:\n  cylinder_pressure: {source: PRESS, unit: kPa}\n")
    la, lb = read_logs([a, b], channel_map=m)
    np.testing.assert_allclose(la["cylinder_pressure"].values, [1e4, 2e4, 3e4])
    np.testing.assert_allclose(lb["cylinder_pressure"].values, [1e3, 2e3])
