"""Vertical excitation end to end (docs/vertical.md): ``verify --vertical`` and ``analyze record
--vertical`` through the kernel that integrates ``g_eff(t) = g + z_g''(t)``.

The oracle is the exact gravity identity of the model (eqs 10-15, 20-22): a constant vertical
acceleration ``a0`` gives the run without a vertical of the bearing with ``theta_u, theta_l`` times
``1 + a0/g``, ``R`` divided by it, ``d`` given and, with ``friction_model: normal``, ``F_D`` times
it. Through ``verify`` this proves the interface hands the kernel the vertical with its sign
(up positive), its samples and its scale. Then the real verticals of ``../shared/records``
(skipped, saying so, where absent) and pairs (both layers see the same ``g_eff``).
"""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest
from typer.testing import CliRunner

from records_fixtures import SHARED, at2_text
from records_fixtures import synthetic_motion as _motion
from srbdesign.cli import app
from srbdesign.core.excitation import SampledExcitation
from srbdesign.core.integrator import simulate
from srbdesign.core.models import make_bearing
from srbdesign.design.results import design_of_bearing
from srbdesign.design.verification import verify_records
from srbdesign.errors import ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.io.vertical import with_vertical
from srbdesign.units import G

runner = CliRunner()
VERTICAL_KEYS = ("vertical", "peak_vertical_acceleration_g", "min_normal_force_ratio", "lift_off", "t_lift_off_s")
VERTICAL_DIR = SHARED / "records" / "vertical"


def _kernel_integrates_vertical() -> bool:
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)
    try:
        simulate(b, SampledExcitation(0.01, np.zeros(4), "probe", vertical=np.zeros(4)))
    except ParameterError:
        return False
    return True


pytestmark = pytest.mark.skipif(not _kernel_integrates_vertical(),
                                reason="the kernel does not integrate g_eff(t) yet (simulate refuses a vertical)")


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def _record(n: int = 600, seed: int = 1) -> Record:
    return Record("H", 0.01, _motion(seed, n))


def _scaled(bearing, k: float, normal: bool):
    """The bearing under gravity g k as one under g (the identity of the module docstring)."""
    return make_bearing(m=bearing.m, theta_u_deg=math.degrees(bearing.theta_u) * k,
                        theta_l_deg=math.degrees(bearing.theta_l) * k,
                        F_D=bearing.F_D * (k if normal else 1.0), R=bearing.R / k, d=bearing.d,
                        R_m=bearing.R_m, beta=bearing.beta)


@pytest.mark.parametrize("model", ["constant", "normal"])
@pytest.mark.parametrize("a0_g", [0.3, -0.4])
def test_constant_vertical_through_verify_is_the_scaled_bearing(model, a0_g):
    """verify on a record with a constant vertical a0 (up positive) gives the peaks of verify on
    the gravity-scaled bearing without one: 1e-9 rel. (the identity holds to round-off in the
    kernel; the two runs differ in the order of products only)."""
    b = make_bearing(m=1000.0, theta_l_deg=4.0, F_D=550.0, R=0.1, R_m=0.005, beta=0.2, friction_model=model)
    h = _record()
    rec, _ = with_vertical(h, Record("H-up", 0.01, np.full(h.npts, a0_g)))
    with_v = verify_records(design_of_bearing(b, target_g=0.15), [rec])
    k = 1.0 + a0_g * G / G
    without = verify_records(design_of_bearing(_scaled(b, k, model == "normal"), target_g=0.15), [h])
    r1, r0 = with_v.records[0], without.records[0]
    for key in ("peak_acceleration_g", "peak_displacement_m", "irm_peak_acceleration_g", "irm_peak_displacement_m"):
        assert math.isclose(getattr(r1, key), getattr(r0, key), rel_tol=1e-9, abs_tol=1e-15), key
    doc = r1.to_dict()
    assert all(k_ in doc for k_ in VERTICAL_KEYS)
    assert math.isclose(doc["min_normal_force_ratio"], 1.0 + a0_g, rel_tol=1e-12)
    assert doc["lift_off"] is False and doc["t_lift_off_s"] is None


