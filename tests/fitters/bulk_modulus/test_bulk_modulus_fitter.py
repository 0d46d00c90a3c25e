"""The bulk-modulus fitter (imm_ident.fitters.bulk_modulus): simulate -> measure -> fit ->
recover.

Melt cushions (the polymer's modulus (20)-(21), the screw stiffness) and dry runs (the
supply line's oil) of the synthetic servo machine of tests/helpers/servo_machine.py,
measured through its sensor layer. Tolerances are those of issue 7 (twice them at 250 Hz
with doubled noise).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from imm_ident.errors import ProfileError
from tests.helpers.servo_machine import TRUTH, measured, rel


def beta_error(bm, p_lo, p_hi):
    from imm_ident.models.antechamber import polymer_bulk_modulus

    tb = [TRUTH["polymers"]["PP"]["bulk_modulus"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    pg = np.linspace(p_lo, p_hi, 50)
    fit = polymer_bulk_modulus(pg, *(bm[k]["value"] for k in ("beta0", "beta1", "beta2")))
    return float(np.max(np.abs(fit / polymer_bulk_modulus(pg, *tb) - 1.0)))


@pytest.mark.parametrize("rate,noise,factor,drop", [(1000.0, 1.0, 1.0, ()), (250.0, 2.0, 2.0, ()), (1000.0, 1.0, 1.0, ("melt_pressure",))])
def test_polymer_bulk_modulus_round_trip(cushion_logs, rate, noise, factor, drop):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    logs = [measured(lg, seed=50 + i, rate=rate, noise=noise, p_offset=0.3e5, drop=drop) for i, lg in enumerate(cushion_logs)]
    res = BulkModulusFitter().fit(logs, TRUTH)
    assert res.section == ("polymers", "PP")
    bm = res.extra["bulk_modulus"]
    assert set(bm) == {"beta0", "beta1", "beta2"} and all(e["unit"] for e in bm.values())
    assert rel(bm["beta0"]["value"], 1.0e9) < 0.03 * factor
    assert beta_error(bm, res.metrics["p_min"], res.metrics["p_max"]) < 0.03 * factor
    assert res.metrics["p_max"] > 8e7
    rs = res.params["screw_stiffness"]
    assert rel(rs.value, 5.0e-12) < 0.10 * factor and rs.stderr > 0
    # the section as the profile gets it: nested bulk_modulus plus screw_stiffness
    vals = res.section_values()
    assert vals["bulk_modulus"]["beta0"]["source"] == "fit/bulk_modulus"
    assert vals["screw_stiffness"]["unit"] == "m/Pa"
    if drop:
        assert "force balance" in res.segments[0].label


def test_polymer_fast_compression_slow_log():
    """A compression in 0.25 s logged at 100 Hz: the melt pressure kinks at the contact
    within a smoothing window (5 samples), and a block that reached back over the kink
    lost pressure rise that the screw travel still showed (beta0 biased, 3.4 sigma here;
    -24 % on a zoo machine with a short cushion)."""
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from tests.helpers.reference_machines import cushion_log, large_servo_machine

    prof = large_servo_machine()
    logs = [cushion_log(prof, f"cushion_{i}", 100.0, c, 7 + i, ramp_time=0.25) for i, c in enumerate((0.015, 0.07))]
    res = BulkModulusFitter().fit(logs, prof)
    b, truth = res.extra["bulk_modulus"]["beta0"], prof["polymers"]["PP"]["bulk_modulus"]["beta0"]["value"]
    assert res.ok and rel(b["value"], truth) < 0.03
    assert abs(b["value"] - truth) < 2.0 * b["stderr"]


def test_polymer_one_cushion_volume(cushion_logs):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    res = BulkModulusFitter().fit([measured(cushion_logs[1], seed=60)], TRUTH)
    assert "screw_stiffness" not in res.params
    assert "one cushion volume only" in " ".join(res.warnings)
    # r_s held at the profile's value: beta still comes out right
    assert rel(res.extra["bulk_modulus"]["beta0"]["value"], 1.0e9) < 0.03


@pytest.mark.parametrize("rate,noise,factor", [(1000.0, 1.0, 1.0), (250.0, 2.0, 2.0)])
def test_oil_bulk_modulus_round_trip(dry_logs, rate, noise, factor):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter
    from imm_ident.models.oil import bulk_modulus

    prof = copy.deepcopy(TRUTH)
    prof["oil"]["supply_line"] = {"beta0": {"value": 1.0e9, "unit": "Pa"}, "beta1": {"value": 0.0, "unit": "1"}, "beta2": {"value": 0.0, "unit": "1/Pa"}}
    logs = [measured(lg, seed=70 + i, rate=rate, noise=noise) for i, lg in enumerate(dry_logs)]
    res = BulkModulusFitter().fit(logs, prof)
    assert res.section == ("oil",)
    sl = res.extra["supply_line"]
    pg = np.linspace(2e6, 1.4e7, 20)
    tb = [TRUTH["oil"]["supply_line"][k]["value"] for k in ("beta0", "beta1", "beta2")]
    fit = bulk_modulus(pg, sl["beta0"]["value"], sl["beta1"]["value"], sl["beta2"]["value"])
    assert np.max(np.abs(fit / bulk_modulus(pg, *tb) - 1)) < 0.05 * factor
    assert sl["beta0"]["stderr"] > 0


def test_bulk_modulus_bad_input(dry_logs, cushion_logs):
    from imm_ident.fitters.bulk_modulus import BulkModulusFitter

    prof = copy.deepcopy(TRUTH)
    del prof["pump"]["eta_vol0"]
    with pytest.raises(ProfileError, match="pump.eta_vol0.*fit pump"):
        BulkModulusFitter().fit([measured(dry_logs[0], seed=8)], prof)
    prof = copy.deepcopy(TRUTH)
    del prof["friction"]
    with pytest.raises(ProfileError, match="friction.d_v.*fit friction"):
        BulkModulusFitter().fit([measured(cushion_logs[0], seed=8, drop=("melt_pressure",))], prof)
