"""Simulators of both drives, built on `imm_ident.models`."""
