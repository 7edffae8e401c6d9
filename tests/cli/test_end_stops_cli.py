"""End stops through the CLI, design files, batch configs and the API (docs/end-stops.md).

The numerics are proved in tests/verification/test_end_stops.py; here each option reaches the
run (the JSON equals an independent core call with the same stop), the JSON keys are the
public ones, the ``stop force`` design check reads ``--stop-rating``, a design file keeps the
stop and verify reads it back, and bad input gets a clear error. The synthetic pulse record
(0.3 g, one cycle of 1 s: 0.23 m on the Table 1 bearing without a stop) keeps it fast.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import simulate
from srbdesign.core.stops import make_stop
from srbdesign.design.analysis import bearing_from_options
from srbdesign.io import read_record

runner = CliRunner()
REPO = Path(__file__).resolve().parents[2]
PULSE = str(REPO / "records" / "examples" / "pulse.yaml")
STOP = ["--stop", "0.05", "--stop-stiffness", "2e6", "--stop-restitution", "0.6"]
STOP_KEYS = {"impacts", "peak_impact_velocity_mps", "peak_stop_force_N", "stop_energy_J"}


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_analyze_json_keys_and_values():
    r = invoke("analyze", "record", PULSE, *STOP, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert STOP_KEYS <= set(doc)
    # the same run by the API: Table 1 bearing with the stop
    rec = read_record(PULSE)
    b = bearing_from_options({}).with_stop(make_stop(0.05, 2e6, restitution=0.6))
    resp = simulate(b, SampledExcitation(rec.dt_s, rec.acceleration_mps2))
    assert doc["impacts"] == resp.impacts >= 1
    assert doc["peak_stop_force_N"] == resp.peak_stop_force
    assert doc["stop_energy_J"] == resp.stop_work
    assert doc["peak_acceleration_g"] == resp.peak_acceleration_g  # the impact spike included
    assert doc["bearing"]["stop_m"] == 0.05 and doc["bearing"]["stop_restitution"] == 0.6
    assert doc["events"]["stop_impact"] == resp.impacts


def test_analyze_without_stop_has_no_stop_keys():
    r = invoke("analyze", "record", PULSE, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert not STOP_KEYS & set(doc)
    assert "stop_impact" not in doc["events"] and "stop_m" not in doc["bearing"]


@pytest.mark.parametrize("args,message", [
    (["--stop-stiffness", "1e6"], "--stop-stiffness = 1000000.0: expected --stop D_s"),
    (["--stop", "0.05"], "--stop = 0.05: expected --stop-stiffness"),
    (["--stop", "0.05", "--stop-stiffness", "1e6", "--stop-restitution", "0.5", "--stop-damping", "0.1"],
     "only one of them"),
    (["--stop", "-0.05", "--stop-stiffness", "1e6"], "positive"),
])
def test_bad_stop_options(args, message):
    r = invoke("analyze", "record", PULSE, *args)
    assert r.exit_code == 1
    assert message in r.output
    assert "Traceback" not in r.output


def test_harmonic_with_a_stop_exact_and_sampled():
    docs = []
    for extra in ([], ["--sampled", "--samples-per-cycle", "4000"]):
        r = invoke("analyze", "harmonic", "--amplitude", "0.3", "--period", "1", *STOP, *extra, "--json")
        assert r.exit_code == 0, r.output
        docs.append(json.loads(r.stdout))
    exact, sampled = docs
    assert STOP_KEYS <= set(exact) and exact["impacts"] == sampled["impacts"] >= 1
    # the sampling error of 4000 samples a cycle, O(h^2): ~1e-7
    assert exact["peak_stop_force_N"] == pytest.approx(sampled["peak_stop_force_N"], rel=1e-5)


def test_history_carries_the_stop_force(tmp_path):
    out = tmp_path / "h.csv"
    r = invoke("analyze", "record", PULSE, *STOP, "--history", out)
    assert r.exit_code == 0, r.output
    header = out.read_text().splitlines()[1]
    assert header == "t_s,x_u_m,v_mps,a_abs_g,stop_force_N"


def test_size_writes_the_stop_and_verify_reads_it(tmp_path):
    design = tmp_path / "design.yaml"
    r = invoke("size", "--pga", "0.4", "--target", "0.1", "--mass", "4000", *STOP, "--out", design, "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    h = doc["harmonic_check"]
    assert h["ground_velocity_mps"] == pytest.approx(0.4 * 9.81 * h["T_g_s"] / (2 * 3.141592653589793), rel=1e-12)
    block = yaml.safe_load(design.read_text())["bearing"]
    assert block["stop_m"] == 0.05 and block["stop_stiffness_N_per_m"] == 2e6 and block["stop_restitution"] == 0.6
    # verify on the pulse: rows carry the stop keys; the stop force check reads --stop-rating
    r = invoke("verify", "--design", design, "--records", PULSE, "--stop-rating", "1", "--json")
    assert r.exit_code == 1, r.output  # a 1 N rating fails
    v = json.loads(r.stdout)
    row = v["records"][0]
    assert STOP_KEYS <= set(row) and row["impacts"] >= 1
    assert row["stop_force_ratio"] == row["peak_stop_force_N"] / 1.0
    check = [c for c in v["design_checks"] if c["check"] == "stop force"][0]
    assert check["status"] == "fail" and check["limit"] == 1.0
    assert any("reaches the end stops" in w and "PGV" in w for w in v["warnings"])
    r = invoke("verify", "--design", design, "--records", PULSE, "--stop-rating", "1e9", "--json")
    check = [c for c in json.loads(r.stdout)["design_checks"] if c["check"] == "stop force"][0]
    assert check["status"] == "pass"


def test_batch_config_accepts_stop_keys(tmp_path):
    cfg = tmp_path / "study.yaml"
    cfg.write_text(yaml.safe_dump({
        "name": "stops",
        "defaults": {"bearing": {"mass": 1000, "theta_l": 3, "friction": 550, "arc_radius": 0.1,
                                 "stop": 0.05, "stop_stiffness": 2.0e+6, "stop_damping": 0.1}},
        "jobs": [{"name": "pulse", "kind": "analyze", "record": PULSE}],
    }))
    from srbdesign.study.config import load_config

    config = load_config(cfg)
    job = config.jobs[0]
    assert job.options["stop"] == 0.05 and job.options["stop_damping"] == 0.1
    bad = tmp_path / "bad.yaml"
    bad.write_text(yaml.safe_dump({
        "name": "stops", "defaults": {"bearing": {"mass": 1000, "theta_l": 3, "friction": 550, "stop": -1}},
        "jobs": [{"name": "pulse", "kind": "analyze", "record": PULSE}]}))
    from srbdesign.errors import ConfigError

    with pytest.raises(ConfigError, match="stop"):
        load_config(bad)


def test_size_says_when_no_beta_keeps_off_the_stops():
    """The design beta gives the smallest displacement that meets the target: where it still
    reaches D_s, size says so with the run on the stops; where it does not, nothing is said."""
    base = ["size", "--pga", "0.4", "--target", "0.15", "--mass", "4000", "--period", "1", "--no-out", "--json"]
    r = invoke(*base, "--stop", "0.02", "--stop-stiffness", "1e7")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert doc["harmonic_check"]["peak_displacement_m"] > 0.02
    assert any("reaches the end stops" in w and "impact(s)" in w for w in doc["warnings"])
    r = invoke(*base, "--stop", "1.0", "--stop-stiffness", "1e7")
    assert not any("end stops" in w for w in json.loads(r.stdout)["warnings"])


def test_verify_mce_scale(tmp_path):
    """verify --mce-scale F: every record also run x F for the displacement, capacity and stop
    checks only; the MCE row's peaks equal an independent run of the scaled record, its
    acceleration is not held to the target, and the design fails where the MCE level fails."""
    design = tmp_path / "design.yaml"
    r = invoke("size", "--pga", "0.4", "--target", "0.1", "--mass", "4000", *STOP, "--out", design)
    assert r.exit_code == 0, r.output
    r = invoke("verify", "--design", design, "--records", PULSE, "--mce-scale", "1.5", "--capacity", "10", "--json")
    doc = json.loads(r.stdout)
    mce = doc["mce"]
    assert mce["scale"] == 1.5 and mce["passed"] is True
    row, m = doc["records"][0], mce["records"][0]
    assert m["pga_g"] == pytest.approx(1.5 * row["pga_g"], rel=1e-12)
    rec = read_record(PULSE)
    from srbdesign.design.design_file import read_design
    from srbdesign.design.results import Design

    bearing = Design.from_dict(read_design(design)).model()
    ref = simulate(bearing, SampledExcitation(rec.dt_s, rec.acceleration_mps2 * 1.5))
    assert m["peak_displacement_m"] == pytest.approx(ref.peak_displacement, rel=1e-12)
    assert m["impacts"] == ref.impacts and m["peak_stop_force_N"] == pytest.approx(ref.peak_stop_force, rel=1e-12)
    assert m["displacement_ratio"] == pytest.approx(ref.peak_displacement / 10, rel=1e-12)
    checks = {c["check"]: c for c in doc["design_checks"]}
    assert checks["displacement / capacity at MCE (x 1.5)"]["status"] == "pass"
    assert "stop force at MCE (x 1.5)" in checks
    # a capacity between the two levels: the design level passes it, the MCE level does not
    cap = 0.5 * (row["governing_peak_displacement_m"] + m["peak_displacement_m"])
    assert row["governing_peak_displacement_m"] < cap < m["peak_displacement_m"]
    r = invoke("verify", "--design", design, "--records", PULSE, "--mce-scale", "1.5", "--capacity", cap, "--json")
    doc = json.loads(r.stdout)
    assert doc["records"][0]["displacement_ratio"] <= 1.0
    assert doc["mce"]["passed"] is False and doc["passed"] is False and r.exit_code == 1
    r = invoke("verify", "--design", design, "--records", PULSE, "--mce-scale", "0")
    assert r.exit_code == 1 and "--mce-scale" in r.output


def test_figures_mark_the_stops(tmp_path, monkeypatch):
    """The loops draw |x_u| = D_s where the loop bends, the displacement history the stops."""
    from srbdesign.report import figures

    seen = []
    monkeypatch.setattr(figures, "save", lambda fig, path, force=False: seen.append(fig) or path)
    rec = read_record(PULSE)
    b = bearing_from_options({}).with_stop(make_stop(0.05, 2e6))
    resp = simulate(b, SampledExcitation(rec.dt_s, rec.acceleration_mps2))
    figures.plot_loops(tmp_path / "l.png", "loops", [("ARI", resp, "red")])
    figures.plot_histories(tmp_path / "h.png", "histories", [("ARI", resp.t, resp.a_abs, resp.x, "red")],
                           stop_D=0.05)
    loops_ax, hist_ax = seen[0].axes[0], seen[1].axes[1]
    assert {tuple(line.get_xdata()) for line in loops_ax.get_lines()} >= {(0.05, 0.05), (-0.05, -0.05)}
    assert {tuple(line.get_ydata()) for line in hist_ax.get_lines()} >= {(0.05, 0.05), (-0.05, -0.05)}


def test_record_pairs_carry_the_stops():
    """Pairs: each layer runs into its own stops along its axis; its row has the stop keys, and
    a stop force above the rating fails the pair and the suite."""
    pair = f"{PULSE}+{REPO / 'records' / 'examples' / 'sine-burst.yaml'}"
    base = ["verify", "--records", pair, "--target", "5", "--beta", "0.2", "--stop", "0.05",
            "--stop-stiffness", "2e6", "--json"]
    for rating, ok in (("1", False), ("1e9", True)):
        r = invoke(*base, "--stop-rating", rating)
        doc = json.loads(r.stdout)
        x = doc["records"][0]["layers"]["x"]
        assert STOP_KEYS <= set(x) and x["impacts"] >= 1
        assert doc["records"][0]["passed"] is ok and doc["passed"] is ok


def test_batch_run_with_stops_and_mce(tmp_path):
    """A batch verify job with stops and mce_scale: its table has the stop columns, its document
    the mce block and the stop-force checks, the same numbers as the verify command."""
    cfg = tmp_path / "study.yaml"
    cfg.write_text(yaml.safe_dump({
        "name": "stops",
        "defaults": {"bearing": {"mass": 1000, "theta_l": 3, "friction": 550, "arc_radius": 0.1, "stop": 0.05,
                                 "stop_stiffness": 2.0e+6, "stop_restitution": 0.6, "stop_rating": 1.0e+4}},
        "jobs": [{"name": "v", "kind": "verify", "records": [PULSE], "target": 0.2, "beta": 0.2, "mce_scale": 1.5}],
    }))
    out = tmp_path / "out"
    r = invoke("run", cfg, "--out", out)
    assert r.exit_code in (0, 1), r.output
    header = (out / "tables" / "v_records.csv").read_text().splitlines()[1].split(",")
    assert {"impacts", "peak_stop_force_N", "stop_force_ratio"} <= set(header)
    job = json.loads(next((out / "jobs").glob("v*.json")).read_text())
    doc = job.get("result", job)
    assert doc["mce"]["scale"] == 1.5
    direct = json.loads(invoke("verify", "--records", PULSE, "--target", "0.2", "--beta", "0.2", "--mass", "1000",
                               "--theta-l", "3", "--friction", "550", "--arc-radius", "0.1", "--stop", "0.05",
                               "--stop-stiffness", "2e6", "--stop-restitution", "0.6", "--stop-rating", "1e4",
                               "--mce-scale", "1.5", "--json").stdout)
    assert doc["records"][0]["peak_stop_force_N"] == direct["records"][0]["peak_stop_force_N"]
    assert doc["mce"]["records"][0]["peak_stop_force_N"] == direct["mce"]["records"][0]["peak_stop_force_N"]


def test_record_pairs_stop_check_and_mce_through_the_one_road():
    """Pairs on the one verification road: the pair's row has the largest stop keys over both
    layers (at least each layer's, which are at the governing orientation only), the design
    checks have the ``stop force`` row, and ``--mce-scale`` runs both components scaled by F: the
    MCE pair's stop force is that of the same pair verified with its components scaled by F
    (``--scale-pga`` of F times its larger PGA), bit for bit."""
    second = REPO / "records" / "examples" / "sine-burst.yaml"
    pair = f"{PULSE}+{second}"
    base = ["verify", "--target", "5", "--beta", "0.2", "--stop", "0.05", "--stop-stiffness", "2e6",
            "--stop-rating", "1e9", "--json"]
    doc = json.loads(invoke(*base, "--records", pair, "--mce-scale", "1.5").stdout)
    row = doc["records"][0]
    for layer in row["layers"].values():
        assert row["peak_stop_force_N"] >= layer["peak_stop_force_N"]
        assert row["impacts"] >= layer["impacts"]
    stop_rows = [c for c in doc["design_checks"] if c["check"] == "stop force"]
    assert len(stop_rows) == 1 and stop_rows[0]["value"] == row["peak_stop_force_N"]
    mce = doc["mce"]["records"][0]
    pga = max(read_record(PULSE).pga_g, read_record(second).pga_g)
    assert mce["pga_g"] == pytest.approx(1.5 * pga, rel=1e-12)
    scaled = json.loads(invoke(*base, "--records", pair, "--scale-pga", repr(1.5 * pga)).stdout)
    assert mce["peak_stop_force_N"] == scaled["records"][0]["peak_stop_force_N"]
    assert mce["peak_displacement_m"] == scaled["records"][0]["governing_peak_displacement_m"]
