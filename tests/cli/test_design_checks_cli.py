"""The design checks (ASCE 7-16 Chapter 17) through the CLI and the design layer: property bounds, capacity, residual, restoring
force and inerter force in ``size --json``, design files, ``verify --json`` rows, batch configs
and the report.

Sources: the definitions of docs/checks.md (eq 10 at HI friction; cases; beta interval; residual = rest
position; ASCE 7 17.2.4.4 form). The numerics themselves are proved in
tests/verification/test_design_checks.py; here each JSON value is checked against an independent
call of the core function it reports (exact equality where the same arithmetic is repeated).
The two synthetic example records keep verify fast.
"""

from __future__ import annotations

import json
import math
import textwrap
from pathlib import Path
from types import SimpleNamespace

import pytest
import yaml
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core.checks import residual_displacement
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.models import property_cases
from srbdesign.io import read_record
from srbdesign.units import G

runner = CliRunner()
REPO = Path(__file__).resolve().parents[2]
EXAMPLES = REPO / "records" / "examples"
RECORDS = [str(EXAMPLES / "pulse.yaml"), str(EXAMPLES / "sine-burst.yaml")]
SIZE = ["size", "--pga", "0.4", "--target", "0.1", "--mass", "4000", "--srbs", "4"]
BOUNDS = ["--friction-bounds", "0.85,1.2", "--inertance-bounds", "0.9,1.1"]
CASE_KEYS = {"name", "friction_factor", "inertance_factor", "peak_acceleration_g", "peak_displacement_m"}


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture(scope="module")
def bounded(tmp_path_factory):
    """``size`` with bounds and a capacity, once for the module: (design file, JSON document)."""
    out = tmp_path_factory.mktemp("size") / "design.yaml"
    r = invoke(*SIZE, *BOUNDS, "--capacity", 0.025, "--out", out, "--json")
    assert r.exit_code == 0, r.output
    return out, json.loads(r.stdout)


def test_size_json_carries_the_checks(bounded):
    """Design-check keys in ``size --json``: five named cases, governing names among them, the feasible
    interval with the design at beta_max, the required capacity the governing peak, the restoring
    force at D = that peak, the governing inerter force; eq (10) holds at HI friction."""
    _, doc = bounded
    names = [c["name"] for c in doc["cases"]]
    assert names == [c.name for c in property_cases((0.85, 1.2), (0.9, 1.1))]
    assert all(set(c) >= CASE_KEYS for c in doc["cases"])
    assert set(doc["governing"].values()) <= set(names)
    lo, hi = doc["beta_interval"]
    assert lo < hi == doc["beta"] == doc["bearing"]["beta"]
    disp = [c["peak_displacement_m"] for c in doc["cases"]]
    assert doc["required_capacity_m"] == max(disp) <= 0.025
    assert max(c["peak_acceleration_g"] for c in doc["cases"]) <= 0.1
    rf = doc["restoring_force"]
    assert set(rf) >= {"D_m", "F_D_over_W", "F_half_over_W", "delta_over_W", "required", "met"}
    assert rf["D_m"] == max(disp) and rf["required"] == 0.025
    assert doc["peak_inerter_force_N"] == max(c["peak_inerter_force_N"] for c in doc["cases"])
    e = doc["eq10"]
    # eq (10) at upper-bound friction, slope rounded down to 0.5 deg: within the target, one step more is not
    assert e["slope_share_g"] + 1.2 * e["friction_share_g"] <= 0.1
    assert e["slope_share_g"] + math.radians(0.5) / 2 + 1.2 * e["friction_share_g"] > 0.1
    statuses = {r["check"]: r["status"] for r in doc["design_checks"]}
    assert statuses["displacement / capacity"] == "pass"
    assert all(statuses[f"acceleration ({n})"] == "pass" for n in names)
    rf_row = next(r for r in doc["design_checks"] if r["check"].startswith("restoring force"))
    assert rf_row["status"] == "not met" and "constant-force system" in rf_row["note"]
    assert "residual displacement" in rf_row["note"]


def test_design_file_keeps_bounds_and_capacity(bounded):
    design, _ = bounded
    doc = yaml.safe_load(design.read_text())
    assert doc["friction_bounds"] == [0.85, 1.2] and doc["inertance_bounds"] == [0.9, 1.1]
    assert doc["capacity_m"] == 0.025


