"""Every road checks a value the same way: the command line, a batch config, a design file and
the Python API refuse what the option's one checker (:data:`srbdesign.options.OPTIONS`)
refuses, naming it as the caller spelled it (``--capacity``, ``jobs[0].capacity``,
``capacity``); the core types refuse what would hang or divide by zero.

One test (or one parametrised group) per class of a hostile probe of the newest surface, on
every road the class was seen on: (1) verify's --capacity, (2) a Harmonic that never ends,
(3) degenerate pairs, (4) verify's other overrides, (5) a text component whose time column
does not start at 0, (6) records convert, (7) angles through radians, (8) API arguments.
"""

from __future__ import annotations

import json
import math
import textwrap

import numpy as np
import pytest
from typer.testing import CliRunner

import srbdesign
from records_fixtures import at2_text, synthetic_motion
from srbdesign.cli import app
from srbdesign.errors import BudgetError, ParameterError
from srbdesign.units import G


def run(*args):
    return CliRunner().invoke(app, [str(a) for a in args])


def refused(res, start: str) -> str:
    """The one ``Error:`` line of a refusal (exit 1, no traceback), starting with ``start``."""
    assert res.exit_code == 1 and "Traceback" not in res.output, res.output
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(start), res.stderr
    return lines[0]


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """A design file (the paper's design example, sized once), a records folder with a short
    synthetic FF-7 and its pair, and an all-zero pair Z+Z-pair."""
    root = tmp_path_factory.mktemp("roads")
    recs = root / "records"
    recs.mkdir()
    (recs / "FF-7_SYNTH-N.AT2").write_text(at2_text(synthetic_motion(1, 800)))
    (recs / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(synthetic_motion(2, 800)))
    (recs / "Z.AT2").write_text(at2_text([0.0] * 200))
    (recs / "Z-pair.AT2").write_text(at2_text([0.0] * 200))
    design = root / "design.yaml"
    res = run("size", "--pga", 0.4, "--target", 0.1, "--out", design)
    assert res.exit_code == 0, res.output
    return root, recs, design


def check_config(root, job: str):
    """``srbdesign run --check`` on a config holding one verify job of ``job``'s extra lines."""
    cfg = root / "c.yaml"
    cfg.write_text(textwrap.dedent("""
        name: roads
        defaults: {records_dir: records}
        jobs:
          - name: v
            kind: verify
            design: design.yaml
    """) + textwrap.indent(textwrap.dedent(job), "    "))
    return run("run", cfg, "--check")


# --- 1 and 4: verify's overrides are the options, checked as everywhere ---------------------

BAD_OVERRIDES = [
    ("capacity", "-1", "a positive displacement capacity [m]"),
    ("capacity", "0", "a positive displacement capacity [m]"),   # was a ZeroDivisionError
    ("capacity", "nan", "a finite number (a positive displacement capacity [m])"),
    ("capacity", "inf", "a finite number (a positive displacement capacity [m])"),
    ("beta", "-1", "zero or a positive inertance ratio beta [-]"),
    ("pga", "-1", "a positive acceleration [g]"),
    ("pga", "nan", "a finite number (a positive acceleration [g]"),
    ("pga", "inf", "a finite number (a positive acceleration [g]"),
    ("srbs", "0", "a whole number of friction bearings, at least 1"),    # was a traceback
    ("srbs", "-2", "a whole number of friction bearings, at least 1"),   # was "F_D (friction) = -1100"
    ("tolerance", "nan", "a finite number (zero or a positive fraction"),
]


@pytest.mark.parametrize("name, value, expected", BAD_OVERRIDES, ids=[f"{n}={v}" for n, v, _ in BAD_OVERRIDES])
def test_verify_overrides_are_refused_on_the_command_line(site, name, value, expected):
    """``verify --design d.yaml --capacity -1`` passed the design (a negative displacement ratio)."""
    _, recs, design = site
    flag = "--" + name.replace("_", "-")
    res = run("verify", "--design", design, "--records", "FF-7", "--records-dir", recs, flag, value, "--json")
    line = refused(res, f"Error: {flag} = ")
    assert f": expected {expected}" in line


@pytest.mark.parametrize("name, value, expected", BAD_OVERRIDES, ids=[f"{n}={v}" for n, v, _ in BAD_OVERRIDES])
def test_verify_overrides_are_refused_in_the_api(site, name, value, expected):
    _, recs, design = site
    d = srbdesign.load_design(design)
    typed = int(value) if name == "srbs" else float(value)
    with pytest.raises(ParameterError) as info:
        srbdesign.verify(d, ["FF-7"], records_dir=recs, **{name: typed})
    assert str(info.value).startswith(f"{name} = {typed!r}: expected {expected}")


