"""The HTML report: self-contained, verdict at the top, every image rendered in a browser."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from imm_ident.calibration import FitOutcome, MachineOutcome, TruthCheck, ValidationOutcome, junit_cases
from imm_ident.fitters.base import Estimate, FitResult
from imm_ident.report import write_report
from imm_ident.validation import compare_channel


def _png(path: Path) -> Path:
    from imm_ident.plotting import subplots

    fig, ax = subplots(figsize=(3, 2))
    ax.plot([0, 1, 2], [0, 1, 4])
    fig.savefig(path, dpi=50)
    return path


def outcome(tmp_path: Path, *, good: bool = True) -> MachineOutcome:
    import numpy as np

    res = FitResult("friction", ("friction",), {"d_c": Estimate(1500.0, "N", 12.0), "v_t0": Estimate(0.008, "m/s", None, "at a bound")},
                    method="least squares", metrics={"rmse": 10.0}, warnings=("d_q and d_v correlated (0.97)",))
    t = np.linspace(0, 1, 50)
    ch = compare_channel("cylinder_pressure", t, np.sin(t), t, np.sin(t) * (1.0 if good else 0.2), unit="Pa", threshold=90.0)
    o = MachineOutcome("demo-x", tmp_path / "r.yaml", tmp_path / "p.yaml")
    o.fits = [FitOutcome("friction", [tmp_path / "a.mcap"], True, 0.1, res, plots=[_png(tmp_path / "fit.png")])]
    o.truth_checks = [TruthCheck("friction.d_c", 1500.0, 1490.0, "3 %", True, "+0.67 %")]
    o.validations = [ValidationOutcome(tmp_path / "v.mcap", [ch], plots=[_png(tmp_path / "val.png")])]
    o.baseline = {"friction": {"d_c": {"value": 1400.0}}}
    return o


def test_report_is_self_contained_with_verdict(tmp_path):
    path = write_report(tmp_path / "report.html", outcome(tmp_path))
    text = path.read_text()
    assert "PASS" in text and "id='verdict'" in text
    assert text.count("data:image/png;base64,") == 2
    assert not re.search(r"(src|href)=[\"']https?://", text)  # nothing fetched from a network
    assert "+7.14 %" in text  # drift against the baseline: 1500 vs 1400
    assert "d_q and d_v correlated" in text


def test_failing_channel_gives_fail_verdict_and_junit_failure(tmp_path):
    o = outcome(tmp_path, good=False)
    assert not o.passed
    text = write_report(tmp_path / "report.html", o).read_text()
    assert "FAIL" in text.split("</p>")[0]
    cases = junit_cases(o)
    failed = [c for c in cases if c.failure]
    assert len(failed) == 1 and "below threshold 90 %" in failed[0].failure


CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.mark.browser
@pytest.mark.skipif(CHROMIUM is None, reason="no Chromium installed (apt-get install chromium)")
def test_report_renders_in_headless_chromium(tmp_path):
    path = write_report(tmp_path / "report.html", outcome(tmp_path))
    # a probe appended to a copy: counts images the browser actually decoded
    probe = tmp_path / "probe.html"
    probe.write_text(path.read_text().replace(
        "</body>",
        "<script>window.addEventListener('load',()=>{const i=[...document.images];"
        "document.body.setAttribute('data-rendered', i.filter(x=>x.complete&&x.naturalWidth>0).length+'/'+i.length);"
        "document.body.setAttribute('data-verdict', document.getElementById('verdict').textContent);});</script></body>"))
    r = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         f"--user-data-dir={tmp_path / 'chrome'}", "--virtual-time-budget=5000", "--dump-dom", probe.as_uri()],
        capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr[-2000:]
    m = re.search(r'data-rendered="(\d+)/(\d+)"', r.stdout)
    assert m, r.stdout[:2000]
    assert m.group(1) == m.group(2) == "2"
    assert re.search(r'data-verdict="PASS:', r.stdout)


def test_a_known_miss_is_shown_but_does_not_fail(tmp_path):
    o = outcome(tmp_path)
    o.truth_checks.append(TruthCheck("molds.A.t_fz1", 0.01, 0.05, "10 %", False, "-80 %", known="not excited"))
    assert o.passed
    text = write_report(tmp_path / "report.html", o).read_text()
    assert "known to miss: not excited" in text
    case = [c for c in junit_cases(o) if c.name == "truth molds.A.t_fz1"][0]
    assert case.failure is None and "not excited" in case.skipped
    o.truth_checks[-1].known = None
    assert not o.passed


def test_a_failed_figure_is_shown_and_does_not_fail_the_fit(tmp_path):
    o = outcome(tmp_path)
    o.fits[0].plot_error = "plot failed: ValueError: no data"
    assert o.passed
    assert "plot failed: ValueError: no data" in write_report(tmp_path / "report.html", o).read_text()


def test_the_validation_shows_the_share_inside_the_prediction_band(tmp_path):
    import numpy as np

    from imm_ident.calibration import fmt_outcome
    from imm_ident.replay.bands import Bands, band_of

    o = outcome(tmp_path)
    t = np.linspace(0, 1, 50)
    band = band_of("cylinder_pressure", t, np.sin(t), np.sin(t) + np.linspace(-1e-3, 1e-3, 40)[:, None], noise=0.0)
    o.validations[0].bands = Bands(40, 2, 0, 12, channels={"cylinder_pressure": band}, reasons=["diverged"])
    text = write_report(tmp_path / "report.html", o).read_text()
    assert "in 95 % band" in text and "100.0 %" in text
    assert "band 95% of 40 draws over 12 parameters (seed 0), 2 simulation(s) failed (diverged)" in text
    assert "v.mcap: band 95% of 40 draws" in fmt_outcome(o)


def test_the_identifiability_account_is_in_the_report(tmp_path):
    from dataclasses import replace

    from imm_ident.identifiability import Identifiability

    o = outcome(tmp_path)
    fo = o.fits[0]
    acc = {"d_c": Identifiability("determined", None, (1476.5, 1523.5), "covariance", None),
           "v_t0": Identifiability("weak", "at a bound of the fit", (0.001, 0.012), "profile likelihood",
                                   "a dry_run with strokes at 2, 5 and 10 mm/s", bound_hits=("lower",)),
           "d_q": Identifiability("undetermined", "not excited by these logs", None, None, "a dry_run at 5 speeds")}
    fo.result = replace(fo.result, identifiability=acc)
    text = write_report(tmp_path / "report.html", o).read_text()
    assert "determined</td>" in text and "1476.5 .. 1523.5" in text
    assert "weak: at a bound of the fit" in text and "(bound) 0.001 .. 0.012" in text and "profile likelihood" in text
    # an undetermined parameter not written still has its row, and what would inform it
    assert "<td class='l'>d_q</td><td colspan='3'>not written</td>" in text
    assert "undetermined: not excited by these logs" in text
    assert "<code>v_t0</code>: a dry_run with strokes at 2, 5 and 10 mm/s" in text
    assert "<code>d_q</code>: a dry_run at 5 speeds" in text
