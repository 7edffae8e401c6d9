"""``srbdesign run``: deterministic JSON, --jobs 2 == --jobs 1, the report renders, a failing job
does not lose the others' results, exit codes (docs/batch.md).

Short harmonics (``duration``/``ramp_time``) and the two synthetic example records keep this fast.
"""

from __future__ import annotations

import json
import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from srbdesign.cli import app

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "records" / "examples"

CONFIG = f"""
name: mini
title: "Mini study"
defaults:
  records_dir: {EXAMPLES}
  bearing: {{theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1, arc_range: 0.0105, roller_mass_ratio: 0.005}}
  ramp_time: 5
  duration: 20
jobs:
  - name: size
    kind: size
    pga: 0.4
    target: 0.1
    mass: 4000
    srbs: 4
    period: 0.5
    ramp_time: 2.5
    duration: 10
  - name: verify
    kind: verify
    design: size
    records: [pulse.yaml, sine-burst.yaml]
    tolerance: 5          # synthetic records: the point here is the plumbing, not the verdict
  - name: analyze
    kind: analyze
    amplitude: 0.3
    period: 1
    beta: 0.2
  - name: sweep-h
    kind: sweep
    parameter: beta
    values: [0, 0.2]
    series: {{parameter: A_g, values: [0.2, 0.4]}}
    period: 1
    target: 0.0822
    max_beta: true
    scan_step: 0.1
    beta_tol: 0.01
    baseline: {{name: IRM-SRB, beta: 0}}
    compare: r
  - name: sweep-r
    kind: sweep
    records: [pulse.yaml, sine-burst.yaml]
    parameter: beta
    values: [0.1, 0.3]
    baseline: {{name: IRM-SRB, beta: 0}}
    compare: r
    loops_records: [pulse]
    spectra: true
"""

BROKEN_JOB = """
  - name: broken
    kind: size
    pga: 0.4
    target: 0.5           # above the PGA demand: size refuses it when the job runs
"""


def run(tmp_path: Path, text: str, out: str, *extra: str):
    cfg = tmp_path / "mini.yaml"
    cfg.write_text(textwrap.dedent(text), encoding="utf-8")
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / out), *extra])
    return res, tmp_path / out


def json_files(folder: Path) -> dict[str, str]:
    files = sorted(folder.glob("*.json")) + sorted((folder / "jobs").glob("*.json"))
    return {str(p.relative_to(folder)): p.read_text(encoding="utf-8") for p in files}


@pytest.fixture(scope="module")
def two_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("batch")
    r1, o1 = run(tmp, CONFIG, "a", "--jobs", "1")
    r2, o2 = run(tmp, CONFIG, "b", "--jobs", "1")
    r3, o3 = run(tmp, CONFIG, "c", "--jobs", "2")
    return (r1, o1), (r2, o2), (r3, o3)


def test_all_ok_exit_0(two_runs):
    (res, out), _, _ = two_runs
    assert res.exit_code == 0, res.output
    summary = json.loads((out / "summary.json").read_text())
    assert summary["exit_code"] == 0 and summary["ok"] is True
    assert [j["status"] for j in summary["jobs"]] == ["ok"] * 5
    assert summary["jobs"][1]["passed"] is True
    for name in ("size", "verify", "analyze", "sweep-h", "sweep-r"):
        assert (out / "jobs" / f"{name}.json").is_file()
    assert (out / "tables" / "sweep-h_max_beta.csv").read_text().startswith("# written by srbdesign")
    assert (out / "figures" / "sweep-r" / "loops_pulse.png").is_file()
    assert (out / "figures" / "sweep-r" / "spectra_all.png").is_file()


def test_two_runs_identical_json(two_runs):
    (_, o1), (_, o2), _ = two_runs
    a, b = json_files(o1), json_files(o2)
    assert len(a) == 6 and a == b
    assert (o1 / "tables" / "sweep-h.csv").read_text() == (o2 / "tables" / "sweep-h.csv").read_text()


def test_jobs_2_same_as_jobs_1(two_runs):
    (_, o1), _, (res3, o3) = two_runs
    assert res3.exit_code == 0, res3.output
    assert json_files(o1) == json_files(o3)


