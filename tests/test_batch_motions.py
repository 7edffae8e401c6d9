"""Batch configs with the ground-motion keys of ``verify`` (scaling and text records on pairs): target-spectrum
scaling (``design_spectrum``, ``target_spectrum``, ``scale_band``, ``scaling``, ``max_scale``,
``max_scale_error``) and column text records (``dt``, ``time_column``, ``column``, ``units``,
``skip_rows``) on one-component and pair jobs: every problem listed at once with its key path,
value and what was expected; a run's job JSON equals ``verify --json`` for the same inputs.
Records: synthetic AT2 and CSV files written under ``tmp_path``."""

from __future__ import annotations

import json
import re
import textwrap

import pytest
from typer.testing import CliRunner

from records_fixtures import at2_text
from records_fixtures import synthetic_motion as _motion
from srbdesign.cli import app
from srbdesign.errors import ConfigError
from srbdesign.study.runner import load_config
from srbdesign.units import G


@pytest.fixture
def records(tmp_path):
    """FF-7 and FF-7-pair (AT2), and FF-7's values in gal as a one-column CSV with a header."""
    d = tmp_path / "records"
    d.mkdir()
    (d / "FF-7_SYNTH-N.AT2").write_text(at2_text(_motion(1, 800)))
    (d / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(_motion(2, 790)))
    from srbdesign.io.lookup import read_record

    rec = read_record(d / "FF-7_SYNTH-N.AT2")
    (d / "ff7.csv").write_text("acc_gal\n" + "\n".join(repr(float(v) * 100 * G) for v in rec.acceleration_g) + "\n")
    return d


def write(tmp_path, text: str):
    p = tmp_path / "study.yaml"
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return p


def problems(path) -> list[str]:
    with pytest.raises(ConfigError) as info:
        load_config(path)
    return [re.sub(r"^line \d+: ", "", p) for p in info.value.problems]


BEARING = "    beta: 0.1\n    target: 1.0\n"


def test_motion_keys_every_problem_at_once(tmp_path, records):
    # each job has one kind of problem; all of them come back in one ConfigError
    jobs = [
        "design_spectrum: '1.0'\n    scale_band: '3:0.5'\n    scaling: mean\n    max_scale: -1\n"
        "    units: furlong\n    skip_rows: -1\n    column: 0",
        "design_spectrum: [1.0, 0.6]\n    scale_band: 1:3",
        "scaling: suite",
        "design_spectrum: 1.0,0.6\n    target_spectrum: t.csv\n    scale_band: 0.5:3",
        "design_spectrum: 1.0,0.6\n    scale_band: [0.5, 3]\n    scale_pga: 0.3",
        "target_spectrum: missing.csv\n    scale_band: 0.5:3",
        "dt: 0.01",
        "design_spectrum: 50,30\n    scale_band: 0.5:3\n    max_scale_error: true",
        "design_spectrum: [1.0, 0.6]",
    ]
    records_of = {7: "[FF-7+FF-7-pair]"}
    text = "defaults:\n  records_dir: records\njobs:\n" + "".join(
        f"  - kind: verify\n    records: {records_of.get(i, '[FF-7]')}\n{BEARING}    {j}\n" for i, j in enumerate(jobs))
    got = problems(write(tmp_path, text))
    expected = [
        "jobs[0].design_spectrum: got '1.0', expected SDS,SD1 or SDS,SD1,TL",
        "jobs[0].scale_band: got '3:0.5', expected T1:T2 or [T1, T2], two periods [s] with 0 < T1 < T2, such as 0.5:3",
        "jobs[0].scaling: got 'mean', expected one of individual, suite",
        "jobs[0].max_scale: got -1, expected a positive scale factor",
        "jobs[0].units: got 'furlong', expected one of g, m/s2, cm/s2, gal",
        "jobs[0].skip_rows: got -1, expected a number of lines >= 0",
        "jobs[0].column: got 0, expected a column number counted from 1",
        "jobs[1].scale_band: got 63, expected T1:T2 or [T1, T2], two periods [s] with 0 < T1 < T2, such as 0.5:3 (YAML reads an "
        "unquoted 1:3 as the base-60 number 63",
        "jobs[2].scaling: got 'suite', expected only with a target spectrum",
        "jobs[3].design_spectrum: one target: give target_spectrum or design_spectrum, not both",
        "jobs[4].scale_pga: got 0.3, expected no scale_pga with target-spectrum scaling",
        "jobs[5].target_spectrum:",
        "jobs[6].dt: got 0.01, expected only with column text records",
        "jobs[7].max_scale_error: --max-scale-error: scale factors above 4 (FF-7+FF-7-pair x",
        "jobs[8].design_spectrum: needs scale_band too",
    ]
    for e in expected:
        assert any(p.startswith(e) for p in got), (e, got)
    assert any("missing.csv" in p for p in got if p.startswith("jobs[5]"))
    assert len(got) == len(expected)


CONFIG = """
defaults:
  records_dir: records
  design_spectrum: 1.0,0.6
  scale_band: 0.5:3
jobs:
  - name: text
    kind: verify
    records: [ff7.csv]
    dt: 0.01
    units: gal
    skip_rows: 1
    scaling: suite
    beta: 0.1
    target: 1.0
  - name: pairs
    kind: verify
    records: [FF-7+FF-7-pair]
    beta: 0.1
    target: 1.0
"""


def test_scaled_text_and_pair_jobs_match_the_cli(tmp_path, records):
    """One small run: the jobs' scaling blocks and rows equal ``verify --json`` with the same
    options (same code path after validation: exact equality)."""
    cfg = write(tmp_path, CONFIG)
    res = CliRunner().invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out")])
    assert res.exit_code in (0, 1), res.output
    common = ["verify", "--beta", "0.1", "--target", "1.0", "--design-spectrum", "1.0,0.6",
              "--scale-band", "0.5:3", "--json"]
    for name, extra in (("text", ["--records", str(records / "ff7.csv"), "--dt", "0.01", "--units", "gal",
                                  "--skip-rows", "1", "--scaling", "suite"]),
                        ("pairs", ["--records", "FF-7+FF-7-pair", "--records-dir", str(records)])):
        job = json.loads((tmp_path / "out" / "jobs" / f"{name}.json").read_text())
        cli = json.loads(CliRunner().invoke(app, common + extra).stdout)
        assert job["scaling"] == cli["scaling"], name
        assert [r["scale_factor"] for r in job["records"]] == [cli["scaling"]["factors"][r["id"]]
                                                                for r in cli["records"]]
        assert [r["peak_acceleration_g" if name == "text" else "peak_resultant_acceleration_g"]
                for r in job["records"]] == [r["peak_acceleration_g" if name == "text" else
                                              "peak_resultant_acceleration_g"] for r in cli["records"]]
    assert json.loads((tmp_path / "out" / "jobs" / "text.json").read_text())["scaling"]["method"] == "suite"