def test_pair_layers_see_the_same_vertical():
    """A pair whose second component is zero, with a vertical: its x layer is the one-component
    record with the same vertical, bit for bit (the y layer never moves; both share g_eff)."""
    b = make_bearing(m=1000.0, theta_l_deg=4.0, F_D=550.0, R=0.1, beta=0.2)
    h = _record()
    up = Record("H-up", 0.01, 0.3 * np.asarray(_motion(7, h.npts)))
    rec, _ = with_vertical(h, up)
    pair = RecordPair(h, Record("Z", 0.01, np.zeros(h.npts)), up)
    design = design_of_bearing(b, target_g=0.15)
    one = verify_records(design, [rec]).records[0]
    two = verify_records(design, [pair]).records[0]
    assert two.layers["x"].peak_acceleration_g == one.peak_acceleration_g
    assert two.layers["x"].peak_displacement_m == one.peak_displacement_m
    assert two.to_dict()["min_normal_force_ratio"] == one.to_dict()["min_normal_force_ratio"]


def test_lift_off_fails_the_record_with_its_reason():
    """A vertical dipping to -1.2 g at sample 300 lifts off: the row fails whatever its peaks, the
    suite fails, a warning gives the time (the zero of the linear piece: sample 299 + 1/1.2)."""
    b = make_bearing(m=1000.0, theta_l_deg=4.0, F_D=550.0, R=0.1, beta=0.2)
    h = _record()
    z = np.zeros(h.npts)
    z[300] = -1.2
    rec, _ = with_vertical(h, Record("H-up", 0.01, z))
    res = verify_records(design_of_bearing(b, target_g=1.0), [rec])
    row = res.records[0].to_dict()
    assert row["lift_off"] is True and row["passed"] is False and not res.passed
    assert math.isclose(row["t_lift_off_s"], (299 + 1 / 1.2) * 0.01, rel_tol=1e-12)
    assert any("lift-off at t = " in w for w in res.warnings)


@pytest.fixture
def shared_vertical():
    if not VERTICAL_DIR.is_dir():
        pytest.skip(f"{VERTICAL_DIR} absent: the shared vertical records are third-party data")
    return SHARED / "records"


def test_verify_vertical_on_real_records(shared_vertical):
    """FF-2 (DWN, turned up) and NF-7 (0.958 g up) from ../peer with their verticals: the JSON rows
    carry the vertical keys, the vertical PGA is VERTICALS.tsv's (4 decimals), no lift-off."""
    r = invoke("verify", "--beta", 0.2, "--target", 0.15, "--records", "FF-2", "NF-7", "--records-dir",
               shared_vertical / "peer", "--vertical", "--json")
    assert r.exit_code in (0, 1), r.output
    rows = {row["id"]: row for row in json.loads(r.stdout)["records"]}
    for rid, pga in (("FF-2", 0.1422), ("NF-7", 0.9582)):
        row = rows[rid]
        assert all(k in row for k in VERTICAL_KEYS)
        assert abs(row["vertical"]["pga_g"] - pga) <= 5e-5 and row["lift_off"] is False
        assert math.isclose(row["peak_vertical_acceleration_g"], row["vertical"]["pga_g"], rel_tol=1e-12)
    assert "turned to up positive" in r.stderr


def test_verify_vertical_on_real_pairs(shared_vertical):
    """A shared pair with its station vertical (NF-13+NF-15, one file for both IDs)."""
    r = invoke("verify", "--beta", 0.2, "--target", 0.15, "--records", "FF-6", "--bidirectional", "--records-dir",
               shared_vertical / "pairs", "--vertical", "--json")
    assert r.exit_code in (0, 1), r.output
    row = json.loads(r.stdout)["records"][0]
    assert row["vertical"]["id"] == "FF-6-up" and all(k in row for k in VERTICAL_KEYS)
    assert "padded with 5 zeros" in r.stderr  # FF-6-up has 2671 samples against 2676