@pytest.mark.parametrize("name, value", [("capacity", "-1"), ("capacity", "0"), ("pga", ".nan"),
                                         ("srbs", "0"), ("beta", "-1")])
def test_verify_overrides_are_refused_in_a_batch_config(site, name, value):
    root, _, _ = site
    res = check_config(root, f"records: [FF-7]\n{name}: {value}\n")
    assert res.exit_code == 1 and "Traceback" not in res.output
    assert f"jobs[0].{name}: got " in res.stderr


def test_a_refusal_at_run_time_is_named_by_the_job_key(site):
    """A value only the run can judge (a target above the PGA) names jobs[0].target."""
    root, _, _ = site
    cfg = root / "t.yaml"
    cfg.write_text("name: t\njobs:\n  - {name: s, kind: size, pga: 0.4, target: 0.5}\n")
    res = run("run", cfg, "--out", root / "t-out", "--jobs", 1)
    assert "jobs[0].target = 0.5: expected a target below the PGA demand 0.4 g" in res.output


# --- 2: a Harmonic that would never end is refused by the type ------------------------------

@pytest.mark.parametrize("period", [1e6, 1e-6, math.nan, math.inf, -1.0, 0.0])
def test_harmonic_refuses_periods_no_run_can_take(period):
    """Harmonic(0.3 g, 1e6 s) hung simulate (200 cycles of sub-steps bound by the arc-range
    frequency: ~1e9 of them); the period limit lives in the type now, as in the period option."""
    with pytest.raises(ParameterError, match="period T_g"):
        srbdesign.Harmonic(0.3 * G, period)


def test_simulate_refuses_an_eq16_run_above_the_work_budget(monkeypatch):
    """A legal period but a duration of 1e9 periods: refused before the kernel starts (the
    budget of srbdesign.budgets, raised by its variable), whoever calls simulate."""
    bearing = srbdesign.make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)
    with pytest.raises(BudgetError, match="SRBDESIGN_MAX_STEPS"):
        srbdesign.simulate(bearing, srbdesign.Harmonic(0.3 * G, 1.0, T=1e9), store_history=False)
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "10")
    with pytest.raises(BudgetError):
        srbdesign.simulate(bearing, srbdesign.Harmonic(0.3 * G, 1.0, T=2.0))


def test_long_periods_are_refused_on_the_command_line_and_in_a_config(site):
    root, _, _ = site
    refused(run("analyze", "harmonic", "--amplitude", 0.3, "--period", 1e6),
            "Error: --period = 1000000.0: expected a period between 0.001 and 1000 s")
    cfg = root / "h.yaml"
    cfg.write_text("name: h\njobs:\n  - {name: a, kind: analyze, amplitude: 0.3, period: 1.0e+6}\n")
    res = run("run", cfg, "--check")
    assert res.exit_code == 1 and "jobs[0].period: got 1000000.0, expected a period between" in res.stderr


@pytest.mark.parametrize("field, value", [("m", 0.0), ("R", 0.0), ("d", math.nan), ("F_D", -1.0),
                                          ("beta", math.inf), ("theta_l", 1.0)])
def test_a_bearing_built_by_hand_refuses_what_divides_by_zero(field, value):
    kw = dict(m=1000.0, theta_u=0.0, theta_l=0.05, F_D=550.0, R=0.1, d=0.01)
    with pytest.raises(ParameterError, match=f"Bearing.{field}"):
        srbdesign.Bearing(**{**kw, field: value})


# --- 3: degenerate pairs ---------------------------------------------------------------------

def test_scaling_a_pair_at_rest_is_refused_by_name(site):
    """Both components all zero: ZeroDivisionError under --scale-pga; now the pair is named."""
    root, recs, design = site
    spec = f"{recs / 'Z.AT2'}+{recs / 'Z-pair.AT2'}"
    res = run("verify", "--design", design, "--records", spec, "--scale-pga", 0.3)
    refused(res, "Error: Z+Z-pair: PGA = 0.0: expected a pair with a component that is not all zeros")
    with pytest.raises(ParameterError, match=r"Z\+Z-pair: PGA"):
        srbdesign.resolve_pairs([spec], recs, scale_pga=0.3)
    res = check_config(root, f"records: ['{spec}']\nscale_pga: 0.3\n")
    assert res.exit_code == 1 and "jobs[0].records: Z+Z-pair: PGA = 0.0" in res.stderr


def test_a_component_at_rest_keeps_the_factor_of_its_pair(site):
    """One factor for both components: the larger PGA becomes scale_pga, the other scales along
    (a component at rest stays at rest)."""
    _, recs, _ = site
    (pair,) = srbdesign.resolve_pairs([f"FF-7+{recs / 'Z.AT2'}"], recs, scale_pga=0.3).pairs
    assert pair.first.pga_g == pytest.approx(0.3, rel=1e-12) and pair.second.pga_g == 0.0
    assert pair.second.metadata["scale_factor"] == pair.first.metadata["scale_factor"]


