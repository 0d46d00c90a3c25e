"""Per-subsystem fitters (fitters.md). See `imm_ident.fitters.base` for the contract."""
