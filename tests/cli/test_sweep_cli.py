"""``srbdesign sweep``: the sweep job of a batch config from the command line."""

from __future__ import annotations

import json

import pytest
from typer.testing import CliRunner

from srbdesign.cli import app

runner = CliRunner()


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_sweep_beta_with_baseline_and_max_beta(tmp_path):
    """Peaks against beta with R_a/R_d (eqs 23, 24) against beta = 0 (the IRM-SRB), and the
    Figure 11 read-out; the baseline point itself has R_a = R_d = 0."""
    out = tmp_path / "res"
    r = invoke("sweep", "--parameter", "beta", "--values", "0:0.3:0.1", "--amplitude", 0.3, "--period", 1,
               "--duration", 40, "--roller-mass-ratio", 0.005, "--baseline", "beta=0",
               "--compare", "r", "--target", 0.0822, "--max-beta", "--out", out, "--json", "--jobs", 1)
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    pts = doc["series"][0]["points"]
    assert [p["value"] for p in pts] == pytest.approx([0.0, 0.1, 0.2, 0.3])
    assert pts[0]["R_a_pct"] == 0.0 and pts[0]["R_d_pct"] == 0.0
    assert all(p["R_d_pct"] > 0 for p in pts[1:])
    assert 0.0 < doc["series"][0]["max_beta"]["beta"] < 2.0
    assert (out / "jobs" / "sweep.json").is_file() and (out / "report.html").is_file()


@pytest.mark.parametrize("args, message", [
    (["--values", "0:1"], "--values = '0:1': expected numbers as START:STOP:STEP"),
    (["--values", "0,0.1", "--baseline", "beta"], "--baseline = 'beta': expected NAME=VALUE pairs"),
    (["--values", "0,0.1", "--compare", "x"], "compare: got 'x', expected one of err, r"),
])
def test_sweep_bad_input(tmp_path, args, message):
    r = invoke("sweep", "--parameter", "beta", "--amplitude", 0.3, "--period", 1, *args, "--out", tmp_path / "o")
    assert r.exit_code == 1, r.output
    assert message in r.stderr
