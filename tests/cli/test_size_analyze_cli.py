"""CLI tests for ``size`` and ``analyze``: public JSON keys, files, exit codes, error text."""

from __future__ import annotations

import json

import pytest
import yaml
from typer.testing import CliRunner

from srbdesign.cli import app

runner = CliRunner()


def invoke(*args, cwd=None):
    return runner.invoke(app, [str(a) for a in args])


def test_size_design_example_json(tmp_path, monkeypatch):
    """`srbdesign size --pga 0.4 --target 0.1` (Section 4): the public JSON keys, the
    paper's numbers, and ./design.yaml written (marked as srbdesign's)."""
    monkeypatch.chdir(tmp_path)
    r = invoke("size", "--pga", 0.4, "--target", 0.1, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    for key in ("theta_u_deg", "theta_l_deg", "mu_star", "F_D_N", "constant_acceleration_g",
                "beta", "inertance_kg", "peak_acceleration_g", "peak_displacement_m"):
        assert key in doc
    assert doc["theta_u_deg"] == 0.0 and doc["theta_l_deg"] == pytest.approx(5.0)
    assert doc["mu_star"] == pytest.approx(0.0561, abs=5e-5)
    assert doc["F_D_N"] == pytest.approx(550.0)  # per SRB on 1 t
    assert doc["beta"] == pytest.approx(0.295, abs=0.01)
    assert doc["peak_acceleration_g"] <= 0.1
    assert doc["inertance_kg"] == pytest.approx(doc["beta"] * 1000.0)
    text = (tmp_path / "design.yaml").read_text()
    assert text.splitlines()[0].startswith("# written by srbdesign")
    saved = yaml.safe_load(text)
    assert saved["beta"] == doc["beta"] and saved["bearing"]["arc_range_m"] > 0
    assert len(saved["beta_search"]["trace"]) == saved["beta_search"]["runs"] >= 5


def test_size_four_srbs_and_hardware(tmp_path):
    """`--mass 4000 --srbs 4` gives 550 N per SRB, 2200 N in all; eq (19) with gear radii gives
    m_I = 2 b / gamma_m^2, and a given flywheel mass gives gamma_m = sqrt(2 b / m_I)."""
    r = invoke("size", "--pga", 0.4, "--target", 0.1, "--mass", 4000, "--srbs", 4,
               "--gear-radii", "0.1,0.02,0.02,0.15", "--flywheel-mass", 10,
               "--out", tmp_path / "d.yaml", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["F_D_N"] == pytest.approx(550.0) and doc["F_D_total_N"] == pytest.approx(2200.0)
    hw = doc["hardware"]
    gamma = 0.1 * 0.15 / (0.02 * 0.02)
    assert hw["gamma_m"] == pytest.approx(gamma)
    assert hw["flywheel_mass_kg"] == pytest.approx(2 * doc["inertance_kg"] / gamma**2)
    assert hw["gamma_m_needed"] == pytest.approx((2 * doc["inertance_kg"] / 10) ** 0.5)


def test_size_both_fixed_defaults_target_to_constant(tmp_path):
    """Slope and friction both fixed: eq (10) is not solved; --target defaults to its constant."""
    r = invoke("size", "--pga", 0.3, "--theta-l", 3, "--friction", 550, "--period", 1,
               "--no-out", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["eq10"]["solved"] == "none"
    assert doc["target_g"] == pytest.approx(doc["constant_acceleration_g"])


def test_size_friction_solved_from_slope(tmp_path):
    """--theta-l fixed: eq (10) gives mu* = target - (theta_u + theta_l)/2 [rad, g units]."""
    r = invoke("size", "--pga", 0.4, "--target", 0.1, "--theta-l", 4, "--no-out", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    import math
    assert doc["mu_star"] == pytest.approx(0.1 - math.radians(4) / 2, rel=1e-12)


def test_size_replaces_own_file_but_not_others(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert invoke("size", "--pga", 0.4, "--target", 0.1).exit_code == 0
    r = invoke("size", "--pga", 0.4, "--target", 0.1)
    assert r.exit_code == 0 and "replaced design.yaml" in r.stderr
    mine = tmp_path / "mine.yaml"
    mine.write_text("notes: mine\n")
    r = invoke("size", "--pga", 0.4, "--target", 0.1, "--out", mine)
    assert r.exit_code == 1
    assert "exists and was not written by srbdesign" in r.stderr
    assert mine.read_text() == "notes: mine\n"
    r = invoke("size", "--pga", 0.4, "--target", 0.1, "--out", mine, "--force")
    assert r.exit_code == 0


@pytest.mark.parametrize("args, message", [
    (["--pga", 0, "--target", 0.1], "--pga = 0.0: expected a positive acceleration [g]"),
    (["--pga", 0.4, "--target", -0.1], "--target = -0.1: expected a positive acceleration [g]"),
    (["--pga", 0.4, "--target", 0.5], "expected a target below the PGA demand 0.4 g"),
    (["--pga", 0.4, "--target", 0.05], "no positive slope solves eq (10)"),
    (["--pga", 0.9, "--target", 0.3], "exceeds 15 deg"),
    (["--pga", 0.4, "--target", 0.1, "--friction", -5], "--friction = -5.0: expected zero or a positive friction force per bearing [N]"),
    (["--pga", 0.4, "--target", 0.1, "--period", 0], "--period = 0.0: expected a period between 0.001 and 1000 s"),
    (["--pga", 0.4, "--target", 0.1, "--period", -1], "--period = -1.0: expected a period between 0.001 and 1000 s"),
    (["--pga", 0.4, "--target", 0.1, "--gear-radii", "1,2"], "--gear-radii = '1,2': expected four radii"),
    (["--pga", 0.4, "--target", 0.0825, "--theta-l", 3, "--friction-ratio", 0.0561, "--beta-max", 0.01],
     "no beta in [0, 0.01] keeps the peak acceleration at or below the target"),
    # slope and friction fixed, eq (10) = 0.08228 g: the beta search decides, and no beta reaches 0.06 g
    (["--pga", 0.4, "--target", 0.06, "--theta-l", 3, "--friction-ratio", 0.0561],
     "no beta in [0, 2] keeps the peak acceleration at or below the target 0.06 g"),
])
def test_size_bad_input(args, message):
    """Each bad input: exit 1, one clear line on stderr, no traceback."""
    r = invoke("size", *args, "--no-out")
    assert r.exit_code == 1, r.output
    assert message in r.stderr
    assert "Traceback" not in r.output


def test_analyze_harmonic_json():
    r = invoke("analyze", "harmonic", "--amplitude", 0.3, "--period", 1, "--beta", 0.24,
               "--roller-mass-ratio", 0.005, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert {"peak_acceleration_g", "peak_displacement_m", "bearing"} <= set(doc)
    b = doc["bearing"]
    assert b["model"] == "ARI-SRB" and b["beta"] == 0.24 and b["theta_l_deg"] == pytest.approx(3.0)
    assert b["F_D_N"] == pytest.approx(550.0) and b["arc_range_m"] == pytest.approx(0.2 * 0.0523598775598)


def test_analyze_history_csv(tmp_path):
    out = tmp_path / "h.csv"
    r = invoke("analyze", "harmonic", "--amplitude", 0.3, "--period", 1, "--duration", 5,
               "--history", out)
    assert r.exit_code == 0, r.output
    lines = out.read_text().splitlines()
    assert lines[0].startswith("# written by srbdesign") and lines[1] == "t_s,x_u_m,v_mps,a_abs_g"
    assert len(lines) > 4000


@pytest.mark.parametrize("args, message", [
    (["--mass", 0], "--mass = 0.0: expected a positive mass [kg]"),
    (["--mass", -3], "--mass = -3.0: expected a positive mass [kg]"),
    (["--theta-l", 16], "--theta-l = 16.0: expected an angle in [0, 15] deg"),
    (["--theta-l", 0], "at least one sloping angle above 0 deg"),
    (["--friction", -1], "--friction = -1.0: expected zero or a positive friction force per bearing [N]"),
    (["--arc-radius", 0], "--arc-radius = 0.0: expected a positive arc radius [m]"),
    (["--arc-range", -0.01], "--arc-range = -0.01: expected a positive arc range [m]"),
    (["--roller-mass-ratio", -0.1], "--roller-mass-ratio = -0.1: expected zero or a positive roller mass ratio"),
    (["--beta", -0.2], "--beta = -0.2: expected zero or a positive inertance ratio"),
    (["--friction", 5, "--friction-ratio", 0.05], "only one of friction [N] and friction ratio"),
])
def test_analyze_bad_bearing(args, message):
    """Bad bearing parameters: the parameter, its value and the allowed range; exit 1."""
    r = invoke("analyze", "harmonic", "--amplitude", 0.3, "--period", 1, *args)
    assert r.exit_code == 1, r.output
    assert message in r.stderr


@pytest.mark.parametrize("args, message", [
    (["--amplitude", 0, "--period", 1], "--amplitude = 0.0: expected a positive acceleration [g]"),
    (["--amplitude", 0.3, "--period", -1], "--period = -1.0: expected a period between 0.001 and 1000 s"),
])
def test_analyze_bad_excitation(args, message):
    r = invoke("analyze", "harmonic", *args)
    assert r.exit_code == 1
    assert message in r.stderr


def test_usage_error_exit_2():
    r = invoke("analyze", "harmonic", "--amplitude", 0.3)
    assert r.exit_code == 2


def test_history_never_overwrites_a_users_file(tmp_path):
    out = tmp_path / "mine.csv"
    out.write_text("my data\n")
    r = invoke("analyze", "harmonic", "--amplitude", 0.3, "--period", 1, "--history", out)
    assert r.exit_code == 1 and "not written by srbdesign" in r.stderr
    assert out.read_text() == "my data\n"


def test_python_dash_m_and_help():
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "srbdesign", "--help"], capture_output=True, text=True)
    assert out.returncode == 0
    for cmd in ("size", "verify", "analyze", "records"):
        assert cmd in out.stdout
