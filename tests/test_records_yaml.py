"""YAML records: the schema, the shipped examples, unit conversion, errors, AT2 equivalence."""

from __future__ import annotations

import math

import numpy as np
import pytest

from records_fixtures import BAD, EXAMPLES, GOOD
from srbdesign.errors import RecordFormatError
from srbdesign.io import Record, read_at2, read_record, read_yaml_record, write_yaml_record
from srbdesign.units import G


def test_pulse_example_is_the_documented_pulse():
    rec = read_yaml_record(EXAMPLES / "pulse.yaml")
    assert rec.name == "pulse"
    assert rec.npts == 101 and rec.dt_s == 0.01 and rec.duration == pytest.approx(1.0)
    assert rec.pga_g == pytest.approx(0.3, abs=1e-6)
    t = rec.time
    np.testing.assert_allclose(rec.acceleration_g, 0.3 * np.sin(2 * np.pi * t), atol=6e-7)  # 6 decimals
    # exact PGV of a one-cycle sine: A T / pi (at t = T/2); trapezoid error O(dt^2)
    assert rec.pgv_mps == pytest.approx(0.3 * G * 1.0 / math.pi, rel=2e-3)
    assert rec.metadata["source"].startswith("srbdesign synthetic")


def test_sine_burst_example():
    rec = read_yaml_record(EXAMPLES / "sine-burst.yaml")
    assert rec.npts == 301 and rec.dt_s == 0.01
    assert 0.19 < rec.pga_g <= 0.2


def test_yaml_and_at2_of_the_same_series_give_the_same_record():
    a = read_at2(GOOD / "same_series.AT2")
    y = read_yaml_record(GOOD / "same_series.yaml")
    assert (a.npts, a.dt_s) == (y.npts, y.dt_s)
    np.testing.assert_array_equal(a.acceleration_g, y.acceleration_g)
    assert a.pga_g == y.pga_g and a.pgv_mps == y.pgv_mps
    assert y.metadata["station"] == a.metadata["station"] == "Test Station"


def test_yaml_in_cm_s2_converts_with_g_981():
    a = read_at2(GOOD / "same_series.AT2")
    y = read_yaml_record(GOOD / "same_series_cms2.yaml")
    np.testing.assert_allclose(y.acceleration_g, a.acceleration_g, rtol=1e-12)


@pytest.mark.parametrize(
    "units, factor", [("g", 1.0), ("m/s2", G), ("cm/s2", 100 * G), ("gal", 100 * G), ("m/s^2", G)]
)
def test_units(tmp_path, units, factor):
    path = tmp_path / "u.yaml"
    path.write_text(f"dt: 0.02\nunits: {units}\nacceleration: [0.0, {0.25 * factor!r}, 0.0]\n")
    rec = read_yaml_record(path)
    assert rec.pga_g == pytest.approx(0.25, rel=1e-12)
    assert rec.name == "u"  # name defaults to the file stem


def test_write_then_read_round_trip(tmp_path):
    rec = Record(name="rt", dt_s=0.005, acceleration_g=np.sin(np.linspace(0, 3, 50)) * 0.4,
                 metadata={"station": "S"})
    for units in ("g", "cm/s2"):
        path = tmp_path / f"rt-{units.replace('/', '')}.yaml"
        write_yaml_record(rec, path, units=units)
        back = read_record(path)
        np.testing.assert_allclose(back.acceleration_g, rec.acceleration_g, rtol=1e-12, atol=1e-15)
        assert back.dt_s == rec.dt_s and back.metadata["station"] == "S"


BAD_YAML = {
    "yaml_bad_units.yaml": (3, "units: 'ft/s2', expected one of g, m/s2, cm/s2, gal"),
    "yaml_missing_dt.yaml": (None, "dt: missing, expected the time step in s"),
    "yaml_dt_text.yaml": (2, "dt: '1e-2' is not a number, expected a time step in s (PyYAML reads"),
    "yaml_negative_dt.yaml": (2, "dt: -0.01, expected a positive time step in s"),
    "yaml_value_text.yaml": (6, "acceleration[1]: '1.0e3' is not a number (PyYAML reads numbers like 1.0e3"),
    "yaml_value_nan.yaml": (4, "acceleration[1]: nan is not finite"),
    "yaml_duplicate_key.yaml": (4, "invalid YAML: duplicate key 'dt' (first at line 2)"),
    "yaml_empty_accel.yaml": (4, "acceleration: expected a list of at least 2 numbers, found []"),
    "yaml_not_mapping.yaml": (1, "expected a mapping with keys name, dt, units, acceleration, metadata, found list"),
    "yaml_syntax.yaml": (3, "invalid YAML: expected ',' or ']'"),
    "yaml_unknown_key.yaml": (None, "2 problems:\n  - line 3: unknown key 'unit'"),
}


@pytest.mark.parametrize("name", sorted(BAD_YAML))
def test_bad_yaml_gives_its_specific_message(name):
    line, fragment = BAD_YAML[name]
    path = BAD / name
    with pytest.raises(RecordFormatError) as info:
        read_record(path)
    message = str(info.value)
    assert fragment in message
    assert message.startswith(f"{path}:{line}: " if line else f"{path}: "), message


def test_every_bad_yaml_is_listed():
    assert {p.name for p in BAD.glob("yaml_*")} == set(BAD_YAML)


def test_bad_timestamp_is_a_format_error(tmp_path):
    path = tmp_path / "ts.yaml"
    path.write_text("dt: 2001-13-45\nunits: g\nacceleration: [0.1]\n")
    with pytest.raises(RecordFormatError, match="invalid YAML value"):
        read_yaml_record(path)
