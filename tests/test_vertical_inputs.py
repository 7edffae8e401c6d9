"""Vertical ground motion, the interface (docs/vertical.md): finding and reading a record's
vertical component, its orientation, samples and scale; the row values derived from it;
``size --vertical-factor``; refusals; and every output without a vertical as it was.

Records: synthetic AT2 files written under ``tmp_path`` (values chosen here), so every expected
number is known exactly; the real verticals of ``../shared/records/vertical`` where present.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from typer.testing import CliRunner

import srbdesign
from records_fixtures import SHARED, at2_text
from records_fixtures import synthetic_motion as _motion
from srbdesign.cli import app
from srbdesign.design.motions import prepare_records, resolve_motions
from srbdesign.design.vertical_rows import lift_off_time, vertical_motion
from srbdesign.errors import InputError, RecordNotFoundError
from srbdesign.io.record import Record
from srbdesign.io.vertical import find_vertical_file, read_vertical, with_vertical
from srbdesign.units import G

runner = CliRunner()
VERTICAL_KEYS = ("vertical", "peak_vertical_acceleration_g", "min_normal_force_ratio", "lift_off", "t_lift_off_s")


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def _up(n: int, scale: float = 0.25) -> list[float]:
    return [scale * v for v in _motion(9, n)]


@pytest.fixture
def site(tmp_path):
    """The shared layout: ``peer/`` (FF-7, FF-8 horizontals), ``pairs/`` (FF-7 and its pair) and
    ``vertical/`` (FF-7-up, 805 samples; FF-8-up labelled DWN; FF-9-up at another dt)."""
    peer, pairs, vert = (tmp_path / d for d in ("peer", "pairs", "vertical"))
    for d in (peer, pairs, vert):
        d.mkdir()
    (peer / "FF-7_SYNTH-N.AT2").write_text(at2_text(_motion(1, 800)))
    (peer / "FF-8_SYNTH-N.AT2").write_text(at2_text(_motion(3, 500)))
    (peer / "FF-9_SYNTH-N.AT2").write_text(at2_text(_motion(4, 500)))
    (pairs / "FF-7_SYNTH-N.AT2").write_text(at2_text(_motion(1, 800)))
    (pairs / "FF-7-pair_SYNTH-E.AT2").write_text(at2_text(_motion(2, 790)))
    (vert / "FF-7-up_SYNTH-UP.AT2").write_text(at2_text(_up(805), header2="Synthetic Quake, 1/2/2000, Test Station, UP"))
    (vert / "FF-8-up_SYNTH-DWN.AT2").write_text(at2_text(_up(500), header2="Synthetic Quake, 1/2/2000, Test Station, DWN"))
    (vert / "FF-9-up_SYNTH-UP.AT2").write_text(at2_text(_up(250), dt=".0200", header2="Synthetic Quake, 1/2/2000, Test Station, UP"))
    return tmp_path


def _file_values(values) -> np.ndarray:
    """The values as the AT2 text holds them (7 significant digits)."""
    return np.array([float(f"{v:15.7E}") for v in values])


# --- loading ----------------------------------------------------------------------------------

def test_an_id_takes_its_up_file_from_the_vertical_folder_and_pads_the_shorter(site):
    """FF-7 (800 samples) takes vertical/FF-7-up_* (805): the horizontal is padded with 5 zeros, a
    note says so; the vertical is the file's values exactly (UP: not turned)."""
    motions, notes, _ = resolve_motions(["FF-7"], site / "peer", vertical=True)
    (rec,) = motions
    assert rec.npts == rec.vertical.npts == 805 and rec.vertical.name == "FF-7-up"
    assert np.array_equal(rec.vertical.acceleration_g, _file_values(_up(805)))
    assert np.array_equal(rec.acceleration_g[800:], np.zeros(5))
    assert np.array_equal(rec.acceleration_g[:800], _file_values(_motion(1, 800)))
    assert any("FF-7 has 800 samples, the longest component 805: FF-7 padded with 5 zeros" in n for n in notes)


def test_a_dwn_component_is_turned_up_positive_with_a_note(site):
    """PEER's DWN (positive down, FF-2 and NF-1 of the shared set) is negated exactly, with a note."""
    motions, notes, _ = resolve_motions(["FF-8"], site / "peer", vertical=True)
    assert np.array_equal(motions[0].vertical.acceleration_g, -_file_values(_up(500)))
    assert any("labelled DWN" in n and "turned to up positive" in n for n in notes)