def test_sweep_document(two_runs):
    (_, out), _, _ = two_runs
    doc = json.loads((out / "jobs" / "sweep-h.json").read_text())
    assert doc["parameter"] == "beta" and doc["symbol"] == "beta"
    assert [s["label"] for s in doc["series"]] == ["A_g = 0.2", "A_g = 0.4"]
    pt = doc["series"][1]["points"][1]
    assert pt["value"] == 0.2
    # eqs (23), (24) against the baseline
    assert pt["R_a_pct"] == pytest.approx((pt["peak_acceleration_g"] / pt["baseline"]["peak_acceleration_g"] - 1) * 100)
    assert pt["R_d_pct"] == pytest.approx((1 - pt["peak_displacement_m"] / pt["baseline"]["peak_displacement_m"]) * 100)
    assert doc["series"][0]["points"][0]["R_a_pct"] == 0.0  # beta = 0 is the baseline itself
    mb = doc["series"][0]["max_beta"]
    assert mb["beta"] > 0 and mb["peak_acceleration_g"] <= 0.0822
    rec = json.loads((out / "jobs" / "sweep-r.json").read_text())
    assert rec["excitation"]["records"] == ["pulse", "sine-burst"]
    assert {r["id"] for r in rec["series"][0]["points"][0]["records"]} == {"pulse", "sine-burst"}


def test_report_renders(two_runs):
    (_, out), _, _ = two_runs
    page = (out / "report.html").read_text()
    assert page.count("data:image/png;base64,") >= 10
    assert "<h3>Verification table</h3>" in page and "<h3>Beta search (eqs 16, 20-22)</h3>" in page
    assert "<th>record</th><th>set</th><th>PGA [g]</th>" in page
    assert "<h3>Eq (10): slope and friction</h3>" in page
    assert 'src="figures/' not in page  # self-contained
    md = (out / "report.md").read_text()
    assert "![beta search trace](figures/size/beta_search.png)" in md
    assert "| record | set | PGA [g] |" in md
    assert "Maximum beta (Figure 11 read-out)" in md


def test_failing_job_keeps_the_others(tmp_path):
    res, out = run(tmp_path, CONFIG.split("  - name: verify")[0] + BROKEN_JOB, "x")
    assert res.exit_code == 1
    assert "Error in mini/broken (size): jobs[1].target = 0.5: expected a target below the PGA demand 0.4 g" in res.output
    summary = json.loads((out / "summary.json").read_text())
    assert [(j["name"], j["status"]) for j in summary["jobs"]] == [("size", "ok"), ("broken", "error")]
    assert summary["exit_code"] == 1
    assert json.loads((out / "jobs" / "size.json").read_text())["beta"] > 0
    assert json.loads((out / "jobs" / "broken.json").read_text())["status"] == "error"
    assert "broken" in (out / "report.md").read_text()


def test_failing_verify_exits_1(tmp_path):
    text = CONFIG.split("  - name: analyze")[0].replace("tolerance: 5", "tolerance: 0\n    target: 0.01")
    res, out = run(tmp_path, text, "v")
    assert res.exit_code == 1
    summary = json.loads((out / "summary.json").read_text())
    assert summary["jobs"][1]["passed"] is False


def test_refuses_foreign_output_folder(tmp_path):
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "notes.txt").write_text("keep me")
    res, _ = run(tmp_path, "defaults: {amplitude: 0.3, period: 1, duration: 5}\njobs: [{kind: analyze}]\n", "mine")
    assert res.exit_code == 1
    assert "was not written by srbdesign; not writing into it" in res.output
    assert (tmp_path / "mine" / "notes.txt").read_text() == "keep me"


def test_paper_design_example_reports_nf34_missing(tmp_path, shared_peer_dir):
    res = CliRunner().invoke(app, ["run", str(REPO / "configs" / "paper-design-example.yaml"),
                                   "--out", str(tmp_path / "pde"), "--records-dir", str(shared_peer_dir),
                                   "--jobs", "1"])
    assert res.exit_code == 0, res.output
    doc = json.loads((tmp_path / "pde" / "jobs" / "verify.json").read_text())
    assert doc["missing"] == ["NF-34"]
    assert [r["id"] for r in doc["records"]] == ["FF-7"]
    size = json.loads((tmp_path / "pde" / "jobs" / "size.json").read_text())
    assert size["theta_l_deg"] == 5.0 and size["F_D_N"] == pytest.approx(550.0)
    assert size["beta"] == pytest.approx(0.295, abs=0.01)  # Section 4
