"""PEER AT2 reader: synthetic quirk files, deliberately broken files, and the 42 shared files."""

from __future__ import annotations

import re

import numpy as np
import pytest

from records_fixtures import BAD, GOOD, PEER_DIR, V12, manifest_params, manifest_rows, require_peer_dir
from srbdesign.errors import RecordFormatError, RecordNotFoundError, SrbdesignError
from srbdesign.io import Record, read_at2, read_record
from srbdesign.units import G

# file -> (NPTS, DT [s]); every file holds V12 (or its first NPTS values)
GOOD_AT2 = {
    "nga_trailing_comma.AT2": (12, 0.01),  # blank-padded lines, trailing comma after SEC
    "old_generation.AT2": (12, 0.005),  # pre-NGA header, FILTER POINTS, DT= .00500
    "no_comma_crlf.AT2": (12, 0.01),  # 'NPTS= 12  DT=' and CRLF line ends
    "pole_notes.AT2": (12, 0.01),  # filter POLE notes after SEC
    "d_exponents.AT2": (12, 0.01),  # Fortran D exponents, 'NPTS=12, DT=0.01 SEC'
    "legacy_npts_dt.AT2": (12, 0.01),  # '12 .0100 NPTS, DT', four values a line
    "cr_only_no_final_eol.AT2": (12, 0.01),  # CR line ends, no final line end
    "same_series.AT2": (12, 0.01),
    "extra_values.AT2": (10, 0.01),  # 12 values for NPTS=10: warning, 2 dropped
}


@pytest.mark.parametrize("name", sorted(GOOD_AT2))
def test_good_files_read_exactly(name):
    npts, dt = GOOD_AT2[name]
    rec = read_at2(GOOD / name)
    assert rec.npts == npts
    assert rec.dt_s == dt
    np.testing.assert_array_equal(rec.acceleration_g, np.array(V12[:npts]))
    assert rec.name == name.removesuffix(".AT2")
    assert rec.path == str(GOOD / name)


def test_old_generation_metadata():
    rec = read_at2(GOOD / "old_generation.AT2")
    assert rec.metadata["format"] == "PEER AT2 (pre-NGA)"
    assert rec.metadata["station"] == "TST"
    assert rec.metadata["component"] == "N (CWB)"


def test_nga_header_line2_parsed():
    rec = read_at2(GOOD / "pole_notes.AT2")
    assert rec.metadata["earthquake"] == "Synthetic Quake"
    assert rec.metadata["date"] == "1/2/2000"
    assert rec.metadata["station"] == "Test Station"
    assert rec.metadata["component"] == "90"


def test_extra_values_give_a_warning_not_an_error():
    rec = read_at2(GOOD / "extra_values.AT2")
    assert rec.npts == 10
    assert len(rec.warnings) == 1
    assert "NPTS=10 but 12 values read" in rec.warnings[0]
    assert "2 extra value(s)" in rec.warnings[0]


def test_clean_file_has_no_warnings():
    assert read_at2(GOOD / "same_series.AT2").warnings == ()