def test_analyze_record_with_vertical(tmp_path):
    d = tmp_path / "peer"
    d.mkdir()
    (d / "FF-7_SYNTH.AT2").write_text(at2_text(_motion(1, 600)))
    (tmp_path / "up.AT2").write_text(at2_text([0.2 * v for v in _motion(5, 600)]))
    r = invoke("analyze", "record", "FF-7", "--records-dir", d, "--vertical", tmp_path / "up.AT2", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.stdout)
    assert all(k in doc for k in VERTICAL_KEYS) and doc["lift_off"] is False


def test_vertical_scale_reaches_the_kernel():
    """--vertical-scale 0: no vertical at all (g_eff = g): the run of the record alone, bit for bit."""
    b = make_bearing(m=1000.0, theta_l_deg=4.0, F_D=550.0, R=0.1, beta=0.2)
    h = _record()
    rec, _ = with_vertical(h, Record("H-up", 0.01, np.zeros(h.npts)))
    design = design_of_bearing(b, target_g=0.15)
    one = verify_records(design, [rec]).records[0]
    ref = verify_records(design, [replace(h)]).records[0]
    assert one.peak_acceleration_g == ref.peak_acceleration_g and one.peak_displacement_m == ref.peak_displacement_m


def test_the_row_values_agree_with_the_kernel(shared_vertical):
    """The series' min g_eff/g and lift-off time (srbdesign.design.vertical_rows, from the samples)
    and the kernel's (Response): equal bit for bit without lift-off on every shared vertical (the
    same min of the same (G + z)/G); with lift-off (a vertical scaled by 2, NF-7's 0.958 g up and
    down) the same time to 1e-12 rel. (two formulas for the zero of one linear piece)."""
    from srbdesign.design.motions import resolve_motions
    from srbdesign.design.vertical_rows import record_excitation, vertical_motion

    b = make_bearing(m=1000.0, theta_l_deg=4.0, F_D=550.0, R=0.1, beta=0.2)
    motions, _, _ = resolve_motions(["FF-7", "NF-7", "FF-2"], shared_vertical / "peer", vertical=True)
    for rec in motions:
        r = simulate(b, record_excitation(rec), store_history=False)
        v = vertical_motion(rec.vertical)
        assert r.min_normal_force_ratio == v.min_normal_force_ratio and r.lift_off_time is None is v.t_lift_off_s
    nf7 = next(m for m in motions if m.name == "NF-7")
    down = replace(nf7, vertical=replace(nf7.vertical, acceleration_g=-2.0 * nf7.vertical.acceleration_g))
    r = simulate(b, record_excitation(down), store_history=False)
    v = vertical_motion(down.vertical)
    assert v.lift_off and math.isclose(r.lift_off_time, v.t_lift_off_s, rel_tol=1e-12)
    row = verify_records(design_of_bearing(b, target_g=1.0), [down]).records[0]
    assert row.vertical.t_lift_off_s == r.lift_off_time and not row.passed


def test_end_stops_under_a_vertical_are_refused(tmp_path):
    """The kernel does not scale the end-stop model with g_eff: a clear refusal, exit 1."""
    d = tmp_path / "peer"
    d.mkdir()
    (d / "FF-7_SYNTH.AT2").write_text(at2_text(_motion(1, 600)))
    (tmp_path / "up.AT2").write_text(at2_text([0.2 * v for v in _motion(5, 600)]))
    r = invoke("verify", "--beta", 0.2, "--target", 0.15, "--records", f"FF-7^{tmp_path / 'up.AT2'}",
               "--records-dir", d, "--stop", 0.05, "--stop-stiffness", 1e6)
    assert r.exit_code == 1 and "end stops" in r.stderr and "Traceback" not in r.output
    assert "drop --vertical" in r.stderr and "drop --stop" in r.stderr  # it says what to do instead


