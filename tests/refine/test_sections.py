"""What a refinement writes (`imm_ident.refine.sections`, `write_refined`): refined
values with `source: fit/refine`, curves whole with their refined knots, nothing for a
value without a standard error, in one atomic write with one `fits` record."""

from __future__ import annotations

import pytest

from imm_ident.refine import refined_profile, sections, write_refined
from imm_ident.refine.estimate import RefineResult, Refined


def _result(*refined: Refined) -> RefineResult:
    return RefineResult(list(refined), {}, {}, {}, {}, {}, {}, (), 100, 10, 1.0, 50.0, 40.0, "done")


def test_sections_write_scalars_nested_values_and_curve_knots(servo_truth):
    curve = servo_truth["molds"]["A"]["r_no_x"]
    res = _result(Refined("friction.d_c", 800.0, 810.0, 5.0, "N", 0.0, float("inf")),
                  Refined("polymers.PP.bulk_modulus.beta0", 1e9, 1.01e9, 1e7, "Pa", 1e-3, float("inf")),
                  Refined("molds.A.r_no_x[2]", curve["y"][2], 4.0e7, 2.0e5, "Pa s^n m^-n", 1e-3, float("inf")),
                  Refined("molds.A.t_fz1", 0.05, 0.07, None, "s", 0.0, float("inf"), note="singular"))
    out = sections(res, servo_truth)
    assert out[("friction",)]["d_c"] == {"value": 810.0, "unit": "N", "stderr": 5.0, "source": "fit/refine"}
    assert out[("polymers", "PP", "bulk_modulus")]["beta0"]["value"] == 1.01e9
    new_curve = out[("molds", "A")]["r_no_x"]
    assert new_curve["y"][2] == 4.0e7 and new_curve["y"][:2] == curve["y"][:2] and new_curve["source"] == "fit/refine"
    assert new_curve["x"] == curve["x"]
    assert "t_fz1" not in out[("molds", "A")]  # no standard error: kept as it was
    assert servo_truth["molds"]["A"]["r_no_x"]["y"][2] != 4.0e7  # the profile itself untouched
    new = refined_profile(servo_truth, res)
    assert new["friction"]["d_c"]["value"] == 810.0 and new["friction"]["d_v"] == servo_truth["friction"]["d_v"]


def test_write_refined_is_one_write_with_one_fits_record(tmp_path, valve_data):
    from imm_ident.profile import read_profile

    path = tmp_path / "v.yaml"
    path.write_text((valve_data / "truth.yaml").read_text())
    prof = read_profile(path)
    log = valve_data / "flow_valve_sweep_1.mcap"
    res = _result(Refined("friction.coulomb_force", 800.0, 790.0, 4.0, "N", 0.0, float("inf")),
                  Refined("oil.bulk_modulus", 1e9, 1.1e9, 1e7, "Pa", 1e-3, float("inf")))
    written = write_refined(path, res, prof, [log])
    assert sorted(written) == ["friction.coulomb_force", "oil.bulk_modulus"]
    got = read_profile(path)
    assert got["friction"]["coulomb_force"]["value"] == 790.0 and got["oil"]["bulk_modulus"]["source"] == "fit/refine"
    assert [f["subsystem"] for f in got["fits"]] == ["refine"]
    assert got["fits"][0]["metrics"]["n_samples"] == 100


def test_a_write_that_would_break_the_profile_leaves_it_as_it_was(tmp_path, valve_data):
    from imm_ident.errors import ImmIdentError
    from imm_ident.profile import read_profile

    path = tmp_path / "v.yaml"
    path.write_text((valve_data / "truth.yaml").read_text())
    before = path.read_bytes()
    prof = read_profile(path)
    res = _result(Refined("friction.coulomb_force", 800.0, 790.0, 4.0, "N", 0.0, float("inf")),
                  Refined("oil.bulk_modulus", 1e9, -1.0, 1e7, "Pa", 1e-3, float("inf")))  # out of its range
    with pytest.raises(ImmIdentError):
        write_refined(path, res, prof, [valve_data / "flow_valve_sweep_1.mcap"])
    assert path.read_bytes() == before