def test_a_different_time_step_is_an_error_naming_the_file(site):
    with pytest.raises(InputError) as err:
        resolve_motions(["FF-9"], site / "peer", vertical=True)
    text = str(err.value)
    assert "FF-9-up_SYNTH-UP.AT2" in text and "dt = 0.02 s" in text and "dt = 0.01 s" in text


def test_a_missing_up_file_names_both_directories(site):
    (site / "peer" / "FF-10_SYNTH.AT2").write_text(at2_text(_motion(5, 300)))
    with pytest.raises(RecordNotFoundError) as err:
        resolve_motions(["FF-10"], site / "peer", vertical=True)
    text = str(err.value)
    assert str(site / "peer") in text and str(site / "vertical") in text and "FF-10^FILE" in text


def test_pairs_take_one_vertical_on_the_common_samples(site):
    """A pair (800 + 790 samples) and its vertical (805): all three on 805 samples, notes for both
    padded components; one station file ``A+B-up_*`` serves both IDs."""
    motions, notes, _ = resolve_motions(["FF-7+FF-7-pair"], site / "pairs", vertical=True)
    (pair,) = motions
    assert pair.first.npts == pair.second.npts == pair.vertical.npts == 805
    assert sum("padded with" in n for n in notes) == 2
    (site / "vertical" / "FF-1+FF-5-up_SYNTH-V.AT2").write_text(at2_text(_up(10)))
    for ident in ("FF-1", "FF-5"):
        assert find_vertical_file(ident, site / "pairs").name == "FF-1+FF-5-up_SYNTH-V.AT2"
    assert find_vertical_file("FF-15", site / "pairs") is None  # FF-1 is not a prefix of FF-15


def test_explicit_syntax_names_a_vertical_beside_one_or_two_horizontals(site):
    """``H^V``: V a file (any name) or ``X-up``; a spec without ``^`` keeps no vertical."""
    other = site / "my-vertical.AT2"
    other.write_text(at2_text(_up(800, 0.1)))
    motions, _, _ = resolve_motions([f"FF-7^{other}", "FF-8"], site / "peer")
    assert np.array_equal(motions[0].vertical.acceleration_g, _file_values(_up(800, 0.1)))
    assert motions[1].vertical is None
    (pair,), _, _ = resolve_motions(["FF-7+FF-7-pair^FF-7-up"], site / "pairs")
    assert pair.vertical.name == "FF-7-up"
    with pytest.raises(RecordNotFoundError, match="HORIZONTAL\\^VERTICAL"):
        resolve_motions(["FF-7^"], site / "peer")


def test_the_vertical_takes_the_horizontal_factor_unless_given_its_own(site):
    """--scale-pga: the vertical times the horizontal's factor (bit for bit: the same product);
    --vertical-scale s: the vertical times s, kept when the horizontal is scaled again."""
    raw = read_vertical("FF-7-up", site / "peer")[0]
    (rec,), _, _ = resolve_motions(["FF-7"], site / "peer", vertical=True, scale_pga=0.3)
    f = rec.metadata["scale_factor"]
    assert np.array_equal(rec.vertical.acceleration_g[:805], raw.acceleration_g * f)
    (own,), _, _ = resolve_motions(["FF-7"], site / "peer", vertical=True, scale_pga=0.3, vertical_scale=2.0)
    assert np.array_equal(own.vertical.acceleration_g, raw.acceleration_g * 2.0)
    again = own.scaled_by(1.5)  # target-spectrum or MCE scaling of the horizontal
    assert np.array_equal(again.vertical.acceleration_g, own.vertical.acceleration_g)
    assert np.array_equal(rec.scaled_by(1.5).vertical.acceleration_g, rec.vertical.acceleration_g * 1.5)
    with pytest.raises(InputError, match="--vertical-scale"):
        resolve_motions(["FF-7"], site / "peer", vertical_scale=2.0)


def test_floor_motions_with_a_vertical_are_refused(site):
    """A vertical floor mode is out of scope (docs/vertical.md): said, never dropped silently."""
    (rec,), _, _ = resolve_motions(["FF-7"], site / "peer", vertical=True)
    with pytest.raises(InputError, match="no vertical floor mode"):
        prepare_records([rec], modes=[(0.5, 0.05, 1.0)])


