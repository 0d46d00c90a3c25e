"""`imm_ident.fitters.base`: what a fit result gives the profile besides its values."""

from __future__ import annotations

from imm_ident.fitters.base import Estimate, FitResult


def test_key_correlations_name_the_profile_keys_and_leave_the_fitters_own_names_out():
    r = FitResult("filling", ("molds", "A"), {"r_fz": Estimate(9e7, "Pa s^n m^-n", 5e6), "t_fz1": Estimate(0.05, "s", 0.003),
                                              "t_fz2": Estimate(0.1, "s", 0.002)},
                  correlations={("ln_r_fz", "t_fz1"): -0.8, ("t_fz1", "t_fz2"): 0.6, ("x_fe", "t_fz1"): 0.3})
    assert r.key_correlations() == {"molds.A.r_fz:molds.A.t_fz1": -0.8, "molds.A.t_fz1:molds.A.t_fz2": 0.6}
    nested = FitResult("bulk-modulus", ("polymers", "PP"), {"screw_stiffness": Estimate(5e-12, "m/Pa", 7e-14)},
                       extra={"bulk_modulus": {"beta0": {"value": 1e9, "unit": "Pa", "stderr": 7e6},
                                               "beta1": {"value": 9.8, "unit": "1", "stderr": 0.3}}},
                       correlations={("beta0", "beta1"): -0.95, ("r_s", "beta0"): 0.2})
    assert nested.key_correlations() == {"polymers.PP.bulk_modulus.beta0:polymers.PP.bulk_modulus.beta1": -0.95}
