"""`imm-ident fit bulk-modulus`: polymer bulk modulus (20) and screw stiffness, or the oil's.

- `fitter`: `BulkModulusFitter`, which section the logs given fit;
- `polymer`: the polymer's modulus (20) and the screw stiffness from melt cushions (21);
- `oil`: the supply line's modulus from dry runs (the pump's volume balance);
- `cushions`: the melt cushions' compression samples and their melt pressure's zero;
- `plots`: the figures.
"""

from imm_ident.fitters.bulk_modulus.cushions import CushionData, cushion_samples, cushion_zero, melt_pressure_from_force
from imm_ident.fitters.bulk_modulus.fitter import BulkModulusFitter
from imm_ident.fitters.bulk_modulus.oil import fit_oil
from imm_ident.fitters.bulk_modulus.polymer import UNITS, fit_polymer

__all__ = ["UNITS", "BulkModulusFitter", "CushionData", "cushion_samples", "cushion_zero", "fit_oil", "fit_polymer", "melt_pressure_from_force"]