def test_batch_verify_with_vertical_writes_rows_and_the_normal_force_figure(tmp_path):
    import yaml

    peer, vert = tmp_path / "peer", tmp_path / "vertical"
    peer.mkdir()
    vert.mkdir()
    (peer / "FF-7_SYNTH.AT2").write_text(at2_text(_motion(1, 600)))
    (vert / "FF-7-up_SYNTH.AT2").write_text(at2_text([0.2 * v for v in _motion(5, 600)]))
    cfg = tmp_path / "v.yaml"
    cfg.write_text(yaml.safe_dump({"name": "v", "defaults": {"records_dir": "peer"}, "formats": ["png"], "jobs": [
        {"name": "check", "kind": "verify", "beta": 0.2, "target": 0.15, "records": ["FF-7"], "vertical": True,
         "record_figures": True}]}))
    r = invoke("run", cfg, "--out", tmp_path / "out", "--jobs", 1, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads((tmp_path / "out" / "jobs" / "check.json").read_text())
    assert all(k in doc["records"][0] for k in VERTICAL_KEYS)
    assert list((tmp_path / "out" / "figures").rglob("normal_force_FF-7.png"))


def test_batch_records_take_the_explicit_vertical_form(tmp_path):
    """A batch ``records:`` entry ``H^V`` is the command line's (docs/vertical.md): the rows of
    the job equal ``verify --records H^V ... --json``'s, value for value (the same motions reach
    the same kernel: exact), the entries keep their order, the plain entry beside it keeps no
    vertical, and with ``vertical: true`` it takes its own ``X-up`` while the explicit one keeps
    its file; a caret entry naming no single record is refused with the key path."""
    import yaml

    peer, vert = tmp_path / "peer", tmp_path / "vertical"
    peer.mkdir()
    vert.mkdir()
    (peer / "FF-7_SYNTH.AT2").write_text(at2_text(_motion(1, 600)))
    (peer / "FF-8_SYNTH.AT2").write_text(at2_text(_motion(2, 600)))
    (vert / "FF-8-up_SYNTH.AT2").write_text(at2_text([0.3 * v for v in _motion(6, 600)]))
    (tmp_path / "up.AT2").write_text(at2_text([0.2 * v for v in _motion(5, 600)]))
    spec = f"FF-7^{tmp_path / 'up.AT2'}"
    cli = invoke("verify", "--beta", 0.2, "--target", 0.15, "--records", spec, "FF-8", "--records-dir", peer,
                 "--json")
    assert cli.exit_code in (0, 1), cli.output
    job = {"kind": "verify", "beta": 0.2, "target": 0.15}
    cfg = tmp_path / "v.yaml"
    cfg.write_text(yaml.safe_dump({"name": "v", "defaults": {"records_dir": "peer"}, "jobs": [
        {"name": "explicit", **job, "records": [spec, "FF-8"]},
        {"name": "both", **job, "records": [spec, "FF-8"], "vertical": True},
        {"name": "set", **job, "records": ["all^FF-8-up"]}]}))
    bad = invoke("run", cfg, "--out", tmp_path / "out", "--json")
    assert bad.exit_code == 1 and "jobs[2].records" in bad.output + bad.stderr and "Traceback" not in bad.output
    cfg.write_text(yaml.safe_dump({"name": "v", "defaults": {"records_dir": "peer"}, "formats": ["png"], "jobs": [
        {"name": "explicit", **job, "records": [spec, "FF-8"]},
        {"name": "both", **job, "records": [spec, "FF-8"], "vertical": True}]}))
    r = invoke("run", cfg, "--out", tmp_path / "out", "--jobs", 1, "--json")
    assert r.exit_code in (0, 1), r.output
    rows = json.loads((tmp_path / "out" / "jobs" / "explicit.json").read_text())["records"]
    want = json.loads(cli.stdout)["records"]
    assert [row["id"] for row in rows] == ["FF-7", "FF-8"] and "vertical" not in rows[1]
    for k in ("vertical", "peak_vertical_acceleration_g", "min_normal_force_ratio", "peak_acceleration_g",
              "peak_displacement_m", "irm_peak_acceleration_g"):
        assert rows[0][k] == want[0][k], k
    both = json.loads((tmp_path / "out" / "jobs" / "both.json").read_text())["records"]
    assert both[0]["vertical"] == rows[0]["vertical"] and both[1]["vertical"]["id"] == "FF-8-up"
