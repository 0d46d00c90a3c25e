"""`imm-ident fit bulk-modulus`: polymer bulk modulus (20) and screw stiffness, or the oil's."""

from imm_ident.fitters.bulk_modulus.fitter import BulkModulusFitter

__all__ = ["BulkModulusFitter"]