def test_with_vertical_refuses_another_dt_naming_both():
    h = Record("H", 0.01, np.zeros(10), path="h.AT2")
    v = Record("V", 0.005, np.zeros(20), path="v.AT2")
    with pytest.raises(InputError, match="v.AT2: dt = 0.005 s; expected the time step of the horizontal H"):
        with_vertical(h, v)


@pytest.mark.skipif(not (SHARED / "records" / "vertical").is_dir(), reason="../shared/records/vertical absent")
def test_the_shared_verticals_load_as_their_table_says():
    """Every ID of VERTICALS.tsv finds its file from ../pairs or ../peer; the PGA is the table's
    (4 decimals, as printed there); FF-2 and NF-1 (DWN) are turned; FF-1 (+6 samples) is padded."""
    import csv

    rows = list(csv.DictReader((SHARED / "records" / "vertical" / "VERTICALS.tsv").open(), delimiter="\t"))
    assert len(rows) == 29
    peer = SHARED / "records" / "peer"
    for row in rows:
        ident = row["id"].split("+")[0]
        up, notes = read_vertical(f"{ident}-up", peer)
        assert abs(up.pga_g - float(row["pga_up_g"])) <= 5e-5, row["id"]  # the table rounds to 4 decimals
        assert bool(notes) == ("DWN" in row["file_up"]), row["id"]
    (ff1,), notes, _ = resolve_motions(["FF-1"], peer, vertical=True)
    assert ff1.npts == 5378 and any("padded with 6 zeros" in n for n in notes)


# --- the row values, exactly from the series --------------------------------------------------

def test_lift_off_time_is_the_zero_of_the_linear_piece():
    """g_eff = G + z piecewise linear: z from 0 down to -2G over 4 steps of 0.01 s reaches -G at
    t = 0.02 s exactly (the sample); with a kink, the zero between samples (G/(G + G/2) of the step)."""
    z = np.array([0.0, -0.5, -1.0, -1.5, -2.0]) * G
    assert lift_off_time(0.01, z) == 0.02
    z2 = np.array([0.0, 0.0, -1.5, 0.0]) * G
    assert math.isclose(lift_off_time(0.01, z2), 0.01 + 0.01 * (1.0 / 1.5), rel_tol=1e-15)  # round-off
    assert lift_off_time(0.01, np.full(5, -0.99 * G)) is None


def test_vertical_row_values():
    """Constant -0.5 g: the normal force halves (ratio 0.5, to round-off of G's arithmetic), no
    lift-off; the transmitted vertical equals the ground's (0.5 g)."""
    v = vertical_motion(Record("X-up", 0.01, np.full(100, -0.5)))
    assert math.isclose(v.min_normal_force_ratio, 0.5, rel_tol=1e-15) and not v.lift_off
    assert v.t_lift_off_s is None and math.isclose(v.peak_vertical_acceleration_g, 0.5, rel_tol=1e-15)
    keys = v.keys()
    assert tuple(keys) == VERTICAL_KEYS and keys["vertical"]["id"] == "X-up"
    up = vertical_motion(Record("X-up", 0.01, [0.0, -0.5, -1.5, 0.0]))
    assert up.lift_off and math.isclose(up.t_lift_off_s, 0.015, rel_tol=1e-14)
    assert "lift-off at t = 0.015 s" in up.reason("X")


# --- size --vertical-factor: the exact identity ----------------------------------------------

@pytest.mark.parametrize("model", ["constant", "normal"])
def test_vertical_factor_equals_size_with_the_hand_scaled_bearing(model):
    """Gravity g (1 + f) is the nominal gravity with theta_u, theta_l times 1 + f, R divided by
    it, d given and (normal friction) F_D times it: the vertical block of ``size`` equals a ``size``
    run of that bearing bit for bit (same target, the same harmonic check)."""
    f = 0.3
    d = srbdesign.size(0.5, 0.12, friction_model=model, vertical_factor=f)
    v = d.extra["vertical_factor"]
    k = 1.0 + f
    hand = srbdesign.size(0.5, 0.12, theta_u=d.theta_u_deg * k, theta_l=d.theta_l_deg * k,
                          friction=d.F_D_N * (k if model == "normal" else 1.0),
                          arc_radius=d.bearing.arc_radius_m / k, arc_range=d.bearing.arc_range_m)
    assert v["beta_max"] == hand.beta
    assert v["constant_acceleration_g"] == hand.constant_acceleration_g
    at = hand.checks.beta_interval
    assert at[1] == v["beta_max"]
    nominal = srbdesign.size(0.5, 0.12, friction_model=model)
    assert nominal.beta == d.beta and "vertical_factor" not in nominal.to_dict()
    # eq (10) under g (1 + f): the slope share times 1 + f, the friction share with it (normal) or not
    e = d.eq10
    expect = k * e.slope_share_g + (k if model == "normal" else 1.0) * e.friction_share_g
    assert math.isclose(v["constant_acceleration_g"], expect, rel_tol=1e-12)  # degrees round trip