def test_size_without_bounds_keeps_the_old_values():
    """No bounds: one nominal case equal to the harmonic check, no lower beta limit, the design
    example's restoring force (ASCE 7-16 17.2.4.4 form: 0.0439 - 0.0268 = 0.017 < 0.025, not met; printed digits)."""
    r = invoke(*SIZE, "--no-out", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    h = doc["harmonic_check"]
    assert [c["name"] for c in doc["cases"]] == ["nominal"]
    assert doc["cases"][0]["peak_acceleration_g"] == h["peak_acceleration_g"] == doc["peak_acceleration_g"]
    assert doc["required_capacity_m"] == h["peak_displacement_m"] == doc["peak_displacement_m"]
    assert doc["beta_interval"] == [None, doc["beta"]] and doc["capacity_m"] is None
    assert doc["friction_bounds"] == [1.0, 1.0] and all(t["case"] == "nominal" for t in doc["beta_search"]["trace"])
    rf = doc["restoring_force"]
    assert rf["F_D_over_W"] == pytest.approx(0.0439, abs=5e-5)
    assert rf["F_half_over_W"] == pytest.approx(0.0268, abs=5e-5)
    assert rf["delta_over_W"] == pytest.approx(0.017, abs=5e-4) and rf["met"] is False
    assert "Error" not in r.stderr


@pytest.mark.parametrize("args, message", [
    (["--friction-bounds", "0.85,1.8"], "the largest friction ratio that can meet it is mu* = 0.05313"),
    (["--friction-bounds", "1.2,0.9"], "--friction-bounds = '1.2,0.9': expected two factors LO,HI with 0 < LO <= 1 <= HI"),
    (["--inertance-bounds", "0.9"], "--inertance-bounds = '0.9': expected two factors LO,HI"),
    (["--capacity", "0.01"], "the target 0.1 g needs beta <= 0.294, the capacity 0.010 m needs beta >= "),
    (["--capacity", "-1"], "--capacity"),
])
def test_size_refuses_what_cannot_be_met(args, message):
    """Exit 1 and a message naming the limits (eq (10) at upper-bound friction: 0.0561 x 1.8 = 0.101 g > 0.1 g)."""
    r = invoke(*SIZE, "--no-out", *args)
    assert r.exit_code == 1 and message in r.stderr and "Traceback" not in r.output


@pytest.fixture(scope="module")
def verified(bounded):
    design, _ = bounded
    r = invoke("verify", "--records", *RECORDS, "--design", design, "--tolerance", 5, "--json")
    assert r.exit_code in (0, 1), r.output
    return design, json.loads(r.stdout)


def test_verify_rows_carry_every_case(verified):
    """Every record runs in every case (the design file's bounds); the row's values are the
    worst over the cases; the residual is the core's rest position (exact: the same runs)."""
    design, doc = verified
    dfile = yaml.safe_load(design.read_text())
    names = [c["name"] for c in dfile["cases"]]
    assert doc["friction_bounds"] == [0.85, 1.2] and doc["capacity_m"] == 0.025
    assert [c["name"] for c in doc["cases"]] == names
    assert doc["suite_value_g"] == max(c["suite_value_g"] for c in doc["cases"])
    assert doc["governing_case"] in names
    from srbdesign.design import load_design

    bearing = load_design(design).model()
    for row, path in zip(doc["records"], RECORDS):
        assert [c["name"] for c in row["cases"]] == names
        disp = [c["peak_displacement_m"] for c in row["cases"]]
        assert row["displacement_ratio"] == max(disp) / 0.025
        assert row["peak_inerter_force_N"] == max(c["peak_inerter_force_N"] for c in row["cases"])
        rec = read_record(path)
        exc = SampledExcitation(rec.dt_s, rec.acceleration_mps2, rec.name)
        rests = [residual_displacement(c.apply(bearing), exc) for c in property_cases((0.85, 1.2), (0.9, 1.1))]
        assert row["residual_displacement_m"] == max(r.residual_displacement for r in rests)
        assert row["passed"] == (all(c["peak_acceleration_g"] <= doc["limit_g"] for c in row["cases"])
                                 and row["displacement_ratio"] <= 1.0)
    D = max(c["peak_displacement_m"] for r in doc["records"] for c in r["cases"])
    assert doc["restoring_force"]["D_m"] == D
    checks = [r["check"] for r in doc["design_checks"]]
    assert "residual displacement" in checks and "displacement / capacity" in checks


def test_verify_nominal_and_governing_values(verified):
    """Review: the row's peak_* are the nominal case's (the paper's numbers), governing_peak_* the
    largest over the cases; the summary adds their mean/max (existing keys unchanged) and the
    secant period at the suite displacement uses the governing one (exact: the same numbers)."""
    import numpy as np

    from srbdesign.core.scaling import secant_period
    from srbdesign.design import load_design

    design, doc = verified
    rows = doc["records"]
    for row in rows:
        nominal = next(c for c in row["cases"] if c["name"] == "nominal")
        assert row["peak_displacement_m"] == nominal["peak_displacement_m"]
        assert row["peak_acceleration_g"] == nominal["peak_acceleration_g"]
        assert row["governing_peak_displacement_m"] == max(c["peak_displacement_m"] for c in row["cases"])
        assert row["governing_peak_acceleration_g"] == max(c["peak_acceleration_g"] for c in row["cases"])
    assert any(r["governing_peak_displacement_m"] > r["peak_displacement_m"] for r in rows)
    s = doc["summary"]["all"]
    assert s["max_peak_displacement_m"] == max(r["peak_displacement_m"] for r in rows)
    assert s["max_governing_peak_displacement_m"] == max(r["governing_peak_displacement_m"] for r in rows)
    suite = doc["secant_periods"][-1]
    D = float(np.mean([r["governing_peak_displacement_m"] for r in rows]))
    assert suite["from"] == "suite mean governing-case peak displacement" and suite["design_displacement_m"] == D
    assert suite["T_s"] == secant_period(load_design(design).model(), D)


def test_verify_residual_limit_is_a_pass_condition(bounded):
    """--residual-limit below every record's residual: every record fails, exit 1."""
    design, _ = bounded
    r = invoke("verify", "--records", *RECORDS, "--design", design, "--tolerance", 5,
               "--residual-limit", 1e-9, "--json")
    assert r.exit_code == 1
    doc = json.loads(r.stdout)
    assert doc["residual_limit_m"] == 1e-9 and doc["passed"] is False
    assert not any(row["passed"] for row in doc["records"])
    row = next(x for x in doc["design_checks"] if x["check"] == "residual displacement")
    assert row["status"] == "fail" and row["limit"] == 1e-9
    # the verdict says which check failed (review: only "FAILS" when the acceleration passed)
    text = invoke("verify", "--records", *RECORDS, "--design", design, "--tolerance", 5, "--residual-limit", 1e-9)
    assert "FAILS (failed: displacement / capacity, residual displacement)" in " ".join(text.stdout.split())


def test_verify_options_override_the_design_bounds(bounded):
    """--friction-bounds on verify replaces the file's (listed as overridden); the table shows it."""
    design, _ = bounded
    r = invoke("verify", "--records", RECORDS[0], "--design", design, "--tolerance", 5,
               "--friction-bounds", "1,1", "--inertance-bounds", "1,1", "--capacity", 0.5)
    assert r.exit_code == 0, r.output
    assert "friction_bounds: [0.85, 1.2] -> [1.0, 1.0]" in r.stdout
    assert "design checks" in r.stdout and "displacement / capacity" in r.stdout


def test_design_file_bounds_are_checked(bounded, tmp_path):
    """A design file with bad bounds: exit 1 naming the line, the key, the value and the rule."""
    design, _ = bounded
    text = design.read_text().replace("friction_bounds:\n- 0.85\n- 1.2", "friction_bounds:\n- 1.2\n- 0.9", 1)
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    r = invoke("verify", "--records", RECORDS[0], "--design", bad)
    assert r.exit_code == 1
    assert "friction_bounds: got [1.2, 0.9], expected two factors LO,HI with 0 < LO <= 1 <= HI" in r.stderr
    assert "line " in r.stderr


def test_changed_beta_moves_the_sizing_checks(bounded):
    """The checks describe the sized beta: another beta moves them under sizing_before_changes;
    the bounds and the capacity stay (verify uses them)."""
    from srbdesign.design import load_design, with_beta

    d = with_beta(load_design(bounded[0]), 0.1, "test").to_dict()
    assert "cases" not in d and "restoring_force" not in d
    assert d["sizing_before_changes"]["cases"] and d["friction_bounds"] == [0.85, 1.2]
    assert d["capacity_m"] == 0.025


def test_batch_config_takes_the_same_keys(tmp_path):
    """Batch size/verify jobs take friction_bounds, inertance_bounds, capacity (and verify
    residual_limit) with the same checks as the options."""
    from srbdesign.errors import ConfigError
    from srbdesign.study.config import load_config

    p = tmp_path / "s.yaml"
    p.write_text(textwrap.dedent(f"""
        jobs:
          - {{name: s, kind: size, pga: 0.4, target: 0.1, friction_bounds: [0.85, 1.2], capacity: 0.03}}
          - {{name: v, kind: verify, design: s, records: ["{RECORDS[0]}"], residual_limit: 0.01,
              inertance_bounds: [0.9, 1.1]}}
    """))
    cfg = load_config(p)
    assert cfg.jobs[0].options["friction_bounds"] == (0.85, 1.2)
    p.write_text("jobs:\n  - {name: s, kind: size, pga: 0.4, target: 0.1, friction_bounds: [2, 3], capacity: 0}\n")
    with pytest.raises(ConfigError) as info:
        load_config(p)
    text = str(info.value)
    assert "jobs[0].friction_bounds: got [2, 3], expected two factors LO,HI" in text
    assert "jobs[0].capacity: got 0" in text


def test_report_has_the_design_checks_table(bounded):
    """The report's size section carries the design checks table and the constant-force note."""
    from srbdesign.report.document import size_blocks, to_markdown

    _, doc = bounded
    md = to_markdown(size_blocks(SimpleNamespace(doc=doc, name="s", files=[])))
    assert "### Design checks" in md and "NOT MET" in md and "constant-force system" in md
    assert f"{doc['required_capacity_m']:.4g} m" in md and "<= 0.025 m" in md


def test_inerter_force_is_b_times_the_exact_peak(bounded):
    """Size's nominal inerter force is b max|x_u''| of the integrator's exact peak (eq 19-22)."""
    from srbdesign.core.excitation import Harmonic
    from srbdesign.core.integrator import simulate
    from srbdesign.design import load_design

    design = load_design(bounded[0])
    h = design.harmonic_check
    r = simulate(design.model(), Harmonic(h.A_g_g * G, h.T_g_s, h.T_0_s, h.T_s, h.samples_per_cycle),
                 store_history=False)
    nominal = design.checks.cases[0]
    assert nominal.peak_inerter_force_N == design.model().inertance * r.peak_relative_acceleration


@pytest.mark.shared
def test_adjust_lowers_beta_until_every_case_passes(tmp_path, monkeypatch, shared_peer_dir):
    """--adjust with bounds: the adjusted design (written by --out, bounds kept) passes in every
    case when verified again; one beta_tol above it, a case fails (the bisection's last failure)."""
    monkeypatch.setenv("SRBDESIGN_RECORDS", str(shared_peer_dir))
    monkeypatch.chdir(tmp_path)
    assert invoke(*SIZE, "--friction-bounds", "0.85,1.2").exit_code == 0
    r = invoke("verify", "--records", "FF-24", "FF-7", "--adjust", "--out", "adjusted.yaml", "--json")
    assert r.exit_code == 0, r.output
    adj = json.loads(r.stdout)["adjust"]
    assert adj["needed"] and adj["beta"] is not None
    again = invoke("verify", "--records", "FF-24", "FF-7", "--design", "adjusted.yaml", "--json")
    doc = json.loads(again.stdout)
    assert again.exit_code == 0 and doc["beta"] == adj["beta"]
    assert [c["name"] for c in doc["cases"]] == ["nominal", "friction-lo", "friction-hi"]
    assert all(c["passed"] for c in doc["cases"])
    failed = [t for t in adj["trace"] if not t["passed"]]
    assert min(t["beta"] for t in failed) - adj["beta"] <= 1e-3
