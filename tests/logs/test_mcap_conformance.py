"""Every input file of the MCAP conformance suite (shared/external/mcap-conformance/).

The 416 files hold every combination of the format's writer features (chunked or not,
message and chunk indexes, statistics, summary offsets, schemas and channels repeated in
the summary or not, padded records). For each one the topics and message counts the
reader reports must be those of the `mcap` package's own linear reader (with its CRC
checks on), and the CLI must exit 0 or 2, never with a traceback. The files are read in
this process (416 subprocesses would take minutes); a few also through a real one.
"""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from imm_ident.errors import LogError
from imm_ident.logs import read_log

SUITE = Path(__file__).resolve().parents[3] / "shared" / "external" / "mcap-conformance"
if not SUITE.is_dir():  # a clone beside shared/ (the project's layout), or the shared tree itself
    SUITE = Path("/work/shared/external/mcap-conformance")
FILES = sorted(SUITE.glob("*/*.mcap"))


def reference_counts(path: Path) -> Counter:
    """Messages per topic as `mcap`'s non-seeking reader finds them, CRCs validated."""
    from mcap.reader import NonSeekingReader

    with open(path, "rb") as f:
        return Counter(ch.topic for _s, ch, _m in NonSeekingReader(f, validate_crcs=True).iter_messages(log_time_order=False))


def test_the_suite_is_there():
    assert len(FILES) == 416, f"expected the 416 conformance files in {SUITE}"


def test_topics_and_counts_agree_with_the_mcap_reader_on_every_file():
    wrong, failed = [], []
    for p in FILES:
        want = reference_counts(p)
        try:
            log = read_log(p)
        except LogError as exc:
            failed.append(f"{p.name}: {exc}")
            continue
        got = Counter()
        for t in log.topics:
            got[t.topic] += t.messages
        got = +got  # topics without messages are listed but are no topic of the reference
        if got != want:
            wrong.append(f"{p.name}: {dict(got)} != {dict(want)}")
        n = sum(want.values())
        if n:
            assert log.format == f"mcap ({n} message{'s' if n > 1 else ''} on 1 topic, no numeric fields)", p.name
            (t,) = [t for t in log.topics if t.messages]
            assert t.note and t.message_encoding in t.note, (p.name, t)
        else:
            assert log.format == "mcap (no messages)", p.name
    assert not failed, f"{len(failed)} of {len(FILES)} refused: " + "; ".join(failed[:5])
    assert not wrong, f"{len(wrong)} of {len(FILES)} disagree: " + "; ".join(wrong[:5])


def test_inspect_exits_0_on_every_file(capsys):
    """One `inspect --json` over all 416 files (the command takes many logs): exit 0, a
    record per file with the reference's message count, nothing on stderr."""
    import json

    from imm_ident.cli import main

    try:
        main(["inspect", *map(str, FILES), "--json"])
        code = 0
    except SystemExit as e:
        code = e.code if isinstance(e.code, int) else 1
    out = capsys.readouterr()
    assert code == 0 and out.err == "", out.err[-2000:]
    records = json.loads(out.out)["logs"]
    assert [r["path"] for r in records] == [str(p) for p in FILES]
    for p, r in zip(FILES, records):
        assert sum(t["messages"] for t in r["topics"]) == sum(reference_counts(p).values()), p.name


@pytest.mark.parametrize("name", [
    "TenMessages/TenMessages-ch-chx-mx-pad-rsh-st-sum.mcap",  # channels not repeated in the summary
    "OneMessage/OneMessage-ch-chx-mx-rch-st.mcap",  # schemas not repeated
    "OneSchemalessMessage/OneSchemalessMessage-pad.mcap",  # no summary, no chunks, padded records
])
def test_inspect_through_a_real_subprocess(run_cli, name):
    r = run_cli("inspect", str(SUITE / name))
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""
    n = sum(reference_counts(SUITE / name).values())
    assert f"{n} message" in r.stdout and "no numeric fields" in r.stdout
    assert "topic 'example'" in r.stdout and "not read" in r.stdout
