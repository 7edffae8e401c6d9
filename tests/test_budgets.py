"""Budgets of every computing command: each request is counted before anything is
allocated and refused with one line naming the option typed, the budget and how to raise it
(exit 1, no traceback). Memory and time of each refusal are bounded by the test's own run: the
refused requests would take GBs and hours (as measured), these tests take < 1 s each."""

from __future__ import annotations

import textwrap
import tracemalloc

import numpy as np
import pytest
from typer.testing import CliRunner

from srbdesign.budgets import check_harmonic, count_range
from srbdesign.cli import app
from srbdesign.errors import BudgetError


def _refused(args, *fragments):
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 1, r.output
    line = r.stderr.strip()
    assert line.startswith("Error: ") and "\n" not in line and "Traceback" not in r.stderr, r.stderr
    for f in fragments:
        assert f in line, line
    return line


def test_records_spectrum_n_periods():
    """--n-periods 1e8 took 23 GB: 8 arrays x 8 bytes x 1e8 = 6.4 GB is above 2048 MB."""
    _refused(["records", "spectrum", "pulse", "--n-periods", "100000000"],
             "--n-periods 100000000 needs about 6.4e+03 MB of memory", "SRBDESIGN_MAX_MEMORY_MB=")


@pytest.mark.parametrize("args, fragment", [
    (["--samples-per-cycle", "10000000"], "--samples-per-cycle 1e+07"),
    (["--duration", "1e9"], "--duration 1e+09 s = 1e+09 periods"),
])
def test_analyze_harmonic_duration_and_samples(args, fragment):
    _refused(["analyze", "harmonic", "--amplitude", "0.3", "--period", "1", *args], fragment,
             "above the budget")


def test_scan_step_counts_the_runs_before_running():
    """scan_step 1e-9 ran forever: 2e9 scan runs of 160 000 steps are counted and refused."""
    from srbdesign.design import SizeOptions, size_design

    opts = SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0, friction_ratio=0.05,
                       period=1.0, scan_step=1e-9)
    with pytest.raises(BudgetError, match=r"scan_step 1e-09 up to beta_max 2.*2e\+09 runs.*SRBDESIGN_MAX_STEPS="):
        size_design(opts)


def test_count_range_matches_the_values_it_counts():
    """count_range is the length of the list the config would make (0..1 step 0.1: 11 values,
    the 1e-9 guard keeps 1.0 in despite 10 * 0.1 round-off)."""
    assert count_range(0.0, 1.0, 0.1) == len(np.arange(0.0, 1.0 + 1e-12, 0.1)) == 11
    # 1 / 1e-9 = 999999999.99...: the last value may fall to round-off, as in the list the config makes
    assert count_range(0.0, 1.0, 1e-9) in (10 ** 9, 10 ** 9 + 1)


def test_sweep_check_of_1e9_points_is_refused_without_making_them(tmp_path):
    """run --check of a 1e9-point sweep took 5 GB and did not finish; the peak of Python
    allocations while refusing it stays below 50 MB (a list of 1e9 floats would be 8 GB+)."""
    from srbdesign.errors import ConfigError
    from srbdesign.study.config import load_config
    from srbdesign.study.job_budgets import check_config_budgets

    cfg = tmp_path / "big.yaml"
    cfg.write_text(textwrap.dedent("""
        name: big
        defaults: {bearing: {theta_u: 0, theta_l: 3, friction: 550, arc_radius: 0.1}}
        jobs:
          - {name: s, kind: sweep, parameter: beta, values: {start: 0, stop: 1, step: 1.0e-9}, amplitude: 0.3, period: 1}
          - {name: a, kind: analyze, amplitude: 0.3, period: 1, beta: 0.2, samples_per_cycle: 10000000}
          - {name: w, kind: sweep, parameter: beta, values: [0, 0.5], amplitude: 0.3, period: 1, duration: 1.0e+8}
    """))
    tracemalloc.start()
    with pytest.raises(ConfigError) as err:
        load_config(cfg)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    assert peak < 50e6
    msg = str(err.value)
    assert "jobs[0].values: {start: 0, stop: 1, step: 1e-09} needs about 1e+09 values" in msg
    assert "SRBDESIGN_MAX_POINTS=" in msg
    cfg.write_text(cfg.read_text().replace("step: 1.0e-9", "step: 0.5"))
    with pytest.raises(ConfigError) as err:
        check_config_budgets(load_config(cfg))
    msg = str(err.value)
    assert "jobs[1] (a): job a (duration 200 s = 200 periods of samples_per_cycle 1e+07)" in msg
    assert "jobs[2] (w): sweep w at beta = 0 (duration 1e+08 s" in msg
    r = CliRunner().invoke(app, ["run", str(cfg), "--check"])
    assert r.exit_code == 1 and "Traceback" not in r.stderr


def test_huge_records_count_points_times_runs(monkeypatch):
    """A verify of records is npts x (cases + 1) steps: with the budget lowered to 1e5 steps,
    one 60 000-point record (2 runs: nominal, beta = 0) is refused, naming the record set."""
    from srbdesign.design import SizeOptions, size_design, verify_records
    from srbdesign.io.record import Record

    design = size_design(SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0,
                                     friction_ratio=0.05, period=1.0))
    t = np.arange(60_000) * 0.005
    rec = Record("long", 0.005, 0.3 * np.sin(2 * np.pi * t))
    monkeypatch.setenv("SRBDESIGN_MAX_STEPS", "1e5")
    with pytest.raises(BudgetError, match=r"1 record\(s\) of 60000 points in all, 2 runs each"):
        verify_records(design, [rec])


def test_check_harmonic_names_runs_and_keys():
    with pytest.raises(BudgetError, match=r"x \(duration 1e\+06 s = 1e\+06 periods of samples_per_cycle 800, 3 runs\)"):
        check_harmonic(1e6, 1.0, 800, runs=3, why="x", names=("duration", "samples_per_cycle"))