def test_an_angle_step_whose_count_overflows_is_refused(site):
    """0:180:1e-320: OverflowError in the angle count; now the cap's message (inf angles)."""
    root, recs, design = site
    res = run("verify", "--design", design, "--records", "FF-7+FF-7-pair", "--records-dir", recs,
              "--angles", "0:180:1e-320")
    assert "at most 3600 angles (this gives inf)" in refused(res, "Error: --angles = '0:180:1e-320'")
    res = check_config(root, "records: [FF-7+FF-7-pair]\nangles: '0:180:1e-320'\n")
    assert res.exit_code == 1 and "jobs[0].angles: got '0:180:1e-320'" in res.stderr
    from srbdesign.design.motion_runs import orientations_deg

    with pytest.raises(ParameterError, match=r"^angles = "):
        orientations_deg(None, (0.0, 180.0, 1e-320))


def test_on_missing_skip_applies_to_pairs(site):
    """A pair job with on_missing: skip ran nothing but the error; now the pair is listed."""
    root, _, _ = site
    res = check_config(root, "records: [FF-7+FF-7-pair, FF-24+FF-24-pair]\non_missing: skip\n")
    assert res.exit_code == 0, res.output
    res = check_config(root, "records: [FF-24+FF-24-pair]\non_missing: skip\n")
    assert "jobs[0].records: got ['FF-24+FF-24-pair'], expected at least one available record pair" in res.stderr


# --- 5: a text component whose time column does not start at 0 -------------------------------

def _text_twin(recs, name="t10.csv"):
    """FF-7's synthetic values as a CSV whose times start at 10 s, written to 2 decimals."""
    values = synthetic_motion(1, 800)
    path = recs.parent / name
    path.write_text("t,acc\n" + "".join(f"{10 + 0.01 * i:.2f},{v:.7E}\n" for i, v in enumerate(values)))
    return path


def test_a_time_column_has_the_step_the_file_says(site):
    """10.00, 10.01, ...: t[1] - t[0] is 0.009999999999999787 in binary; the file (and the AT2 of
    the same record) says 0.01 s, and a pair compares dt exactly."""
    root, recs, design = site
    path = _text_twin(recs)
    rec = srbdesign.read_record(path, srbdesign.design.TextOptions(time_column=1, column=2))
    assert rec.dt_s == 0.01 and rec.metadata["t0_s"] == 10.0
    at2 = srbdesign.read_record(recs / "FF-7-pair_SYNTH-E.AT2")
    assert rec.dt_s == at2.dt_s
    res = run("verify", "--design", design, "--records", f"{path}+{recs / 'FF-7-pair_SYNTH-E.AT2'}",
              "--time-column", 1, "--column", 2, "--json")
    assert res.exit_code in (0, 1) and "Error" not in res.stderr, res.output
    assert json.loads(res.stdout)["records"][0]["components"][0] == "t10"
    out = root / "t10.yaml"
    assert run("records", "convert", path, "--time-column", 1, "--column", 2, "--out", out).exit_code == 0
    assert "dt: 0.01\n" in out.read_text()
    res = check_config(root, f"records: ['{path}+{recs / 'FF-7-pair_SYNTH-E.AT2'}']\ntime_column: 1\ncolumn: 2\n")
    assert res.exit_code == 0, res.output


# --- 6: records convert writes nothing its consumers refuse ---------------------------------

def test_convert_refuses_a_record_beyond_20_g(site):
    root, _, _ = site
    path = root / "big.csv"
    path.write_text("t,acc\n" + "".join(f"{0.01 * i:.2f},{30 * math.sin(i / 10):.6f}\n" for i in range(300)))
    out = root / "big.yaml"
    line = refused(run("records", "convert", path, "--time-column", 1, "--column", 2, "--out", out),
                   f"Error: {path}: sample ")
    assert "g: expected accelerations of at most 20 g" in line and not out.exists()
    with pytest.raises(srbdesign.SrbdesignError, match="at most 20 g"):
        srbdesign.read_record(path, srbdesign.design.TextOptions(time_column=1, column=2))


def test_convert_refuses_times_read_as_accelerations(site):
    root, recs, _ = site
    path = _text_twin(recs, "same.csv")
    out = root / "same.yaml"
    refused(run("records", "convert", path, "--time-column", 1, "--column", 1, "--out", out),
            f"Error: {path}: the time column 1 is also the acceleration column (column 1)")
    assert not out.exists()


# --- 7: angles come back as given ------------------------------------------------------------