def test_vertical_factor_is_reported_in_text_and_json():
    r = invoke("size", "--pga", 0.5, "--target", 0.12, "--vertical-factor", 0.2, "--no-out", "--json")
    assert r.exit_code == 0, r.output
    block = json.loads(r.stdout)["vertical_factor"]
    assert block["factor"] == 0.2 and "ASCE 7-16 12.4.2.2" in block["basis"]
    r = invoke("size", "--pga", 0.5, "--target", 0.12, "--vertical-factor", 0.2, "--no-out")
    assert "under gravity g (1 + f), f = 0.2" in r.stdout


# --- refusals on the command line: exit 1, one message ----------------------------------------

@pytest.mark.parametrize("args, message", [
    (("verify", "--beta", 0.1, "--target", 0.1, "--records", "FF-10", "--vertical"), "found no vertical component FF-10-up"),
    (("verify", "--beta", 0.1, "--target", 0.1, "--records", "FF-9", "--vertical"), "dt = 0.02 s"),
    (("verify", "--beta", 0.1, "--target", 0.1, "--records", "FF-7", "--vertical-scale", 2), "--vertical-scale"),
    (("analyze", "record", "FF-7", "--vertical", "nothing.AT2"), "nothing.AT2: no vertical record file"),
    (("size", "--pga", 0.5, "--target", 0.12, "--vertical-factor", -1), "--vertical-factor"),
    (("size", "--pga", 0.5, "--target", 0.12, "--friction-model", "viscous"), "--friction-model"),
])
def test_cli_refusals(site, args, message):
    (site / "peer" / "FF-10_SYNTH.AT2").write_text(at2_text(_motion(5, 300)))
    where = () if args[0] == "size" else ("--records-dir", site / "peer")
    r = invoke(*args, *where, *(("--no-out",) if args[0] == "size" else ()))
    assert r.exit_code == 1, r.output
    assert message in r.stderr and "Traceback" not in r.output


# --- without a vertical: every output as it was -----------------------------------------------

def test_without_vertical_no_new_key(site):
    """The friction model's default and the vertical keys are left out of every document without
    them (the paper configs' JSON and CSV are byte-identical: docs/vertical.md)."""
    d = srbdesign.size(0.5, 0.12)
    doc = d.to_dict()
    assert "friction_model" not in doc["bearing"] and "vertical_factor" not in doc
    r = invoke("verify", "--beta", 0.1, "--target", 0.1, "--records", "FF-7", "--records-dir", site / "peer", "--json")
    row = json.loads(r.stdout)["records"][0]
    assert not set(VERTICAL_KEYS) & set(row)
    normal = srbdesign.size(0.5, 0.12, friction_model="normal").to_dict()
    assert normal["bearing"]["friction_model"] == "normal"
    assert srbdesign.Design.from_dict(normal).model().friction_model == "normal"


@pytest.mark.parametrize("model, plateau", [("constant", 0.1215), ("normal", 0.1495)])
def test_design_example_plateau_under_half_g_up(model, plateau):
    """The design example (theta_l = 5 deg, F_D = 550 N on 1 t: eq 10 gives 0.0997 g) under a
    vertical acceleration of +0.5 g: 0.1215 g with a preloaded damper, 0.1495 g with friction
    proportional to the normal force (the figures the vertical-excitation text gives, 4 digits)."""
    d = srbdesign.size(0.5, 0.12, theta_l=5.0, friction=550.0, friction_model=model, vertical_factor=0.5)
    v = d.extra["vertical_factor"]
    assert abs(v["nominal_constant_acceleration_g"] - 0.0997) <= 5e-5  # printed to 4 digits
    assert abs(v["constant_acceleration_g"] - plateau) <= 5e-5


# --- batch configs ----------------------------------------------------------------------------

