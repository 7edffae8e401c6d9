"""Pre-slip friction through the CLI, design files, batch configs and the API (docs/model.md,
"Pre-slip friction"). The numerics are proved in tests/verification/test_preslip.py; here the
option reaches the run (the JSON equals an independent core call with the same k_0), a design
file keeps it and verify reads it back, a sweep varies it, and bad input gets a clear error.
The synthetic pulse record (0.3 g, one cycle of 1 s) keeps it fast."""

from __future__ import annotations

import json
from pathlib import Path

import yaml
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import simulate
from srbdesign.design.analysis import bearing_from_options
from srbdesign.io import read_record

runner = CliRunner()
REPO = Path(__file__).resolve().parents[2]
PULSE = str(REPO / "records" / "examples" / "pulse.yaml")


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_analyze_runs_the_element_it_was_given():
    """The JSON of `analyze record --friction-stiffness` equals the core run with that k_0 (and
    differs from the ideal Coulomb one): the option reaches the kernel."""
    r = invoke("analyze", "record", PULSE, "--friction-stiffness", "2e5", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["bearing"]["friction_stiffness_N_per_m"] == 2e5
    rec = read_record(PULSE)
    exc = SampledExcitation(rec.dt_s, rec.acceleration_mps2)
    core = simulate(bearing_from_options({"friction_stiffness": 2e5}), exc)
    assert doc["peak_acceleration_g"] == core.peak_acceleration_g
    assert doc["energy_J"]["friction_element_end"] == core.friction_element_energy
    plain = json.loads(invoke("analyze", "record", PULSE, "--json").stdout)
    assert "friction_stiffness_N_per_m" not in plain["bearing"]
    assert "friction_element_end" not in plain["energy_J"]
    assert plain["peak_displacement_m"] != doc["peak_displacement_m"]


def test_bad_values_and_the_refused_combination():
    r = invoke("analyze", "record", PULSE, "--friction-stiffness", "-1")
    assert r.exit_code == 1 and "--friction-stiffness" in r.output and "Traceback" not in r.output
    r = invoke("analyze", "record", PULSE, "--friction-stiffness", "1e6", "--stop", "0.05", "--stop-stiffness", "1e6")
    assert r.exit_code == 1 and "--friction-stiffness" in r.output and "--stop" in r.output


def test_design_file_keeps_it_and_verify_reads_it(tmp_path):
    """size writes bearing.friction_stiffness_N_per_m; verify --design runs that bearing."""
    out = tmp_path / "d.yaml"
    r = invoke("size", "--pga", "0.3", "--target", "0.12", "--friction-stiffness", "1e6", "--out", out, "--json")
    assert r.exit_code == 0, r.output
    assert yaml.safe_load(out.read_text())["bearing"]["friction_stiffness_N_per_m"] == 1e6
    r = invoke("verify", "--design", out, "--records", PULSE, "--json")
    assert r.exit_code in (0, 1), r.output  # 1: the run finished and the check did not pass
    assert json.loads(r.stdout)["bearing"]["friction_stiffness_N_per_m"] == 1e6


def test_batch_key_and_sweep(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(yaml.safe_dump({"name": "c", "jobs": [
        {"name": "a", "kind": "analyze", "amplitude": 0.3, "period": 1.0, "duration": 8.0, "ramp_time": 3.0,
         "friction_stiffness": 1e6},
        {"name": "sw", "kind": "sweep", "parameter": "friction_stiffness", "values": [1e5, 1e7],
         "amplitude": 0.3, "period": 1.0, "duration": 8.0, "ramp_time": 3.0}]}))
    r = invoke("run", cfg, "--out", tmp_path / "out", "--jobs", "1", "--json")
    assert r.exit_code == 0, r.output
    a = json.loads((tmp_path / "out" / "jobs" / "a.json").read_text())
    assert a["bearing"]["friction_stiffness_N_per_m"] == 1e6
    sw = json.loads((tmp_path / "out" / "jobs" / "sw.json").read_text())
    assert sw["symbol"] == "k_0" and [p["value"] for p in sw["series"][0]["points"]] == [1e5, 1e7]
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\njobs:\n  - name: a\n    kind: analyze\n    amplitude: 0.3\n    period: 1.0\n"
                   "    friction_stiffness: 0\n")
    r = invoke("run", bad, "--check")
    assert r.exit_code == 1 and "line 7: jobs[0].friction_stiffness: got 0" in r.output
