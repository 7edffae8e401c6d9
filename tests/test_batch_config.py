"""``srbdesign run`` config validation: every kind of problem, all listed at once, with key paths,
the value and what was expected (docs/batch.md)."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.errors import ConfigError
from srbdesign.study.runner import load_config

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "records" / "examples"


def write(tmp_path: Path, text: str, name: str = "study.yaml") -> Path:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text), encoding="utf-8")
    return p


def problems(path: Path, **kw) -> list[str]:
    """The problems, without their ``line N: `` prefix (checked in test_problems_have_lines)."""
    import re

    with pytest.raises(ConfigError) as info:
        load_config(path, **kw)
    return [re.sub(r"^line \d+: ", "", p) for p in info.value.problems]


def test_problems_have_lines_in_file_order(tmp_path):
    """STYLE: errors name the file, the line, the key path, the value and what was expected."""
    p = write(tmp_path, """
        jobs:
          - kind: analyze
            amplitude: 0.3
            period: -1
          - kind: analyze
            amplitude: 0.3
            period: 1
            bearing:
              theta_l: 20
    """)
    with pytest.raises(ConfigError) as info:
        load_config(p)
    got = info.value.problems
    assert got[0].startswith("line 5: jobs[0].period: got -1")
    assert got[1].startswith("line 10: jobs[1].bearing.theta_l: got 20")
    assert str(p) in str(info.value)


def test_valid_config_normalises_jobs(tmp_path):
    p = write(tmp_path, """
        name: ok-study
        defaults:
          bearing: {theta_l: 3, friction: 550}
          period: 1.0
        jobs:
          - {name: one, kind: sweep, parameter: R_m, values: {start: 0, stop: 0.1, step: 0.05}, amplitude: 0.3}
          - {name: two, kind: analyze, amplitude: 0.3, bearing: {beta: 0.1}}
    """)
    cfg = load_config(p)
    assert cfg.name == "ok-study"
    assert [j.name for j in cfg.jobs] == ["one", "two"]
    assert cfg.jobs[0].sweep["parameter"] == "roller_mass_ratio"
    assert cfg.jobs[0].sweep["values"] == [0.0, 0.05, 0.1]
    assert cfg.jobs[1].options == {"theta_l": 3.0, "friction": 550.0, "period": 1.0, "amplitude": 0.3, "beta": 0.1}


def test_unknown_keys_with_hints(tmp_path):
    p = write(tmp_path, """
        jobz: []
        jobs:
          - {kind: analyze, amplitude: 0.3, period: 1, theta-l: 3}
          - {kind: analyze, amplitude: 0.3, period: 1, bearing: {thetal: 3}}
    """)
    got = problems(p)
    assert got[0].startswith("jobz: unknown key (did you mean 'jobs'?); expected one of: defaults, description")
    assert got[1].startswith("jobs[0].theta-l: unknown key (option names use underscores: did you mean 'theta_l'?)")
    assert got[2].startswith("jobs[1].bearing.thetal: unknown key (did you mean 'theta_l'?); expected one of: arc_radius, arc_range, beta,")


def test_wrong_types_and_ranges_all_listed(tmp_path):
    p = write(tmp_path, """
        jobs:
          - name: a
            kind: analyze
            amplitude: 0.3
            period: 1.0e3
            bearing: {theta_l: 20, mu_star: 1}
          - name: b
            kind: size
            pga: -0.4
            srbs: 2.5
            friction_ratio: yes
          - name: c
            kind: sweep
            parameter: beta
            values: [0, -0.1]
            amplitude: 0.3
            period: 1
    """)
    got = problems(p)  # one problem per bad value: no follow-up "missing" for a value given but wrong
    assert got == [
        "jobs[0].period: got '1.0e3', expected a number, not text (YAML reads 1.0e3 as text: write 1.0e+3) "
        "(a period between 0.001 and 1000 s: the harmonic check stands for ground shaking, and no "
        "earthquake shakes this fast or slow)",
        "jobs[0].bearing.theta_l: got 20, expected an angle in [0, 15] deg",
        got[2],  # mu_star is not an option name (the symbol of friction_ratio)
        "jobs[1].pga: got -0.4, expected a positive acceleration [g] of at most 20 g, beyond any recorded ground motion",
        "jobs[1].srbs: got 2.5, expected a whole number of friction bearings, at least 1",
        "jobs[1].friction_ratio: got True, expected zero or a positive friction ratio mu* [-]",
        "jobs[2].values[1]: got -0.1, expected zero or a positive inertance ratio beta [-]",
    ]
    assert got[2].startswith("jobs[0].bearing.mu_star: unknown key")


def test_missing_and_wrong_kind_and_duplicate_names(tmp_path):
    p = write(tmp_path, """
        jobs:
          - {name: x, kind: sweep, values: [1]}
          - {name: x, kind: simulate}
          - {name: y}
          - {name: z, kind: analyze}
          - {name: v, kind: verify, records: [FF-7]}
    """)
    got = problems(p, records_dir=EXAMPLES)
    assert got[0].startswith("jobs[0].parameter: missing, expected a parameter to sweep: ")
    assert got[1] == "jobs[1].kind: got 'simulate', expected one of size, verify, analyze, sweep"
    assert got[2] == "jobs[2].kind: missing, expected one of size, verify, analyze, sweep"
    assert got[3] == "jobs[3].amplitude: missing, expected a positive acceleration [g] of at most 20 g, beyond any recorded ground motion (or give record)"
    assert got[4] == "jobs[3].period: missing, expected a period between 0.001 and 1000 s: the harmonic check stands for ground shaking, and no earthquake shakes this fast or slow (or give record)"
    assert got[5].startswith("jobs[4].records: FF-7 (Landers 1992")  # missing record, resolver's message
    assert "no record file in" in got[5]
    assert got[6].startswith("jobs[4]: no design to verify")


def test_duplicate_job_names(tmp_path):
    p = write(tmp_path, """
        defaults: {amplitude: 0.3, period: 1}
        jobs:
          - {name: same, kind: analyze}
          - {name: same, kind: analyze}
    """)
    assert problems(p) == ["jobs[1].name: got 'same', expected a name not used before (jobs[0] has it)"]


def test_duplicate_yaml_keys_are_errors(tmp_path):
    p = write(tmp_path, """
        jobs:
          - kind: analyze
            amplitude: 0.3
            amplitude: 0.4
    """)
    with pytest.raises(ConfigError, match=r"study.yaml:5: invalid YAML: duplicate key 'amplitude' \(first at line 4\)"):
        load_config(p)


def test_missing_records_listed_and_skip_reports_them(tmp_path, shared_peer_dir):
    text = f"""
        defaults: {{records_dir: {shared_peer_dir}}}
        jobs:
          - {{name: v, kind: verify, beta: 0.1, records: [FF-7, NF-34, FF-11]}}
    """
    got = problems(write(tmp_path, text))
    assert len(got) == 2
    assert got[0].startswith("jobs[0].records: NF-34 (")
    assert got[1].startswith("jobs[0].records: FF-11 (")
    cfg = load_config(write(tmp_path, text.replace("FF-11]", "FF-11], on_missing: skip"), "skip.yaml"))
    job = cfg.jobs[0]
    assert [r.name for r in job.records] == ["FF-7"]
    assert job.missing == ["NF-34", "FF-11"]


def test_records_dir_relative_to_config(tmp_path):
    sub = tmp_path / "cfgs"
    sub.mkdir()
    p = write(sub, """
        jobs:
          - {name: a, kind: analyze, record: pulse.yaml, records_dir: ../recs}
    """)
    got = problems(p)
    assert str(tmp_path / "cfgs" / ".." / "recs") in got[0]
    cfg = load_config(p, records_dir=EXAMPLES)  # --records-dir wins
    assert cfg.jobs[0].records[0].name == "pulse"


def test_sweep_structure_checks(tmp_path):
    p = write(tmp_path, """
        defaults: {amplitude: 0.3, period: 1}
        jobs:
          - {name: a, kind: sweep, parameter: Rm, values: [0.1]}
          - {name: b, kind: sweep, parameter: beta, values: {start: 0, stop: 1}}
          - {name: c, kind: sweep, parameter: beta, values: [0.1], compare: err}
          - {name: d, kind: sweep, parameter: beta, values: [0.1], series: [{label: s, bogus: 1}]}
          - {name: e, kind: sweep, parameter: theta_l, values: [0, 1], theta_u: 0}
    """)
    got = problems(p)
    assert got[0].startswith("jobs[0].parameter: got 'Rm', expected a parameter to sweep: ")
    assert got[0].endswith("(did you mean 'R_m'?)")
    assert got[1] == "jobs[1].values: got {'start': 0, 'stop': 1}, expected a list of numbers or {start, stop, step}"
    assert got[2] == "jobs[2].compare: needs a baseline (the model the indices compare against)"
    assert got[3].startswith("jobs[3].series[0].bogus: unknown key")
    assert got[4] == ("jobs[4]: theta_u, theta_l = (0.0, 0.0): expected at least one sloping angle above 0 deg "
                      "(eq 10 needs a slope)")


def test_verify_design_reference(tmp_path):
    p = write(tmp_path, """
        jobs:
          - {name: s, kind: analyze, amplitude: 0.3, period: 1}
          - {name: v, kind: verify, design: s, records: [pulse.yaml]}
    """)
    got = problems(p, records_dir=EXAMPLES)
    assert got[0].startswith("jobs[1].design: got 's', expected the name of a size job of this config or a design file")


def test_cli_lists_all_problems_and_exits_1(tmp_path):
    p = write(tmp_path, """
        jobs:
          - {kind: size, pga: 0, theta-u: 1}
    """)
    res = CliRunner().invoke(app, ["run", str(p), "--out", str(tmp_path / "out")])
    assert res.exit_code == 1
    assert f"Error: {p}: 2 problems:" in res.output
    assert "  - line 3: jobs[0].pga: got 0, expected a positive acceleration [g] of at most 20 g, beyond any recorded ground motion" in res.output
    assert "  - line 3: jobs[0].theta-u: unknown key (option names use underscores: did you mean 'theta_u'?)" in res.output
    assert not (tmp_path / "out").exists()  # nothing ran


def test_check_only(tmp_path):
    p = write(tmp_path, "defaults: {amplitude: 0.3, period: 1}\njobs: [{kind: analyze}]\n")
    res = CliRunner().invoke(app, ["run", str(p), "--check"])
    assert res.exit_code == 0
    assert "1 config(s) valid: study (1 jobs)" in res.output


def test_paper_configs_are_valid(shared_peer_dir):
    for path in sorted((REPO / "configs").glob("paper-*.yaml")):
        cfg = load_config(path, records_dir=shared_peer_dir)
        assert cfg.jobs, path
    cfg = load_config(REPO / "configs" / "paper-design-example.yaml", records_dir=shared_peer_dir)
    assert cfg.jobs[1].missing == ["NF-34"]