def test_batch_keys_are_checked(site):
    """``vertical``, ``vertical_scale``, ``vertical_factor`` and ``friction_model`` in a config:
    accepted where they apply, each problem reported by its key path (``run --check``)."""
    import yaml

    jobs = [{"name": "s", "kind": "size", "pga": 0.5, "target": 0.12, "vertical_factor": 0.2,
             "friction_model": "normal"},
            {"name": "v", "kind": "verify", "design": "s", "records": ["FF-7"], "vertical": True},
            {"name": "a", "kind": "analyze", "record": "FF-7", "vertical": "FF-7-up", "vertical_scale": 0.5},
            {"name": "bad1", "kind": "verify", "design": "s", "records": ["FF-8"], "vertical_scale": 2},
            {"name": "bad2", "kind": "verify", "design": "s", "records": ["FF-9"], "vertical": True},
            {"name": "bad3", "kind": "size", "pga": 0.5, "target": 0.12, "friction_model": "viscous"}]
    cfg = site / "v.yaml"
    cfg.write_text(yaml.safe_dump({"name": "v", "defaults": {"records_dir": "peer"}, "jobs": jobs}))
    r = invoke("run", cfg, "--check")
    assert r.exit_code == 1
    err = r.stderr
    assert "jobs[3].vertical_scale" in err and "jobs[4].vertical" in err and "dt = 0.02 s" in err
    assert "jobs[5].friction_model" in err
    assert not any(f"jobs[{i}]" in err for i in range(3)), err


def test_a_design_file_keeps_the_friction_model_and_the_vertical_block(tmp_path, site):
    """size --friction-model normal --vertical-factor 0.2 --out f: the file reads back (its
    vertical block a known key), verify --design f checks the normal-friction bearing."""
    f = tmp_path / "d.yaml"
    r = invoke("size", "--pga", 0.5, "--target", 0.12, "--friction-model", "normal", "--vertical-factor", 0.2,
               "--out", f)
    assert r.exit_code == 0, r.output
    d = srbdesign.load_design(f)
    assert d.bearing.friction_model == "normal" and d.extra["vertical_factor"]["factor"] == 0.2
    r = invoke("verify", "--design", f, "--records", "FF-7", "--records-dir", site / "peer", "--json")
    assert r.exit_code in (0, 1) and json.loads(r.stdout)["bearing"]["friction_model"] == "normal"


def test_histories_figure_gains_the_normal_force_panel(tmp_path, monkeypatch):
    """With a vertical the response-history figure has a third panel, g_eff/g with 1 and 0
    (lift-off) marked; without one it keeps its two panels."""
    from srbdesign.report import figures

    seen = []
    real = figures.save
    monkeypatch.setattr(figures, "save", lambda fig, path, force=False: (seen.append(len(fig.axes)), real(fig, path, force=force))[1])
    t = np.arange(50) * 0.01
    curve = [("ARI", t, np.sin(t), 0.01 * np.sin(t), "C0")]
    rec = Record("H", 0.01, np.sin(t))
    v, _ = with_vertical(rec, Record("H-up", 0.01, np.full(50, -0.3)))
    ratio = figures.geff_history(v)[1]
    assert np.array_equal(ratio, (G + v.vertical.acceleration_mps2) / G)
    figures.plot_histories(tmp_path / "a.png", "t", curve, geff=figures.geff_history(v))
    figures.plot_histories(tmp_path / "b.png", "t", curve, geff=figures.geff_history(rec))
    assert seen == [3, 2] and (tmp_path / "a.png").is_file()


def test_a_set_runs_the_records_that_have_a_vertical(tmp_path):
    """``far-field --vertical``: records without an ``X-up`` file are left out with a warning and
    listed as missing (as a set runs the records that are there); a named ID without one is an
    error (test_a_missing_up_file_names_both_directories)."""
    peer, vert = tmp_path / "peer", tmp_path / "vertical"
    peer.mkdir()
    vert.mkdir()
    (peer / "FF-7_SYNTH.AT2").write_text(at2_text(_motion(1, 300)))
    (peer / "FF-10_SYNTH.AT2").write_text(at2_text(_motion(2, 300)))
    (vert / "FF-7-up_SYNTH.AT2").write_text(at2_text(_up(300)))
    motions, notes, missing = resolve_motions(["far-field"], peer, vertical=True)
    assert [m.name for m in motions] == ["FF-7"] and "FF-10" in missing
    assert any("left out of the suite" in n and "FF-10" in n for n in notes)
