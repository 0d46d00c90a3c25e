"""Reading, checking and writing profile files (profile.md): the public names, from
`reading`, `writing`, `records` and `yaml_text` beside this module.

Reading: ruamel.yaml's round-trip loader (YAML 1.2) keeps the comments, key order and
the line of every key. A first pass over the parser events refuses tags, anchors and
aliases, which a profile never holds; then the document is checked against the typed
model of `imm_ident.profile.schema`. Every error names the key path and the line.

Writing: the new content is merged into the round-trip tree of the existing file, so its
comments, key order and the spelling of unchanged numbers stay as they were; new floats
are spelled so that a YAML 1.1 reader (PyYAML) also reads them as floats (``1.0e-12``,
``2.0e+7``), and strings that such a reader would take for a bool, number, null or date
are quoted. The text is written beside the profile, fsynced and renamed over it, all
under the profile's write lock (`imm_ident.profile.lock`), so that concurrent writers
each merge into the other's result instead of replacing it.
"""

from __future__ import annotations

from imm_ident.profile.reading import (
    ProfileInvalid,
    ProfileIssue,
    check_plain,
    check_text,
    load_profile,
    read_profile,
    read_unfilled,
    strip_unfilled,
    to_plain,
    unfilled,
)
from imm_ident.profile.records import fits_record, now_utc, sha256_file
from imm_ident.profile.writing import atomic_write, dump_text, update_profile, update_profile_sections, write_new_profile, write_profile
from imm_ident.profile.yaml_text import float_text

__all__ = [
    "ProfileIssue",
    "ProfileInvalid",
    "read_profile",
    "read_unfilled",
    "strip_unfilled",
    "unfilled",
    "load_profile",
    "write_profile",
    "update_profile",
    "update_profile_sections",
    "write_new_profile",
    "fits_record",
    "dump_text",
    "check_text",
    "check_plain",
    "to_plain",
    "atomic_write",
    "now_utc",
    "sha256_file",
    "float_text",
]