# file -> a fragment of the expected message (file name and line are checked separately)
BAD_FILES = {
    "empty.AT2": ("empty file", None),
    "blank_lines.AT2": ("empty file", None),
    "binary.AT2": ("binary content (byte 0x00", 2),
    "velocity.VT2": ("holds a velocity time series; expected an acceleration record (.AT2)", None),
    "velocity_named_at2.AT2": ("this is a velocity time series", 3),
    "displacement.AT2": ("this is a displacement time series", 3),
    "units_cm.AT2": ("expected acceleration in units of G, found 'CM/S/S'", 3),
    "no_units_line.AT2": ("expected 'ACCELERATION TIME SERIES IN UNITS OF G', found 'SOMETHING ELSE'", 3),
    "not_peer.AT2": ("expected a PEER header ('PEER NGA STRONG MOTION DATABASE RECORD'), found 'MY OWN FORMAT'", 1),
    "short_header.AT2": ("only 2 line(s); expected 4 header lines", 2),
    "bad_npts_line.AT2": ("expected 'NPTS= n, DT= dt SEC', found 'NUMBER OF POINTS 5, STEP .01'", 4),
    "dt_zero.AT2": ("DT=.0000: expected a positive time step in seconds", 4),
    "dt_negative.AT2": ("DT=-.0100: expected a positive time step in seconds", 4),
    "npts_zero.AT2": ("NPTS=0: expected at least 2 points (a time history)", 4),
    "too_few_values.AT2": ("NPTS=12 but 10 values read", None),
    "non_numeric.AT2": ("non-numeric value 'abc', expected a number in g", 6),
    "nan_value.AT2": ("non-finite value 'NaN'", 5),
    "overflow_value.AT2": ("non-finite value '.1000000E+999'", 5),
    "unknown_format.txt": ("unknown record format: expected a PEER .AT2 file or a YAML record", 1),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_files_give_their_specific_message(name):
    fragment, line = BAD_FILES[name]
    path = BAD / name
    with pytest.raises(RecordFormatError) as info:
        read_record(path)
    message = str(info.value)
    assert fragment in message
    where = f"{path}:{line}: " if line is not None else f"{path}: "
    assert message.startswith(where), message
    assert info.value.line == line


def test_every_bad_file_is_listed():
    on_disk = {p.name for p in BAD.iterdir() if not p.name.startswith(("yaml_", "text_"))}
    assert on_disk == set(BAD_FILES)


def test_missing_file_is_not_found_error(tmp_path):
    with pytest.raises(RecordNotFoundError, match="file not found"):
        read_record(tmp_path / "nope.AT2")


def test_fortran_fields_running_together(tmp_path):
    path = tmp_path / "run.AT2"
    path.write_text(
        "PEER NGA STRONG MOTION DATABASE RECORD\nx, y, z, w\nACCELERATION TIME SERIES IN UNITS OF G\n"
        "NPTS=      3, DT=   .0100 SEC\n -.1000000E-01-.2000000E-01 .3000000E-01\n"
    )
    np.testing.assert_array_equal(read_at2(path).acceleration_g, [-0.01, -0.02, 0.03])


def test_a_token_with_two_points_is_not_split(tmp_path):
    path = tmp_path / "dots.AT2"
    path.write_text(
        "PEER NGA STRONG MOTION DATABASE RECORD\nx, y, z, w\nACCELERATION TIME SERIES IN UNITS OF G\n"
        "NPTS=      2, DT=   .0100 SEC\n .1000000E-01.2000000E-01\n"
    )
    with pytest.raises(RecordFormatError, match=r"dots.AT2:5: non-numeric value '.1000000E-01.2000000E-01'"):
        read_at2(path)


# ---- Record object ----------------------------------------------------------------------------


def test_record_properties_and_read_only():
    rec = Record(name="t", dt_s=0.5, acceleration_g=[0.0, 1.0, 1.0, 0.0])
    assert rec.npts == 4
    assert rec.duration == pytest.approx(1.5)
    assert rec.pga_g == 1.0
    np.testing.assert_allclose(rec.acceleration_mps2, [0.0, G, G, 0.0])
    # trapezoid: 0.25 G, 0.75 G, 1.0 G
    np.testing.assert_allclose(rec.velocity_mps, [0.0, 0.25 * G, 0.75 * G, 1.0 * G])
    assert rec.pgv_mps == pytest.approx(G)
    with pytest.raises(ValueError):
        rec.acceleration_g[0] = 3.0


def test_scaled_to_pga():
    rec = read_at2(GOOD / "same_series.AT2")
    scaled = rec.scaled_to_pga(0.6)
    assert scaled.pga_g == pytest.approx(0.6)
    assert scaled.metadata["scale_factor"] == pytest.approx(5.0)
    assert rec.pga_g == pytest.approx(0.12)  # original untouched
    with pytest.raises(SrbdesignError, match="a positive acceleration"):
        rec.scaled_to_pga(-1.0)


# ---- the 42 shared PEER files -----------------------------------------------------------------


@pytest.mark.shared
@pytest.mark.parametrize("row", manifest_params())
def test_shared_peer_file_matches_manifest(row):
    rec = read_record(PEER_DIR / row["file"])
    assert rec.name == row["id"]
    assert rec.npts == int(row["npts"])
    assert rec.dt_s == pytest.approx(float(row["dt_s"]), rel=1e-12)
    # MANIFEST gives the computed PGA to 4 decimals: half a unit of the last digit
    assert rec.pga_g == pytest.approx(float(row["pga_g_computed"]), abs=5.1e-5)
    if row["pgv_mps_note"] is not None:
        # The note's PGV (raw trapezoid integration, 3 decimals) was computed with standard
        # gravity 9.80665 m/s^2; srbdesign uses G = 9.81 (the paper's value), so PGV here is
        # 0.034 % larger. Compare like with like; half a unit of the third decimal.
        assert rec.pgv_mps * (9.80665 / G) == pytest.approx(row["pgv_mps_note"], abs=5.1e-4)
    # no NPTS/extra-value warnings on the real files
    assert not any("values read" in w for w in rec.warnings)


@pytest.mark.shared
@pytest.mark.parametrize("ident", ["NF-1", "NF-4", "NF-9"])
def test_shared_files_of_another_processing_warn_plainly(ident):
    peer = require_peer_dir()
    (path,) = peer.glob(f"{ident}_*.AT2")
    rec = read_record(path)
    (warning,) = rec.warnings
    assert re.fullmatch(
        rf"{ident}: computed PGA \d\.\d{{3}} g differs from the paper's Table 3 value \d\.\d{{3}} g "
        r"by \d+\.\d %: this file is likely a different processing of the same record; "
        r"results use the file's values",
        warning,
    ), warning


@pytest.mark.shared
def test_nf1_warning_numbers():
    peer = require_peer_dir()
    rec = read_record(next(peer.glob("NF-1_*.AT2")))
    assert "computed PGA 1.219 g differs from the paper's Table 3 value 1.129 g by 8.0 %" in rec.warnings[0]


@pytest.mark.shared
def test_only_three_shared_files_warn():
    peer = require_peer_dir()
    warned = {row["id"] for row in manifest_rows() if read_record(peer / row["file"]).warnings}
    assert warned == {"NF-1", "NF-4", "NF-9"}


def test_plain_files_read_in_one_pass_give_the_token_by_token_values(tmp_path, monkeypatch):
    """The one-pass reading of plain numbers (srbdesign.io.at2._plain_values, every PEER file)
    gives the values of the token-by-token reading bit for bit, and the same last data line;
    anything else (a 'D' exponent, fused Fortran fields, text, an overflow to inf) is left to the
    token-by-token reading. Exact: both read each token with the same ``float``."""
    from srbdesign.io import at2

    rng = np.random.default_rng(3)
    v = rng.standard_normal(997) * 10.0 ** rng.integers(-9, 3, 997)
    styles = ["{:.7E}", "{:.6e}", "{:+.5f}", "{:g}", "{:.3E}"]
    tokens = [styles[i % 5].format(x) for i, x in enumerate(v)] + [".5", "-.25E-02", "3", "7."]
    lines = [" ".join(tokens[i:i + 5]) for i in range(0, len(tokens), 5)] + ["", "   "]
    plain = at2._plain_values(lines, 5)
    assert plain is not None
    for odd in (["1.0D-02  2.0"], ["-.1E-02-.2E-02"], ["1.0 nan"], ["1.0 1e999"], ["1_0 2"]):
        assert at2._plain_values(odd, 5) is None
    monkeypatch.setattr(at2, "_plain_values", lambda lines, first_line: None)  # token by token
    expected, expected_last = at2._parse_values(tmp_path / "x.AT2", lines, 5)
    assert [x.hex() for x in plain[0]] == [x.hex() for x in expected] and plain[1] == expected_last
    assert expected_last == 5 + len(lines) - 3
