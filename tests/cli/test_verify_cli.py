"""CLI tests for ``verify``: the two-step flow, modes, public JSON keys, exit codes, bad input."""

from __future__ import annotations

import json

import pytest
import yaml
from typer.testing import CliRunner

from srbdesign.cli import app

runner = CliRunner()
PULSE = "records/examples/pulse.yaml"  # the project's own synthetic record


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture
def peer(shared_peer_dir, monkeypatch):
    monkeypatch.setenv("SRBDESIGN_RECORDS", str(shared_peer_dir))
    return shared_peer_dir


@pytest.mark.shared
def test_size_then_verify_two_steps(tmp_path, monkeypatch, peer):
    """`srbdesign size --pga 0.4 --target 0.1` then `srbdesign verify --records FF-7 ...` works as
    typed (./design.yaml). Section 4: on FF-7 the peak is comparable to the 0.1 g target."""
    monkeypatch.chdir(tmp_path)
    assert invoke("size", "--pga", 0.4, "--target", 0.1).exit_code == 0
    r = invoke("verify", "--records", "FF-7", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    for key in ("beta", "passed", "criterion", "records"):
        assert key in doc
    rec = doc["records"][0]
    for key in ("id", "pga_g", "peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g",
                "irm_peak_displacement_m", "R_a_pct", "R_d_pct", "passed"):
        assert key in rec
    assert rec["id"] == "FF-7" and doc["design_source"] == "design.yaml"
    assert doc["beta"] == pytest.approx(0.295, abs=0.01)
    assert 0.05 < rec["peak_acceleration_g"] <= 0.12  # "almost comparable to the control target"
    assert rec["R_d_pct"] > 0
    assert doc["criterion"] == "max" and doc["passed"] is True


@pytest.mark.shared
def test_missing_named_record_is_an_error(tmp_path, monkeypatch, peer):
    """NF-34 is not among the shared files: naming it is a clear error (which file, from where:
    the Hualien 2018 records come from Taiwan's CWA network TSMIP, not PEER NGA-West2)."""
    monkeypatch.chdir(tmp_path)
    r = invoke("verify", "--records", "FF-7", "NF-34", "--pga", 0.4, "--target", 0.1)
    assert r.exit_code == 1
    assert "NF-34" in r.stderr and "TSMIP" in r.stderr and "NF-34_*.AT2" in r.stderr
    assert "https://gdms.cwa.gov.tw" in r.stderr and "NGA-West2" not in r.stderr


@pytest.mark.shared
def test_overrides_and_failing_suite_exit_1(tmp_path, monkeypatch, peer):
    """Options override the design file (and are listed); a failing design exits 1; --csv."""
    monkeypatch.chdir(tmp_path)
    assert invoke("size", "--pga", 0.4, "--target", 0.1).exit_code == 0
    r = invoke("verify", "--records", "FF-4", "FF-24", "--beta", 0.6, "--json", "--design", "design.yaml",
               "--csv", tmp_path / "v.csv")
    assert r.exit_code == 1
    doc = json.loads(r.stdout)
    assert doc["passed"] is False and doc["beta"] == 0.6
    assert any(o.startswith("beta:") for o in doc["overridden"])
    lines = (tmp_path / "v.csv").read_text().splitlines()
    assert lines[0].startswith("# written by srbdesign") and lines[1].startswith("id,set,pga_g")
    assert len(lines) == 4


@pytest.mark.shared
def test_adjust_lowers_beta_until_it_passes(tmp_path, monkeypatch, peer):
    monkeypatch.chdir(tmp_path)
    assert invoke("size", "--pga", 0.4, "--target", 0.1).exit_code == 0
    r = invoke("verify", "--records", "FF-24", "FF-7", "--adjust", "--out", "adjusted.yaml", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["passed"] is False  # the design as sized
    adj = doc["adjust"]
    assert adj["needed"] and 0 < adj["beta"] < doc["beta"]
    assert adj["suite_value_g"] <= doc["limit_g"]
    assert adj["mean_displacement_increase_pct"] > 0  # what passing costs in displacement
    saved = yaml.safe_load((tmp_path / "adjusted.yaml").read_text())
    assert saved["bearing"]["beta"] == adj["beta"]


def test_verify_bearing_as_given_on_own_record(tmp_path, monkeypatch):
    """With --beta and bearing options (no design file) the bearing is verified as given."""
    monkeypatch.chdir(tmp_path)
    import shutil
    from pathlib import Path

    src = Path(__file__).resolve().parents[2] / PULSE
    shutil.copy(src, tmp_path / "pulse.yaml")
    r = invoke("verify", "--records", "pulse.yaml", "--beta", 0.24, "--theta-l", 3, "--friction", 550,
               "--target", 0.0822, "--json")
    doc = json.loads(r.stdout)
    assert r.exit_code == (0 if doc["passed"] else 1)
    assert doc["design_source"] == "bearing options" and doc["beta"] == 0.24
    assert doc["bearing"]["roller_mass_ratio"] == 0.005  # Section 3.3 default
    assert doc["records"][0]["id"] == "pulse"


@pytest.mark.parametrize("args, message", [
    (["--records", "XX-99", "--beta", 0.2], "XX-99"),
    ([], "--records: no record given"),
    (["--records", PULSE, "--beta", 0.2, "--criterion", "median"], "--criterion = 'median': expected one of auto, max, mean"),
    (["--records", PULSE, "--beta", 0.2, "--tolerance", -1], "--tolerance = -1.0"),
    (["--records", "far-field", "--beta", 0.2, "--records-dir", "/nonexistent-dir"], "far-field"),
])
def test_verify_bad_input(args, message, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    if PULSE in args:
        from pathlib import Path
        args = [str(Path(__file__).resolve().parents[2] / PULSE) if a == PULSE else a for a in args]
    r = invoke("verify", *args)
    assert r.exit_code == 1, r.output
    assert message in r.stderr
    assert "Traceback" not in r.output


def test_verify_without_any_design(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    r = invoke("verify", "--records", "FF-7")
    assert r.exit_code == 1
    assert "no design to verify" in r.stderr


@pytest.mark.parametrize("content, message", [
    ("bearing: [1, 2\n", "invalid YAML"),
    ("target_g: 2001-13-45\n", "invalid YAML value"),
    ("pga_g: 0.4\ntarget_g: 0.1\n", "bearing: missing"),
    ("bearing:\n  mass_kg: 1000\n", "bearing.theta_u_deg: missing"),
    ("bearing:\n  mass_kg: 1000\n  mass_kg: 2000\n", "duplicate key 'mass_kg'"),
    ("pga_g: .inf\ntarget_g: 0.1\nbearing: {}\n", "pga_g: got inf, expected a finite number (a positive acceleration [g] of at most 20 g, beyond any recorded ground motion)"),
    ("bearing:\n  mass_kg: -4\n", "line 2: bearing.mass_kg: got -4, expected a positive mass [kg]"),
])
def test_bad_design_file(tmp_path, monkeypatch, content, message):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "d.yaml").write_text(content)
    r = invoke("verify", "--records", "FF-7", "--design", "d.yaml")
    assert r.exit_code == 1
    assert message in r.stderr and "d.yaml" in r.stderr


def test_verify_plots(tmp_path, monkeypatch):
    """--plot DIR: per record, the Figure-22 loops (ARI and IRM overlaid) and the histories (PNG)."""
    from pathlib import Path

    monkeypatch.chdir(tmp_path)
    pulse = Path(__file__).resolve().parents[2] / PULSE
    r = invoke("verify", "--records", pulse, "--beta", 0.24, "--plot", tmp_path / "figs", "--json")
    doc = json.loads(r.stdout)
    names = sorted(Path(f).name for f in doc["figures"])
    assert names == ["pulse_histories.png", "pulse_loops.png"]
    for f in doc["figures"]:
        assert Path(f).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_unreadable_record_never_drops_out(tmp_path, monkeypatch):
    """A glob that matches a broken file fails the whole run (exit 1, the file named): the
    suite is never silently reduced to the records that happen to read."""
    import shutil
    from pathlib import Path

    monkeypatch.chdir(tmp_path)
    recs = tmp_path / "recs"
    recs.mkdir()
    shutil.copy(Path(__file__).resolve().parents[2] / PULSE, recs / "a.yaml")
    (recs / "b.yaml").write_text("dt: 0.01\nunits: g\nacceleration: [0.0, oops]\n")
    r = invoke("verify", "--records", str(recs / "*.yaml"), "--beta", 0.2, "--json")
    assert r.exit_code == 1
    assert "b.yaml" in r.stderr
    assert r.stdout == ""


def test_plot_never_overwrites_a_users_figure(tmp_path, monkeypatch):
    """A PNG in the --plot folder that srbdesign did not write is refused (exit 1) unless
    --force; figures srbdesign wrote itself (marker in the PNG metadata) are replaced."""
    from pathlib import Path

    monkeypatch.chdir(tmp_path)
    pulse = Path(__file__).resolve().parents[2] / PULSE
    figs = tmp_path / "figs"
    figs.mkdir()
    mine = figs / "pulse_loops.png"
    mine.write_bytes(b"\x89PNG\r\n\x1a\nmy own figure")
    args = ["verify", "--records", pulse, "--beta", 0.24, "--plot", figs]
    r = invoke(*args)
    assert r.exit_code == 1 and "not written by srbdesign" in r.stderr
    assert mine.read_bytes().endswith(b"my own figure")
    assert invoke(*args, "--force").exit_code in (0, 1)
    assert not mine.read_bytes().endswith(b"my own figure")
    r = invoke(*args)  # now srbdesign's own: replaced without --force
    assert "not written by srbdesign" not in r.stderr
