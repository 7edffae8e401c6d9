"""Ground motions as engineers prepare them, through the CLI: target-spectrum scaling of the far-field suite,
``records floor`` then ``verify`` on it, a CSV export in gal converted to the AT2's record; and the
bad inputs of the new options."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from srbdesign.cli import app
from srbdesign.core.scaling import design_spectrum
from srbdesign.core.spectrum import response_spectrum, sdof_absolute_acceleration
from srbdesign.io.lookup import read_record, resolve_record, resolve_records
from srbdesign.units import G

runner = CliRunner()
#: the Section 3.3 bearing as given (Table 1, R_m = 0.005) with a small inerter
BEARING = ("--beta", 0.1, "--target", 1.0)


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture
def peer(shared_peer_dir, monkeypatch, tmp_path):
    monkeypatch.setenv("SRBDESIGN_RECORDS", str(shared_peer_dir))
    monkeypatch.chdir(tmp_path)
    return shared_peer_dir


@pytest.mark.shared
@pytest.mark.slow
def test_far_field_scaled_to_the_design_spectrum(peer):
    # ASCE 7-16 16.2.3: the suite mean of the scaled records is >= the ASCE 7-16 target over 0.5-3 s and
    # equal somewhere, to 1e-3. Checked independently of the scaling code: each record re-read,
    # multiplied by its reported factor, its spectrum recomputed on a grid 4x denser than the
    # band's (between the band periods the mean can dip by less than the 1e-3 allowed)
    # (sized first: the Table 1 bearing as given stalls the integrator on FF-22 x 8.5, reported)
    r = invoke("verify", "--records", "far-field", "--design-spectrum", "1.0,0.6", "--scale-band", "0.5:3",
               "--pga", 0.3, "--target", 0.1, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    sc = doc["scaling"]
    assert sc["method"] == "individual" and sc["band_s"] == [0.5, 3.0]
    assert {row["id"]: row["scale_factor"] for row in doc["records"]} == sc["factors"]
    assert abs(sc["min_mean_ratio"] - 1.0) < 1e-12
    T = np.geomspace(0.5, 3.0, 400)
    records = resolve_records(["far-field"]).records
    mean = np.mean([sc["factors"][rec.name] * response_spectrum(rec.acceleration_mps2, rec.dt_s, T, 0.05).psa
                    for rec in records], axis=0)
    ratio = mean / design_spectrum(T, 1.0, 0.6)
    assert ratio.min() >= 1.0 - 1e-3 and ratio.min() <= 1.0 + 1e-3
    assert [s["from"] for s in doc["secant_periods"]] == ["harmonic check peak displacement",
                                                          "suite mean peak displacement"]


@pytest.mark.shared
def test_floor_record_then_verify(peer):
    # records floor FF-7 --period 0.5 --damping 0.05 --out f.yaml, then verify on it;
    # the history is the exact SDOF absolute acceleration (same recurrence, YAML floats written
    # in full: round-off, 1e-12 of the peak) and its peak is the SA ordinate that records
    # spectrum reports at (0.5 s, 5 %) (the same samples: 1e-12)
    r = invoke("records", "floor", "FF-7", "--period", 0.5, "--damping", 0.05, "--out", "f.yaml")
    assert r.exit_code == 0, r.output
    ground = resolve_record("FF-7")
    floor = read_record("f.yaml")
    exact = sdof_absolute_acceleration(ground.acceleration_mps2, ground.dt_s, 0.5, 0.05) / G
    assert floor.dt_s == ground.dt_s and floor.metadata["derived_from"] == "FF-7"
    assert np.max(np.abs(floor.acceleration_g - exact)) < 1e-12 * floor.pga_g
    s = invoke("records", "spectrum", "FF-7", "--t-min", 0.5, "--t-max", 1.0, "--n-periods", 2, "--json")
    assert json.loads(s.stdout)["records"][0]["sa_g"][0] == pytest.approx(floor.pga_g, rel=1e-12)
    v = invoke("verify", "--records", "f.yaml", *BEARING, "--json")
    assert v.exit_code in (0, 1), v.output
    row = json.loads(v.stdout)["records"][0]
    assert row["id"] == "FF-7-floor" and row["pga_g"] == pytest.approx(floor.pga_g, rel=1e-15)
    again = invoke("records", "floor", "FF-7", "--modes", "0.5:0.05:1,0.2:0.05:0.3", "--out", "f.yaml", "--json")
    assert again.exit_code == 0 and json.loads(again.stdout)["metadata"]["modes"] == "0.5:0.05:1,0.2:0.05:0.3"


@pytest.mark.shared
def test_csv_export_in_gal_converts_to_the_at2_record(peer):
    # a CSV export in gal (time, acceleration; values as printed by a spreadsheet to
    # 9 significant digits) converts to the AT2's record: PGA to 1e-6 g (9 digits of ~150 gal
    # leave ~1e-9 g), same dt; verify reads the CSV directly with the same options
    at2 = resolve_record("FF-7")
    rows = "".join(f"{i * at2.dt_s:.4f},{a * G * 100:.9g}\n" for i, a in enumerate(at2.acceleration_g))
    csv = Path("ff7_gal.csv")
    csv.write_text("time_s,acc_gal\n" + rows)
    r = invoke("records", "convert", csv, "--time-column", 1, "--column", "acc_gal", "--units", "gal",
               "--out", "ff7.yaml", "--json")
    assert r.exit_code == 0, r.output
    rec = read_record("ff7.yaml")
    assert abs(rec.pga_g - at2.pga_g) < 1e-6 and rec.dt_s == pytest.approx(at2.dt_s, rel=1e-12)
    assert np.max(np.abs(rec.acceleration_g - at2.acceleration_g)) < 1e-6
    v = invoke("verify", "--records", csv, "--time-column", 1, "--column", 2, "--units", "gal", *BEARING, "--json")
    assert v.exit_code in (0, 1), v.output
    assert json.loads(v.stdout)["records"][0]["pga_g"] == pytest.approx(rec.pga_g, rel=1e-12)


BAD = [
    (("--design-spectrum", "1.0,0.6"), "needs both a target"),
    (("--design-spectrum", "1.0", "--scale-band", "0.5:3"), "--design-spectrum = '1.0': expected SDS,SD1"),
    (("--design-spectrum", "1.0,0.6", "--scale-band", "3:0.5"), "--scale-band = '3:0.5': expected T1:T2 or [T1, T2], two periods [s] with 0 < T1 < T2"),
    (("--design-spectrum", "1.0,0.6", "--scale-band", "0.5:3", "--scale-pga", 0.3), "exclude each other"),
    (("--design-spectrum", "1.0,0.6", "--scale-band", "0.5:3", "--scaling", "mean"), "--scaling = 'mean'"),
    (("--design-spectrum", "50,30", "--scale-band", "0.5:3", "--max-scale-error"), "--max-scale-error: scale factors above 4"),
]


@pytest.mark.parametrize("extra,message", BAD, ids=[m for _, m in BAD])
def test_bad_scaling_options(extra, message):
    r = invoke("verify", "--records", "records/examples/pulse.yaml", *BEARING, *extra)
    assert r.exit_code == 1 and message in r.stderr and "Traceback" not in r.output


def test_text_record_without_a_time_step(tmp_path):
    f = tmp_path / "a.csv"
    f.write_text("0.1\n0.2\n")
    r = invoke("verify", "--records", f, *BEARING)
    assert r.exit_code == 1 and "needs --dt [s] or --time-column N" in r.stderr
    r = invoke("records", "convert", f, "--dt", 0.01, "--units", "furlong", "--out", tmp_path / "a.yaml")
    assert r.exit_code == 1 and "--units = 'furlong': expected one of g, m/s2, cm/s2, gal" in r.stderr


@pytest.mark.parametrize("dt", ["1e-300", "1e300", "1e-7", "2"])
def test_text_record_time_step_out_of_range(tmp_path, dt):
    # review: --dt 1e-300 crashed in the residual tail, 1e300 stalled the integrator; both are
    # refused at the option with the range and why (options.TEXT_DT_RANGE_S)
    f = tmp_path / "one.txt"
    f.write_text("".join(f"{0.1 * np.sin(0.05 * i):.6f}\n" for i in range(2000)))
    r = invoke("verify", "--records", f, "--dt", dt, *BEARING)
    assert r.exit_code == 1 and "Traceback" not in r.output, r.output
    assert "--dt" in r.stderr and "between 1e-06 and 1 s" in r.stderr and "accelerographs" in r.stderr


@pytest.mark.parametrize("args, message", [
    (("--period", 0), "--period = 0.0: expected a building period between 1e-06 and 1000 s"),
    (("--period", 0.5, "--damping", 5), "--damping = 5.0: expected a damping ratio in [0, 1)"),
    (("--modes", "0.5:0.05:1e300"), "--modes = '0.5:0.05:1e300': expected mode 1's participation (1e+300) to be a participation factor [-] with |G| <= 10"),
])
def test_records_floor_errors_name_its_options(args, message):
    # review: the messages named --floor-period / --floor-damping, options records floor lacks
    r = invoke("records", "floor", "records/examples/pulse.yaml", *args)
    assert r.exit_code == 1 and message in " ".join(r.stderr.split()), r.stderr


@pytest.mark.parametrize("args, message", [
    (("verify", "--records", "records/examples/pulse.yaml", *BEARING, "--dt", 0.01),
     "--dt: applies to column text records only (.csv, .tsv, .txt, .dat); none given"),
    (("verify", "--records", "records/examples/pulse.yaml", *BEARING, "--units", "g", "--skip-rows", 0),
     "--units, --skip-rows: apply to column text records only"),
    (("verify", "--records", "records/examples/pulse.yaml", *BEARING, "--time-column", 1, "--column", 2),
     "--time-column, --column: apply to column text records only"),
    (("records", "convert", "records/examples/pulse.yaml", "--dt", 0.01, "--out", "OUT"),
     "--dt: applies to column text records only"),
    (("records", "floor", "records/examples/pulse.yaml", "--period", 0.5, "--units", "gal"),
     "--units: applies to column text records only"),
    (("verify", "--records", "records/examples/pulse.yaml", *BEARING, "--scaling", "individual"),
     "--scaling: only with a target spectrum"),
    (("verify", "--records", "records/examples/pulse.yaml", *BEARING, "--max-scale", 4, "--max-scale-error"),
     "--max-scale, --max-scale-error: only with a target spectrum"),
])
def test_options_that_would_be_ignored_are_refused(tmp_path, args, message):
    # review: these exited 0 with the option silently ignored (an explicit default value too)
    r = invoke(*[tmp_path / "c.yaml" if a == "OUT" else a for a in args])
    assert r.exit_code == 1 and message in " ".join(r.stderr.split()), r.output
    assert not (tmp_path / "c.yaml").exists()
