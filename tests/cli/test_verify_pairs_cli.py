"""CLI tests for ``verify`` on record pairs: ``--records A+B``, ``--bidirectional``,
``--angle`` / ``--angles``, ``--bearing-y``; JSON keys of the public interface; pass rule on the resultant;
exit codes and error texts. Records: synthetic AT2 files written under ``tmp_path``."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from records_fixtures import SHARED, at2_text
from records_fixtures import synthetic_motion as _motion
from srbdesign.cli import app

runner = CliRunner()
DESIGN = ("--pga", 0.4, "--target", 0.1, "--mass", 4000, "--srbs", 4, "--theta-u", 0)
ROW_KEYS = ("id", "set", "pga_g", "pgv_mps", "peak_acceleration_g", "peak_displacement_m",
            "irm_peak_acceleration_g", "irm_peak_displacement_m", "R_a_pct", "R_d_pct", "passed")


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


@pytest.fixture
def pairs_dir(tmp_path):
    """FF-7 and its pair FF-7-pair (synthetic, 800 and 790 samples), FF-8 without a pair."""
    d = tmp_path / "records"
    d.mkdir()
    (d / "FF-7_SYNTH-N.AT2").write_text(at2_text(_motion(1, 800)))
    (d / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(_motion(2, 790)))
    (d / "FF-8_SYNTH.AT2").write_text(at2_text(_motion(3, 500)))
    return d


def test_pair_json_has_its_public_keys(pairs_dir):
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    row = doc["records"][0]
    assert row["components"] == ["FF-7", "FF-7-pair"] and row["angle_deg"] == 0.0
    for key in ("peak_resultant_acceleration_g", "peak_resultant_displacement_m",
                "irm_peak_resultant_acceleration_g", "irm_peak_resultant_displacement_m", "R_a_pct", "R_d_pct"):
        assert isinstance(row[key], float), key
    for axis in ("x", "y"):
        assert all(k in row["layers"][axis] for k in ROW_KEYS)
    assert "by_angle" not in row
    # zero padding is a note and a warning; the pass rule is on the resultant
    assert row["notes"] == ["FF-7-pair has 790 samples, FF-7 has 800: FF-7-pair padded with 10 zeros to 800 samples"]
    assert row["passed"] == (row["peak_resultant_acceleration_g"] <= doc["limit_g"])
    assert r.exit_code == (0 if doc["passed"] else 1)


def test_bidirectional_pairs_an_id_with_its_pair_file_and_angles_sweep(pairs_dir):
    """--bidirectional finds FF-7-pair_*; --angles 0:180:15 gives 12 by_angle rows and the worst."""
    r = invoke("verify", *DESIGN, "--records", "FF-7", "--bidirectional", "--records-dir", pairs_dir,
               "--angles", "0:180:15", "--json")
    doc = json.loads(r.stdout)
    row = doc["records"][0]
    assert row["id"] == "FF-7+FF-7-pair" and doc["angles_deg"] == [15.0 * i for i in range(12)]
    peaks = [a["peak_resultant_acceleration_g"] for a in row["by_angle"]]
    assert len(peaks) == 12 and row["peak_resultant_acceleration_g"] == max(peaks)
    assert row["angle_deg"] == row["by_angle"][peaks.index(max(peaks))]["angle_deg"]


def test_bearing_y_changes_the_y_layer_only(pairs_dir):
    base = json.loads(invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir",
                             pairs_dir, "--json").stdout)
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--bearing-y", "friction=700", "--json")
    doc = json.loads(r.stdout)
    assert doc["bearing_y"]["F_D_N"] == 700 and doc["bearing_y"]["overridden"] == ["F_D_N: 550.0 -> 700.0"]
    x0, x1 = base["records"][0]["layers"]["x"], doc["records"][0]["layers"]["x"]
    y0, y1 = base["records"][0]["layers"]["y"], doc["records"][0]["layers"]["y"]
    assert x1["peak_acceleration_g"] == x0["peak_acceleration_g"]
    assert y1["peak_acceleration_g"] != y0["peak_acceleration_g"]
    text = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
                  "--bearing-y", "friction=700").stdout
    assert "overridden in the y layer (--bearing-y): F_D_N: 550.0 -> 700.0" in " ".join(text.split())


@pytest.mark.parametrize("args, message", [
    (("--records", "FF-7+FF-7-pair", "--angles", "0:180:0"), "--angles = '0:180:0': expected START:STOP:STEP"),
    (("--records", "FF-7+FF-7-pair", "--angle", 10, "--angles", "0:90:45"), "give one orientation or a sweep"),
    # review: 1e15 angles were built (SIGKILL); counted first, capped at options.MAX_ANGLES
    (("--records", "FF-7+FF-7-pair", "--angles", "0:1e9:1e-6"), "within [-360, 360] deg"),
    (("--records", "FF-7+FF-7-pair", "--angles", "0:360:0.01"), "at most 3600 angles (this gives 3.6e+04)"),
    (("--records", "FF-7+FF-7-pair", "--angle", "1e300"), "--angle = 1e+300: expected an angle in [-360, 360] deg"),
    (("--records", "FF-7+FF-7-pair", "--bearing-y", "mass=3"), "(found 'mass')"),
    (("--records", "FF-7+FF-7-pair", "--bearing-y", "beta=0.1,beta=0.2"), "each KEY once (found 'beta' twice)"),
    (("--records", "FF-7+FF-7-pair", "--units", "gal"), "--units: applies to column text records only"),
    (("--records", "FF-7", "--angle", 30), "--angle: applies to record pairs"),
    (("--records", "FF-8", "--bidirectional"), "FF-8: --bidirectional found no second component FF-8-pair_*.AT2"),
    (("--records", "FF-7+FF-9-pair"), "FF-9-pair: no file FF-9-pair_*.AT2"),
    (("--records", "FF-7+FF-7-pair", "FF-8"), "FF-8: not a pair; join two records with '+'"),
    (("--records", "FF-7+FF-7-pair", "--design-spectrum", "1.0,0.6"), "needs both a target"),
    (("--records", "FF-7+FF-7-pair", "--design-spectrum", "1.0,0.6", "--scale-band", "0.5:3",
      "--scale-pga", 0.3), "exclude each other"),
    (("--records", "FF-7+FF-7-pair", "--design-spectrum", "50,30", "--scale-band", "0.5:3",
      "--max-scale-error"), "--max-scale-error: scale factors above 4 (FF-7+FF-7-pair x"),
])
def test_bad_pair_input_is_a_clear_error(pairs_dir, args, message):
    r = invoke("verify", *DESIGN, *args, "--records-dir", pairs_dir)
    assert r.exit_code == 1
    assert message in " ".join(r.stderr.split()), r.stderr


def test_different_time_steps_name_both(pairs_dir):
    (pairs_dir / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(_motion(2, 790), dt=".0200"))
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir)
    assert r.exit_code == 1
    err = " ".join(r.stderr.split())
    assert "FF-7: 0.01 s, FF-7-pair: 0.02 s; files " in err and "FF-7-pair_SYNTH-E.AT2" in err


def test_the_same_record_twice_is_noted(pairs_dir):
    # review: FF-7+FF-7 ran silently as a pair; it is one motion along 45 deg
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7", "--records-dir", pairs_dir, "--json")
    assert r.exit_code in (0, 1), r.output
    assert any("FF-7+FF-7: both components are the same record" in w for w in json.loads(r.stdout)["warnings"])


@pytest.mark.shared
def test_paper_pair_of_the_shared_folder():
    """NF-13+NF-15 are both paper records (PAIRS.tsv): they verify as one pair."""
    d = SHARED / "records" / "pairs"
    if not (d / "PAIRS.tsv").is_file():
        pytest.skip(f"horizontal pairs not found at {d}")
    r = invoke("verify", *DESIGN, "--records", "NF-13+NF-15", "--records-dir", d, "--json")
    row = json.loads(r.stdout)["records"][0]
    assert row["components"] == ["NF-13", "NF-15"] and row["set"] == "near-fault"
    assert row["peak_resultant_acceleration_g"] >= max(row["layers"][a]["peak_acceleration_g"] for a in "xy")


def test_plot_writes_orbits_and_resultant_histories(pairs_dir, tmp_path):
    """--plot: per pair the orbits (target circle) and the worst-angle resultant histories."""
    figs = tmp_path / "figs"
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--angles", "0:180:90", "--plot", figs, "--json")
    doc = json.loads(r.stdout)
    assert sorted(p.name for p in figs.iterdir()) == ["FF-7+FF-7-pair_orbits.png", "FF-7+FF-7-pair_resultant.png"]
    assert doc["figures"] == [str(figs / "FF-7+FF-7-pair_orbits.png"), str(figs / "FF-7+FF-7-pair_resultant.png")]


def test_capacity_bounds_the_resultant_displacement(pairs_dir):
    """The displacement capacity on pairs: --capacity applies to the resultant displacement of a pair (the
    design example's bearing as given, so that the capacity does not change the sizing)."""
    as_given = ("--target", 0.1, "--mass", 4000, "--srbs", 4, "--theta-u", 0, "--theta-l", 5,
              "--friction", 550, "--beta", 0.29375)
    base = json.loads(invoke("verify", *as_given, "--records", "FF-7+FF-7-pair", "--records-dir",
                             pairs_dir, "--json").stdout)["records"][0]
    small = 0.5 * base["peak_resultant_displacement_m"]
    r = invoke("verify", *as_given, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--capacity", small, "--tolerance", 10, "--json")
    row = json.loads(r.stdout)["records"][0]
    assert row["displacement_ratio"] == pytest.approx(2.0, rel=1e-12)
    assert row["passed"] is False and r.exit_code == 1
    wide = json.loads(invoke("verify", *as_given, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
                             "--capacity", 4 * small, "--tolerance", 10, "--json").stdout)["records"][0]
    assert wide["passed"] is True and wide["displacement_ratio"] == pytest.approx(0.5, rel=1e-12)


def test_text_components_read_like_the_at2_pair(pairs_dir, tmp_path):
    """Scaling and text records on pairs: column text files as pair components (--dt, --units) give the
    AT2 pair's result. The CSV holds the AT2 values in gal (x 100 G), so the records agree to
    round-off of one multiplication and division (1e-12 relative on the peaks)."""
    from srbdesign.io.lookup import read_record
    from srbdesign.units import G

    csvs = []
    for name in ("FF-7_SYNTH-N.AT2", "FF-7-pair_SYNTH-E.AT2"):
        rec = read_record(pairs_dir / name)
        path = tmp_path / (name.split("_")[0] + ".csv")
        path.write_text("acc_gal\n" + "\n".join(repr(float(v) * 100 * G) for v in rec.acceleration_g) + "\n")
        csvs.append(path)
    at2 = json.loads(invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
                            "--json").stdout)["records"][0]
    r = invoke("verify", *DESIGN, "--records", f"{csvs[0]}+{csvs[1]}", "--dt", 0.01, "--units", "gal",
               "--skip-rows", 1, "--json")
    assert r.exit_code in (0, 1), r.output
    row = json.loads(r.stdout)["records"][0]
    for key in ("peak_resultant_acceleration_g", "peak_resultant_displacement_m",
                "irm_peak_resultant_acceleration_g"):
        assert row[key] == pytest.approx(at2[key], rel=1e-12), key


PAIRS_DIR = SHARED / "records" / "pairs"


@pytest.mark.shared
def test_pairs_scaled_to_the_design_spectrum_on_rotd100(tmp_path):
    """Target-spectrum scaling for pairs: one factor per pair on RotD100, both components times it; the scaled
    suite-mean RotD100 is >= the ASCE 7-16 target over 0.5-3 s and equal somewhere (1e-3).
    Checked independently of the scaling code: each component re-read, times its pair's reported
    factor, zero-padded to the longer one (FF-4's differ by one sample) and the RotD100 recomputed
    on a grid 4x denser than the band's (between band periods the mean can dip by < 1e-3)."""
    from srbdesign.core.scaling import design_spectrum
    from srbdesign.core.spectrum import rotd100
    from srbdesign.io.pairs import resolve_pairs

    if not (PAIRS_DIR / "PAIRS.tsv").is_file():
        pytest.skip(f"horizontal pairs not found at {PAIRS_DIR}")
    specs = ["FF-4+FF-4-pair", "FF-12+FF-12-pair", "FF-17+FF-17-pair"]
    figs = tmp_path / "figs"
    r = invoke("verify", *DESIGN, "--records", *specs, "--records-dir", PAIRS_DIR, "--design-spectrum",
               "1.0,0.6", "--scale-band", "0.5:3", "--plot", figs, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    sc = doc["scaling"]
    assert sc["method"] == "individual" and sc["band_s"] == [0.5, 3.0] and sc["spectrum"] == "RotD100 per pair"
    assert abs(sc["min_mean_ratio"] - 1.0) < 1e-12
    assert {row["id"]: row["scale_factor"] for row in doc["records"]} == sc["factors"]
    originals = {p.id: p for p in resolve_pairs(specs, PAIRS_DIR).pairs}
    for row in doc["records"]:  # both layers carry the pair's factor; at 0 deg x is component 1
        assert row["layers"]["x"]["scale_factor"] == row["layers"]["y"]["scale_factor"] == row["scale_factor"]
        assert row["layers"]["x"]["pga_g"] == pytest.approx(row["scale_factor"] * originals[row["id"]].first.pga_g,
                                                            rel=1e-12)
    T = np.geomspace(0.5, 3.0, 400)
    spectra = []
    for pid, pair in originals.items():
        a, b = pair.first.acceleration_mps2, pair.second.acceleration_mps2
        n = max(a.size, b.size)
        a, b = (np.concatenate([c, np.zeros(n - c.size)]) for c in (a, b))
        spectra.append(sc["factors"][pid] * rotd100(a, b, pair.first.dt_s, T, 0.05))
    ratio = np.mean(spectra, axis=0) / design_spectrum(T, 1.0, 0.6)
    assert 1.0 - 1e-3 <= ratio.min() <= 1.0 + 1e-3
    assert doc["figures"][0] == str(figs / "scaling.png") and (figs / "scaling.png").is_file()


def test_every_design_check_on_pairs(pairs_dir):
    """Bounds, residual limit and gear radii on pairs: 5 property cases per pair and in the
    suite, the flywheel torque per layer and pair, the residual row of the design checks."""
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--friction-bounds", "0.85,1.2", "--inertance-bounds", "0.9,1.1", "--residual-limit", 0.05,
               "--gear-radii", "0.1,0.02,0.02,0.1", "--capacity", 0.3, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    row = doc["records"][0]
    assert len(doc["cases"]) == len(row["cases"]) == 5 and doc["friction_bounds"] == [0.85, 1.2]
    assert row["governing"]["acceleration"] in {c["name"] for c in row["cases"]}
    assert row["displacement_ratio"] == max(c["peak_displacement_m"] for c in row["cases"]) / 0.3
    assert row["residual_displacement_m"] == max(c["residual_displacement_m"] for c in row["cases"])
    assert row["flywheel_torque_Nm"] > 0 and row["layers"]["y"]["flywheel_torque_Nm"] > 0
    checks = {c["check"]: c for c in doc["design_checks"]}
    assert checks["residual displacement"]["limit"] == 0.05 and "displacement / capacity" in checks
    assert r.exit_code == (0 if doc["passed"] else 1)
    text = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
                  "--friction-bounds", "0.85,1.2").stdout
    flat = " ".join(text.split())
    assert "design checks" in flat and "acceleration (friction-hi)" in flat and " (case " in flat


def test_adjust_and_out_on_pairs_round_trip(pairs_dir, tmp_path):
    """--adjust on pairs lowers beta until the resultant suite passes; --out writes the adjusted
    design (with the orientations in its verification block), and --design reads it back: the
    same pairs then pass at that beta, with the suite value of the adjusted trial."""
    out = tmp_path / "adjusted.yaml"
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--tolerance", 0.5, "--adjust", "--out", out, "--json")
    doc = json.loads(r.stdout)
    adj = doc["adjust"]
    assert not doc["passed"] and adj["needed"] and adj["beta"] < doc["beta"], doc["suite_value_g"]
    assert r.exit_code == 0 and doc["final_passed"] and doc["design_file"] == str(out)
    back = json.loads(invoke("verify", "--design", out, "--records", "FF-7+FF-7-pair", "--records-dir",
                             pairs_dir, "--tolerance", 0.5, "--json").stdout)
    assert back["beta"] == adj["beta"] and back["passed"]
    assert back["suite_value_g"] == adj["suite_value_g"]
    import yaml

    block = yaml.safe_load(out.read_text())["verification"]
    assert block["adjusted_beta"] == adj["beta"] and block["angles_deg"] == [0.0]


def test_angle_90_with_bearing_y_swaps_the_layers(pairs_dir):
    """--angle 90 with --bearing-y: the x layer (the design's bearing) carries the second
    component and the y layer minus the first, so each layer's peaks are those of 0 deg with the
    bearings swapped, exactly (the bearing as given, so that no sizing differs)."""
    bearing = ("--target", 0.1, "--mass", 4000, "--srbs", 4, "--theta-u", 0, "--theta-l", 5, "--beta", 0.29375)
    turned = json.loads(invoke("verify", *bearing, "--friction", 550, "--records", "FF-7+FF-7-pair",
                               "--records-dir", pairs_dir, "--angle", 90, "--bearing-y", "friction=700",
                               "--json").stdout)["records"][0]
    swapped = json.loads(invoke("verify", *bearing, "--friction", 700, "--records", "FF-7+FF-7-pair",
                                "--records-dir", pairs_dir, "--bearing-y", "friction=550",
                                "--json").stdout)["records"][0]
    assert turned["angle_deg"] == 90.0
    for mine, other in (("x", "y"), ("y", "x")):
        for key in ("peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g",
                    "residual_displacement_m", "cases"):
            assert turned["layers"][mine][key] == swapped["layers"][other][key], (mine, key)
    assert turned["peak_resultant_acceleration_g"] == swapped["peak_resultant_acceleration_g"]


def test_pair_platform_spectrum_per_layer_and_rotd100(pairs_dir, tmp_path):
    """--platform-spectrum on a pair: each layer's block, the pair's and the suite's RotD100,
    the required spectrum's check, the table (docs/platform-spectrum.md)."""
    csv_path = tmp_path / "ps.csv"
    r = invoke("verify", *DESIGN, "--records", "FF-7+FF-7-pair", "--records-dir", pairs_dir,
               "--platform-spectrum", "--n-periods", 7, "--ac156", "1.0,0.5", "--spectrum-csv", csv_path, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    row = doc["records"][0]
    rotd = row["platform_spectrum"]
    assert rotd["combination"] == "RotD100 of the two layers" and len(rotd["ari_sa_g"]) == 7
    for layer in ("x", "y"):  # the RotD100 is never below either layer's own spectrum
        own = row["layers"][layer]["platform_spectrum"]
        assert all(a >= b * (1 - 1e-12) for a, b in zip(rotd["ari_psa_g"], own["ari_psa_g"]))
    block = doc["platform_spectrum"]
    assert block["max_ari_sa_g"] == rotd["ari_sa_g"] and "spectrum_ratio_max" in block
    assert doc["design_checks"][-1]["check"] == "platform spectrum"  # after the checks of every pair
    assert len(csv_path.read_text().splitlines()) == 9
