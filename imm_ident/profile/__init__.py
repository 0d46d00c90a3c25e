"""The machine profile (profile.md): typed model, checked reading, atomic merging writes.

    read_profile(path) -> dict        the validated plain mapping (what fitters get)
    read_unfilled(path) -> list       the given values still to be filled in (value: null)
    load_profile(path) -> model       the same as a pydantic model
    write_profile(path, data)         a whole profile, comments of an existing file kept
    update_profile(path, section, values, fits_record)   merge one section, append a record
    update_profile_sections(path, {section: values}, fits_record)   several sections in one write
    fits_record(subsystem=, logs=, method=, metrics=, warnings=) -> dict
    missing_for_simulation(profile) -> list[str]         what a simulator still lacks
    json_schema() -> dict             the JSON Schema shipped as schema.json
"""

from __future__ import annotations

from pathlib import Path

from imm_ident.profile.check import missing_for_simulation
from imm_ident.profile.io import (
    ProfileInvalid,
    ProfileIssue,
    fits_record,
    load_profile,
    read_profile,
    read_unfilled,
    update_profile,
    update_profile_sections,
    write_profile,
)
from imm_ident.profile.schema import SCHEMA_ID, json_schema

SCHEMA_FILE = Path(__file__).with_name("schema.json")

__all__ = [
    "SCHEMA_FILE",
    "SCHEMA_ID",
    "ProfileInvalid",
    "ProfileIssue",
    "fits_record",
    "json_schema",
    "load_profile",
    "missing_for_simulation",
    "read_profile",
    "read_unfilled",
    "update_profile",
    "update_profile_sections",
    "write_profile",
]
