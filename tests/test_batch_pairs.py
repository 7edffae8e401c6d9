"""Batch configs with record pairs: ``records: [FF-7+FF-7-pair]``, ``bidirectional: true``,
``angles: {start, stop, step}``, ``y:`` (the y layer's bearing); the job's JSON equals the CLI's
``verify --json`` for the same pair; bad keys are reported with their key path."""

from __future__ import annotations

import json
import textwrap

from typer.testing import CliRunner

from records_fixtures import at2_text
from records_fixtures import synthetic_motion as _motion
from srbdesign.cli import app

CONFIG = """
name: pairs
defaults:
  records_dir: records
jobs:
  - name: size
    kind: size
    pga: 0.4
    target: 0.1
    mass: 4000
    srbs: 4
    theta_u: 0
  - name: pairs
    kind: verify
    design: size
    records: [FF-7+FF-7-pair]
    angles: {start: 0, stop: 180, step: 45}
  - name: bidirectional
    kind: verify
    design: size
    records: [FF-7]
    bidirectional: true
    y: {friction: 700}
"""


def _setup(tmp_path, text=CONFIG):
    d = tmp_path / "records"
    d.mkdir()
    (d / "FF-7_SYNTH-N.AT2").write_text(at2_text(_motion(1, 800)))
    (d / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(_motion(2, 800)))
    cfg = tmp_path / "pairs.yaml"
    cfg.write_text(textwrap.dedent(text), encoding="utf-8")
    return cfg, d


def test_pair_jobs_run_and_match_the_cli(tmp_path):
    cfg, d = _setup(tmp_path)
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code in (0, 1), res.output
    sweep = json.loads((tmp_path / "out" / "jobs" / "pairs.json").read_text())
    assert sweep["bidirectional"] and sweep["angles_deg"] == [0.0, 45.0, 90.0, 135.0]
    assert len(sweep["records"][0]["by_angle"]) == 4
    bidi = json.loads((tmp_path / "out" / "jobs" / "bidirectional.json").read_text())
    assert bidi["records"][0]["id"] == "FF-7+FF-7-pair" and bidi["bearing_y"]["F_D_N"] == 700
    cli = CliRunner().invoke(app, ["verify", "--pga", "0.4", "--target", "0.1", "--mass", "4000", "--srbs", "4",
                                   "--theta-u", "0", "--records", "FF-7+FF-7-pair", "--records-dir", str(d),
                                   "--angles", "0:180:45", "--json"])
    row = json.loads(cli.stdout)["records"][0]
    assert sweep["records"][0]["peak_resultant_acceleration_g"] == row["peak_resultant_acceleration_g"]
    assert sweep["records"][0]["by_angle"] == row["by_angle"]
    assert "ARI resultant acc" in (tmp_path / "out" / "report.md").read_text()
    figures = sorted(p.name for p in (tmp_path / "out" / "figures" / "pairs").iterdir())
    assert figures == ["orbits_FF-7+FF-7-pair.png", "peaks.png", "resultant_FF-7+FF-7-pair.png"]
    assert (tmp_path / "out" / "tables" / "pairs_records.csv").read_text().splitlines()[1].startswith(
        "id,set,angle_deg")


def test_pair_keys_are_checked_with_their_path(tmp_path):
    text = CONFIG.replace("step: 45", "step: 0").replace("friction: 700", "mass: 3").replace(
        "    records: [FF-7]\n", "    records: [FF-7]\n    angle: 10\n").replace("bidirectional: true", "bidirectional: false")
    cfg, _ = _setup(tmp_path, text)
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code == 1
    out = " ".join(res.output.split())
    assert "jobs[1].angles" in out and "START:STOP:STEP" in out
    assert "jobs[2].y" in out and "(found 'mass')" in out
    assert "jobs[2].angle" in out and "only with record pairs" in out


