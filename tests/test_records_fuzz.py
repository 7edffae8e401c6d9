"""Property-based: mangled headers, lines and bytes never give a traceback.

Every outcome is either a Record with sane contents or an srbdesign error naming the file.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from records_fixtures import at2_text
from srbdesign.cli import app
from srbdesign.errors import SrbdesignError
from srbdesign.io import read_at2, read_record, read_yaml_record

TEMPLATE = at2_text([0.01, -0.02, 0.03, -0.04, 0.05, -0.06, 0.07])
TEMPLATE_LINES = TEMPLATE.splitlines()
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _check(path: Path, reader=read_record):
    try:
        rec = reader(path)
    except SrbdesignError as exc:
        assert str(path) in str(exc)
        return None
    assert rec.npts >= 1 and rec.dt_s > 0 and np.all(np.isfinite(rec.acceleration_g))
    return rec


@pytest.fixture(scope="module")
def fdir(tmp_path_factory) -> Path:
    """One folder for every example of this module (hypothesis reruns a test many times)."""
    return tmp_path_factory.mktemp("fuzz")


def _write(fdir: Path, name: str, data: bytes) -> Path:
    path = fdir / name
    path.write_bytes(data)
    return path


header_text = st.text(
    alphabet=st.characters(codec="utf-8", exclude_categories=["Cs"]), max_size=80
)


@FUZZ
@given(line=st.integers(0, len(TEMPLATE_LINES) - 1), text=header_text)
def test_any_header_line_replaced(fdir, line, text):
    lines = list(TEMPLATE_LINES)
    lines[line] = text
    _check(_write(fdir, "h.AT2", ("\n".join(lines) + "\n").encode("utf-8")))


@FUZZ
@given(
    sep1=st.sampled_from(["", " ", "   "]),
    comma=st.sampled_from(["", ",", " ,", ";"]),
    npts=st.sampled_from(["7", "0007", "-7", "0", "7.0", "", "99999999999999999999", "x"]),
    dt=st.sampled_from([".0100", "0.01", "1.0D-02", "1E-2", "0", "-.01", "", "nan", "1e999", ".01.0"]),
    tail=st.sampled_from(["SEC", "SEC,", "sec", "", "SEC,   0 POLE @    30.00000 HZ", "S", "SECONDS"]),
)
def test_line4_variants(fdir, sep1, comma, npts, dt, tail):
    lines = list(TEMPLATE_LINES)
    lines[3] = f"NPTS={sep1}{npts}{comma}{sep1}DT={sep1}{dt} {tail}"
    rec = _check(_write(fdir, "l4.AT2", ("\n".join(lines) + "\n").encode()), read_at2)
    valid = (npts in ("7", "0007") and comma in ("", ",", " ,")
             and dt in (".0100", "0.01", "1.0D-02", "1E-2"))
    assert (rec is not None) == valid, lines[3]
    if rec is not None:
        assert rec.npts == 7 and rec.dt_s == 0.01


@FUZZ
@given(data=st.data())
def test_mangled_bytes(fdir, data):
    raw = bytearray(TEMPLATE.encode())
    for _ in range(data.draw(st.integers(1, 6))):
        op = data.draw(st.sampled_from(["replace", "insert", "delete", "truncate"]))
        pos = data.draw(st.integers(0, max(len(raw) - 1, 0)))
        if op == "replace" and raw:
            raw[pos] = data.draw(st.integers(0, 255))
        elif op == "insert":
            raw[pos:pos] = data.draw(st.binary(min_size=1, max_size=4))
        elif op == "delete" and raw:
            del raw[pos]
        elif op == "truncate":
            del raw[pos:]
    rec = _check(_write(fdir, "b.AT2", bytes(raw)))
    if rec is not None:
        assert rec.npts <= 7 + 2 * 6  # only values that are in the file


@FUZZ
@given(data=st.binary(max_size=200))
def test_random_bytes_as_yaml_and_unknown_suffix(fdir, data):
    _check(_write(fdir, "r.yaml", data), read_yaml_record)
    _check(_write(fdir, "r.dat", data))


yaml_scalars = st.one_of(
    st.none(), st.booleans(), st.integers(-5, 5), st.floats(allow_nan=True),
    st.sampled_from(["1.0e3", "g", "gal", "2001-13-45", "!!binary AA==", "[", "{a: 1}", ".inf", "~"]),
)


@FUZZ
@given(
    dt=yaml_scalars, units=yaml_scalars,
    accel=st.one_of(yaml_scalars, st.lists(yaml_scalars, max_size=5)),
    extra=st.dictionaries(st.sampled_from(["metadata", "name", "npts", "dt"]), yaml_scalars, max_size=2),
)
def test_yaml_documents_with_odd_values(fdir, dt, units, accel, extra):
    def show(v):
        return "[" + ", ".join(map(show, v)) + "]" if isinstance(v, list) else (
            "null" if v is None else str(v))
    text = f"dt: {show(dt)}\nunits: {show(units)}\nacceleration: {show(accel)}\n"
    text += "".join(f"{k}: {show(v)}\n" for k, v in extra.items())
    _check(_write(fdir, "y.yaml", text.encode()), read_yaml_record)


@settings(max_examples=25, deadline=None)
@given(line=st.integers(0, 5), text=header_text)
def test_cli_never_shows_a_traceback(fdir, line, text):
    lines = list(TEMPLATE_LINES)
    lines[line] = text
    path = _write(fdir, "cli.AT2", ("\n".join(lines) + "\n").encode("utf-8"))
    result = CliRunner().invoke(app, ["records", "show", str(path), "--json"])
    assert result.exit_code in (0, 1), result.output
    assert "Traceback" not in result.output
    assert result.exception is None or isinstance(result.exception, SystemExit)