def test_by_angle_keeps_the_degrees_given(site):
    """by_angle[].angle_deg was 29.999999999999996 (degrees(radians(30))) where the row said 30."""
    _, recs, design = site
    res = run("verify", "--design", design, "--records", "FF-7+FF-7-pair", "--records-dir", recs,
              "--angles", "0:90:30", "--json")
    doc = json.loads(res.stdout)
    assert doc["angles_deg"] == [0.0, 30.0, 60.0]
    assert [a["angle_deg"] for a in doc["records"][0]["by_angle"]] == [0.0, 30.0, 60.0]
    pairs = srbdesign.resolve_pairs(["FF-7+FF-7-pair"], recs).pairs
    result = srbdesign.design.verify_records(srbdesign.load_design(design), pairs, angles_deg=(30.0, 60.0),
                                             list_angles=True)
    assert [a.angle_deg for a in result.records[0].by_angle] == [30.0, 60.0]


# --- 8: API arguments are checked before the numerics -----------------------------------------

@pytest.mark.parametrize("call, start", [
    (lambda d, r: srbdesign.size(0.4, 0.1, gear_radii=(1, 2)), "gear_radii = (1, 2): expected four radii"),
    (lambda d, r: srbdesign.size("0.4", 0.1), "pga = '0.4': expected a number, not text"),
    (lambda d, r: srbdesign.size(0.4, 0.1, capcity=1), "capcity = 1: expected an option of size (did you mean capacity?)"),
    (lambda d, r: srbdesign.verify(d, ["FF-7"], records_dir=r, modes=[(0.5, 2.0, 1.0)]),
     "modes (mode 1) damping = 2.0: expected a damping ratio in [0, 1)"),
    (lambda d, r: srbdesign.verify(d, ["FF-7"], records_dir=r, capcity=1), "capcity = 1: expected an option"),
    (lambda d, r: srbdesign.verify(d, 7, records_dir=r), "records = 7: expected a list of record IDs (FF-7)"),
    (lambda d, r: srbdesign.design.verify_records(d, srbdesign.resolve_pairs(["FF-7+FF-7-pair"], r).pairs,
                                                  angles_deg=[math.nan]), "angles_deg = nan: expected a finite number"),
    (lambda d, r: srbdesign.design.verify_records(d, srbdesign.resolve_pairs(["FF-7+FF-7-pair"], r).pairs,
                                                  angles_deg=[1e300]), "angles_deg = 1e+300: expected an angle in [-360, 360] deg"),
    (lambda d, r: srbdesign.prepare_records("FF-7"), "records = 'FF-7': expected a list of Records"),
])
def test_api_arguments_are_refused_with_the_keyword(site, call, start):
    _, recs, design = site
    with pytest.raises(ParameterError) as info:
        call(srbdesign.load_design(design), recs)
    assert str(info.value).startswith(start)


def test_a_record_id_alone_is_one_record_not_its_letters(site):
    """verify(d, "FF-7") said "F: not a record ID"."""
    _, recs, design = site
    d = srbdesign.load_design(design)
    one = srbdesign.verify(d, "FF-7", records_dir=recs)
    assert [r.id for r in one.records] == ["FF-7"]


def test_modes_may_be_tuples(site):
    """modes=[(0.5, 0.05, 1.0)] was an AttributeError: tuples are Modes, the same floor."""
    from srbdesign.design import Mode

    _, recs, design = site
    d = srbdesign.load_design(design)
    a = srbdesign.verify(d, ["FF-7"], records_dir=recs, modes=[(0.5, 0.05, 1.0)])
    b = srbdesign.verify(d, ["FF-7"], records_dir=recs, modes=[Mode(0.5, 0.05, 1.0)])
    assert a.records[0].peak_acceleration_g == b.records[0].peak_acceleration_g


def test_the_y_layer_is_named_as_the_y_layer(site):
    """--bearing-y friction=-1 named the x layer's --friction; mass is refused as not a y option."""
    _, recs, design = site
    res = run("verify", "--design", design, "--records", "FF-7+FF-7-pair", "--records-dir", recs,
              "--bearing-y", "friction=-1")
    refused(res, "Error: --bearing-y = 'friction=-1': expected the y layer's friction to be zero or a positive")


def test_an_all_zero_record_in_a_scaled_suite_is_named(site):
    from srbdesign.io.record import Record

    _, recs, _ = site
    ok = srbdesign.read_record(recs / "FF-7_SYNTH-N.AT2")
    with pytest.raises(ParameterError, match="^spectrum of zero = "):
        srbdesign.prepare_records([ok, Record("zero", ok.dt_s, np.zeros(400))],
                                  target=srbdesign.design_target(1.0, 0.6), band=(0.5, 3.0))
