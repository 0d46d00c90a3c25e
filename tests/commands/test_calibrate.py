"""`imm-ident calibrate RECIPE`: the prediction bands of its validation (issue 15, item 4)."""

from __future__ import annotations

import json


def test_calibrate_reports_the_share_inside_the_band_per_validated_channel(run_cli, repo_root, tmp_path):
    r = run_cli("calibrate", repo_root / "recipes" / "demo-valve-01.yaml", "--out", tmp_path, "--bands", "20", "--seed", "4",
                "--json")
    assert r.returncode == 0, r.stderr
    (summary,) = json.loads(r.stdout)
    (v,) = summary["validation"]
    bands = v["bands"]
    assert bands["draws"] == 20 and bands["seed"] == 4 and bands["failed"] == 0 and bands["parameters_drawn"] > 5
    assert set(bands["channels"]) == {c["channel"] for c in v["channels"]}
    for share in bands["channels"].values():
        assert 0.0 <= share["inside"] <= share["inside_with_noise"] <= 1.0 and share["n_samples"] > 100
    assert "band 95% of 20 draws over" in r.stderr  # the progress line
    report = (tmp_path / "demo-valve-01-report.html").read_text()
    assert "in 95 % band" in report
    profile = (tmp_path / "demo-valve-01.yaml").read_text()
    assert "correlations:" in profile  # the fits records hold what the bands draw with
    r = run_cli("calibrate", repo_root / "recipes" / "demo-valve-01.yaml", "--out", tmp_path / "b", "--no-bands", "--no-plots",
                "--json")
    assert r.returncode == 0, r.stderr
    assert "bands" not in json.loads(r.stdout)[0]["validation"][0]
