"""imm-ident: identify and calibrate hydraulic injection molding machines from logs."""

__version__ = "0.1.0"
