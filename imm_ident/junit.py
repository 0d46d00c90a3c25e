"""JUnit XML for CI: one test case per fit and per validated channel (validate, calibrate).

When GITHUB_ACTIONS is set, failures are also printed as `::error ...` annotations.
"""

from __future__ import annotations

import os
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Case:
    suite: str  # machine id
    name: str  # "fit friction", "validate injection_A_fast.mcap cylinder_pressure"
    seconds: float = 0.0
    failure: str | None = None  # the figure and the threshold
    skipped: str | None = None


def write_junit(path: str | Path, cases: list[Case]) -> None:
    suites = ET.Element("testsuites")
    by_suite: dict[str, list[Case]] = {}
    for c in cases:
        by_suite.setdefault(c.suite, []).append(c)
    for sname, scases in by_suite.items():
        s = ET.SubElement(
            suites,
            "testsuite",
            name=sname,
            tests=str(len(scases)),
            failures=str(sum(c.failure is not None for c in scases)),
            skipped=str(sum(c.skipped is not None for c in scases)),
            time=f"{sum(c.seconds for c in scases):.3f}",
        )
        for c in scases:
            tc = ET.SubElement(s, "testcase", classname=sname, name=c.name, time=f"{c.seconds:.3f}")
            if c.failure is not None:
                ET.SubElement(tc, "failure", message=c.failure).text = c.failure
            elif c.skipped is not None:
                ET.SubElement(tc, "skipped", message=c.skipped)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    ET.ElementTree(suites).write(tmp, encoding="utf-8", xml_declaration=True)
    os.replace(tmp, path)


def annotate(cases: list[Case], file: str | None = None) -> None:
    """GitHub Actions annotations for the failures, when running there."""
    if not os.environ.get("GITHUB_ACTIONS"):
        return
    for c in cases:
        if c.failure is not None:
            where = f" file={file}" if file else ""
            msg = c.failure.replace("%", "%25").replace("\n", "%0A")
            print(f"::error{where},title={c.suite}: {c.name}::{msg}", file=sys.stdout)