def test_floor_on_a_pair_job_makes_both_components_floor_motions(tmp_path):
    # review: floor: on a pair job ran floor_records on RecordPairs (AttributeError); both
    # components are now turned into floor motions (design.motions.floor_pairs)
    cfg, _ = _setup(tmp_path, CONFIG.replace("step: 45}\n", "step: 45}\n    floor: {period: 0.5}\n"))
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code in (0, 1) and res.exception is None or isinstance(res.exception, SystemExit), res.output
    doc = json.loads((tmp_path / "out" / "jobs" / "pairs.json").read_text())
    assert doc["records"][0]["id"] == "FF-7-floor+FF-7-pair-floor"


CHECKS_CONFIG = """
name: checks
defaults:
  records_dir: records
jobs:
  - name: pairs
    kind: verify
    pga: 0.4
    target: 0.1
    mass: 4000
    srbs: 4
    theta_u: 0
    records: [FF-7+FF-7-pair]
    angles: {start: 0, stop: 180, step: 45}
    friction_bounds: [0.85, 1.2]
    inertance_bounds: [0.9, 1.1]
    capacity: 0.3
    residual_limit: 0.05
    y: {friction: 700}
"""


def test_pairs_with_bounds_and_capacity_in_a_config_equal_the_cli_and_the_api(tmp_path):
    """A batch verify job on pairs with bounds, capacity and residual limit runs; its report
    shows the capacity check; its job JSON, ``verify --json`` and ``srbdesign.verify(...).to_dict()``
    of the same verification are equal (but for the job's own keys, the relative paths and the
    design source)."""
    import srbdesign

    cfg, d = _setup(tmp_path, CHECKS_CONFIG)
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code in (0, 1), res.output
    job = json.loads((tmp_path / "out" / "jobs" / "pairs.json").read_text())
    report = (tmp_path / "out" / "report.md").read_text()
    assert "displacement / capacity" in report and "residual displacement" in report
    assert len(job["cases"]) == 5 and job["capacity_m"] == 0.3
    header = (tmp_path / "out" / "tables" / "pairs_records.csv").read_text().splitlines()[1]
    assert header.endswith("residual_displacement_m,displacement_ratio,peak_inerter_force_N")
    args = ["verify", "--pga", "0.4", "--target", "0.1", "--mass", "4000", "--srbs", "4", "--theta-u", "0",
            "--records", "FF-7+FF-7-pair", "--records-dir", str(d), "--angles", "0:180:45",
            "--friction-bounds", "0.85,1.2", "--inertance-bounds", "0.9,1.1", "--capacity", "0.3",
            "--residual-limit", "0.05", "--bearing-y", "friction=700", "--json"]
    cli = json.loads(CliRunner().invoke(app, args).stdout)
    design = srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4, theta_u=0, friction_bounds=(0.85, 1.2),
                            inertance_bounds=(0.9, 1.1), capacity=0.3)
    api = json.loads(json.dumps(srbdesign.verify(
        design, ["FF-7+FF-7-pair"], records_dir=d, angles="0:180:45", residual_limit=0.05,
        bearing_y={"friction": 700.0}).to_dict()))

    def same(doc):
        out = {k: v for k, v in doc.items() if k not in ("name", "kind", "title", "options", "design",
                                                          "design_source", "warnings")}
        for row in out["records"]:
            for layer in row["layers"].values():
                layer["path"] = layer["path"] and layer["path"].rsplit("/", 1)[-1]
        return out

    assert same(job) == same(cli) == same(api)


def test_an_angle_sweep_above_the_cap_is_a_key_error(tmp_path):
    # review: angles {0, 1e6, 1e-4} passed --check (1e10 angles); the count is capped (MAX_ANGLES)
    cfg, _ = _setup(tmp_path, CONFIG.replace("stop: 180, step: 45", "stop: 360, step: 0.0001"))
    res = CliRunner().invoke(app, ["run", str(cfg), "--check"])
    out = " ".join(res.output.split())
    assert res.exit_code == 1 and "jobs[1].angles" in out and "at most 3600 angles (this gives 3.6e+06)" in out
