"""Extreme but legal parameters, and messages that name the option typed.

Thresholds (docs/model.md, choices where the paper is silent): eq (16) periods outside 0.05-20 s are warned, outside 1e-3-1e3 s
refused; a peak displacement below 1 um (no bearing resolves it) or above 10 m (no bearing's
stroke) is warned; a record whose PGV exceeds 10 m/s (~3x the largest recorded) is warned."""

from __future__ import annotations

import numpy as np
import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.design import SizeOptions, size_design
from srbdesign.design.analysis import harmonic_notes
from srbdesign.errors import ParameterError
from srbdesign.io.record import Record

SIZE = ["size", "--pga", "0.4", "--target", "0.15", "--mass", "1000", "--theta-u", "0",
        "--friction-ratio", "0.05"]


def _error_line(args) -> str:
    r = CliRunner().invoke(app, args)
    assert r.exit_code == 1 and "Traceback" not in r.stderr, r.output
    return r.stderr.strip()


@pytest.mark.parametrize("period", ["1e-6", "1e6"])
def test_periods_no_earthquake_has_are_refused(period, tmp_path):
    """--period 1e-6 designed from a run that moved 1e-13 m; 1e6 reported 1.1e11 m (and now
    hangs the kernel): both are refused by the option typed."""
    line = _error_line([*SIZE, "--period", period, "--out", str(tmp_path / "d.yaml")])
    assert line.startswith(f"Error: --period = {float(period)!r}: expected a period between 0.001 and 1000 s")
    line = _error_line(["analyze", "harmonic", "--amplitude", "0.3", "--period", period])
    assert "expected a period between 0.001 and 1000 s" in line


def test_short_and_long_periods_are_warned_with_the_reason():
    """T_g = 0.01 s: outside 0.05-20 s; the 7e-6 m run is still above 1 um, so only the period
    (and the arc-range note of Section 4) is warned."""
    d = size_design(SizeOptions(pga=0.4, target=0.15, mass=1000.0, theta_u=0.0, friction_ratio=0.05,
                                period=0.01))
    assert any("--period 0.01 s is outside the 0.05-20 s" in w for w in d.warnings)
    r = CliRunner().invoke(app, ["analyze", "harmonic", "--amplitude", "0.3", "--period", "100"])
    assert r.exit_code == 0
    assert "--period 100 s is outside" in r.stderr and "beyond the 10 m stroke" in r.stderr


def test_harmonic_notes_thresholds():
    """Each threshold on both sides (values from the module's constants, not the results)."""
    assert harmonic_notes(1.0, 0.05) == []
    assert harmonic_notes(0.05, 1e-6) == [] and harmonic_notes(20.0, 10.0) == []
    assert "below 1e-06 m" in harmonic_notes(1.0, 9.9e-7)[0]
    assert "beyond the 10 m stroke" in harmonic_notes(1.0, 10.1)[0]
    assert "outside the 0.05-20 s" in harmonic_notes(20.1, 0.05)[0]


def test_a_record_with_an_impossible_pgv_is_warned():
    """0.3 g sin(0.005 i) with dt 5 s instead of 5 ms: the velocity 0.3 g (1 - cos w t) / w peaks
    at 2 (0.3 g) / w = 5.9 km/s for w = 1e-3 rad/s (x1000 the 5.9 m/s at 5 ms, which is not warned);
    trapezoid integration at 0.005 rad a step is within 1e-4 of it."""
    from srbdesign.units import G

    acc = 0.3 * np.sin(np.arange(4000) * 0.005)
    wrong = Record("x", 5.0, acc)
    assert wrong.pgv_mps == pytest.approx(2 * 0.3 * G / 1e-3, rel=1e-4)
    assert len(wrong.warnings) == 1 and f"x: PGV {wrong.pgv_mps:.3g} m/s" in wrong.warnings[0]
    assert "check the time step dt = 5 s" in wrong.warnings[0]
    right = Record("x", 0.005, acc)
    assert right.pgv_mps == pytest.approx(2 * 0.3 * G, rel=1e-4) and right.warnings == ()
    assert wrong.scaled_to_pga(1e-4).warnings == ()  # scaling down: the copy judges itself


@pytest.mark.parametrize("args, expected", [
    ([*SIZE, "--period", "1", "--pga", "1e308"], "Error: --pga = 1e+308: expected a positive acceleration [g] of at most 20 g, beyond any recorded ground motion"),
    (["analyze", "record", "records/examples/pulse.yaml", "--scale-pga", "1e300"],
     "Error: --scale-pga = 1e+300: expected a positive acceleration [g] of at most 20 g"),
    (["records", "spectrum", "records/examples/pulse.yaml", "--scale-pga", "1e300"],
     "Error: --scale-pga = 1e+300: expected a positive acceleration [g] of at most 20 g"),
    (["verify", "--beta", "0.2", "--target", "0.1", "--records", "records/examples/pulse.yaml",
      "--scale-pga", "1e300"], "Error: --scale-pga = 1e+300: expected a positive acceleration [g] of at most 20 g"),
])
def test_messages_name_the_option_typed_in_its_units(args, expected, monkeypatch):
    """--pga 1e308 said "amplitude A_g = inf" in m/s^2; --scale-pga 1e300 blamed "the units of
    the file" (and records spectrum accepted it)."""
    from pathlib import Path

    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    line = _error_line(args)
    assert line.startswith(expected), line
    assert "A_g" not in line and "units of the file" not in line


def test_scale_pga_in_the_api_names_the_option():
    rec = Record("x", 0.01, np.sin(np.arange(100) * 0.1))
    with pytest.raises(ParameterError, match=r"^scale_pga = 1e\+300: expected a positive acceleration \[g\] of at most 20 g"):
        rec.scaled_to_pga(1e300)
