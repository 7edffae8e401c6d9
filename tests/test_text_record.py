"""Column text records: units, columns by number or name, broken files, a PEER export."""

from __future__ import annotations

import numpy as np
import pytest

from records_fixtures import BAD, require_peer_dir
from srbdesign.errors import ParameterError, RecordFormatError
from srbdesign.io import read_record
from srbdesign.io.text_record import read_text_record
from srbdesign.units import G


@pytest.mark.parametrize("units, factor", [("g", 1.0), ("m/s2", 1 / G), ("cm/s2", 0.01 / G), ("gal", 0.01 / G)])
@pytest.mark.parametrize("sep", [",", "\t", "   "])
def test_units_separators_and_columns(tmp_path, units, factor, sep):
    # exact decimal inputs: the only error is one multiplication (rtol 1e-15)
    p = tmp_path / "r.txt"
    p.write_text("# comment\nskipped line\n" + sep.join(["time", "ns", "ew"]) + "\n"
                 + "".join(sep.join([f"{0.01 * i:.2f}", f"{i}", f"{-2 * i}"]) + "\n" for i in range(5)))
    acc, dt, meta = read_text_record(p, column="ew", time_column=1, units=units, skip_rows=2)
    np.testing.assert_allclose(acc, -2 * np.arange(5) * factor, rtol=1e-15)
    assert dt == pytest.approx(0.01, rel=1e-12) and meta["header"] == ["time", "ns", "ew"]
    acc2, dt2, _ = read_text_record(p, column=2, dt=0.02, units=units, skip_rows=2)
    np.testing.assert_allclose(acc2, np.arange(5) * factor, rtol=1e-15)
    assert dt2 == 0.02


BAD_TEXT = {
    "text_non_numeric.csv": (dict(column="acc", time_column="time"), 4, "column 2: 'abc' is not a finite number"),
    "text_uneven.tsv": (dict(column=2, time_column=1), 5, "uneven time step: 0.006"),
    "text_short_row.txt": (dict(column=2, dt=0.01), 2, "1 fields, expected column 2 (acceleration in g)"),
    "text_header_only.csv": (dict(column=2, dt=0.01), None, "no data rows"),
    "text_time_not_increasing.csv": (dict(column=2, time_column=1), 3, "expected increasing times"),
}


@pytest.mark.parametrize("name", sorted(BAD_TEXT))
def test_bad_text_files_name_file_line_and_value(name):
    kwargs, line, fragment = BAD_TEXT[name]
    path = BAD / name
    with pytest.raises(RecordFormatError) as info:
        read_text_record(path, **kwargs)
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert str(info.value).startswith(where) and fragment in str(info.value), str(info.value)


def test_every_bad_text_file_is_listed():
    assert {p.name for p in BAD.iterdir() if p.name.startswith("text_")} == set(BAD_TEXT)


def test_bad_options(tmp_path):
    p = tmp_path / "r.csv"
    p.write_text("0,1\n0.01,2\n")
    with pytest.raises(ParameterError, match="exactly one"):
        read_text_record(p, column=2)
    with pytest.raises(ParameterError, match="units"):
        read_text_record(p, column=2, dt=0.01, units="mg")
    with pytest.raises(RecordFormatError, match="no header line"):
        read_text_record(p, column="acc", dt=0.01)
    with pytest.raises(RecordFormatError, match="file not found"):
        read_text_record(tmp_path / "nope.csv", dt=0.01)


@pytest.mark.shared
def test_csv_export_in_gal_reads_back_as_the_at2(tmp_path):
    # the same record, PGA to 1e-6 g (values written with repr: exact
    # round trip; the only error is g -> gal -> g, two roundings, ~1e-16 relative)
    peer = require_peer_dir()
    rec = read_record(next(peer.glob("FF-7_*.AT2")))
    p = tmp_path / "ff7.csv"
    p.write_text("time_s,acc_gal\n" + "".join(f"{i * rec.dt_s:.10f},{float(v) * G * 100!r}\n"
                                              for i, v in enumerate(rec.acceleration_g)))
    acc, dt, meta = read_text_record(p, column="acc_gal", time_column="time_s", units="gal")
    assert acc.size == rec.npts and dt == pytest.approx(rec.dt_s, rel=1e-9)
    assert abs(np.max(np.abs(acc)) - rec.pga_g) < 1e-6
    np.testing.assert_allclose(acc, rec.acceleration_g, rtol=1e-14, atol=1e-16)


@pytest.mark.parametrize("dt", [1e-300, 1e300, 5e-7, 1.5])
def test_time_step_out_of_range(tmp_path, dt):
    # options.TEXT_DT_RANGE_S: 1e-6 <= dt <= 1 s, for a given dt and one read off a time column
    p = tmp_path / "r.csv"
    p.write_text("0.1\n0.2\n")
    with pytest.raises(ParameterError, match="between 1e-06 and 1 s"):
        read_text_record(p, dt=dt)
    p.write_text(f"0,0.1\n{dt!r},0.2\n")
    with pytest.raises(RecordFormatError, match=r"r.csv:2: time step .* expected a time step between"):
        read_text_record(p, column=2, time_column=1)


def test_one_data_row_is_refused(tmp_path):
    # review: records convert one_row.csv --dt 0.01 wrote a 1-sample record
    p = tmp_path / "one_row.csv"
    p.write_text("acc\n0.1\n")
    with pytest.raises(RecordFormatError, match=r"one_row.csv:2: one data row: a record needs at least 2 samples"):
        read_text_record(p, dt=0.01)
