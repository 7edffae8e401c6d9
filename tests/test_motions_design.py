"""Ground motions as engineers prepare them, in the design layer: target-spectrum scaling of records, floor records, text records
in the record look-up, target-spectrum files."""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core.scaling import design_spectrum
from srbdesign.core.spectrum import response_spectrum, sdof_absolute_acceleration
from srbdesign.design import (
    design_target,
    floor_record,
    modes_from,
    parse_band,
    parse_design_spectrum,
    parse_modes,
    points_target,
    prepare_pairs,
    prepare_records,
    scale_pairs,
    scale_records,
)
from srbdesign.errors import InputError, ParameterError, RecordFormatError
from srbdesign.io.lookup import read_record, resolve_records
from srbdesign.io.record import Record
from srbdesign.io.target_spectrum import read_target_spectrum
from srbdesign.io.text_record import TextOptions
from srbdesign.io.yaml_record import write_yaml_record
from srbdesign.units import G


def _noise(seed: int, n: int = 1500, dt: float = 0.01) -> Record:
    # band-limited random records: smooth enough spectra, different shapes per seed
    rng = np.random.default_rng(seed)
    a = np.convolve(rng.standard_normal(n), np.hanning(9), mode="same") * 0.1
    return Record(name=f"R{seed}", dt_s=dt, acceleration_g=a * np.hanning(n))


@pytest.mark.parametrize("method", ["individual", "suite"])
def test_scaled_mean_touches_the_design_spectrum_from_above(method):
    # the ASCE 7-16 16.2.3 rule, checked with spectra recomputed independently from the scaled records
    # and the ASCE 7-16 shape evaluated here: mean >= target in the band, = somewhere (1e-9:
    # the same spectra, the factors only rescale them; round-off)
    records = [_noise(s) for s in (1, 2, 3)]
    target = design_target(1.0, 0.6)
    sc = scale_records(records, target, (0.5, 3.0), method=method)
    scaled = sc.apply(records)
    T = np.asarray(sc.periods_s)
    assert T.size >= 100 and T[0] == 0.5 and T[-1] == 3.0 and 0.6 in T  # TS = SD1/SDS kept
    mean = np.mean([response_spectrum(r.acceleration_mps2, r.dt_s, T, 0.05).psa for r in scaled], axis=0)
    ratio = mean / design_spectrum(T, 1.0, 0.6)
    assert ratio.min() == pytest.approx(1.0, abs=1e-9) and sc.min_mean_ratio == pytest.approx(1.0, abs=1e-12)
    assert [r.metadata["scale_factor"] for r in scaled] == [sc.factors[r.name] for r in records]
    if method == "suite":
        assert len(set(round(f, 12) for f in sc.factors.values())) == 1
    doc = sc.to_dict()
    assert doc["method"] == method and doc["band_s"] == [0.5, 3.0] and set(doc["factors"]) == {"R1", "R2", "R3"}
    assert len(doc["periods_s"]) == len(doc["target_sa_g"]) == len(doc["mean_sa_g"])


def test_max_scale_warns_or_refuses():
    records = [_noise(1)]
    big = design_target(50.0, 30.0)  # factors of hundreds
    sc = scale_records(records, big, (0.5, 3.0))
    assert sc.factors["R1"] > 4 and "above 4" in sc.warnings[0]
    with pytest.raises(InputError, match="--max-scale-error: scale factors above 4"):
        scale_records(records, big, (0.5, 3.0), max_scale_error=True)


def test_pairs_get_one_factor_on_rotd100():
    # a pair whose second component is zero has RotD100 = the first's PSA: its factor is then
    # the single record's (1e-12: same spectra)
    a = _noise(4)
    zero = Record(name="z", dt_s=a.dt_s, acceleration_g=np.zeros(a.npts))
    target = design_target(1.0, 0.6)
    pair = scale_pairs({"P": (a, zero)}, target, (0.5, 3.0))
    single = scale_records([a], target, (0.5, 3.0))
    assert pair.factors["P"] == pytest.approx(single.factors["R4"], rel=1e-12)
    assert pair.to_dict()["spectrum"] == "RotD100 per pair"


def test_prepare_pairs_scales_both_components_by_the_pair_factor():
    # components of different length (as three shared pairs): the RotD100 is the zero-padded
    # pair's, as in the verification; the factor multiplies both components and an earlier
    # scale factor in the metadata (exact: one multiplication each)
    from srbdesign.core.spectrum import rotd100
    from srbdesign.io.pairs import RecordPair

    a, b = _noise(5), _noise(6, n=1490)
    b = Record(name=b.name, dt_s=b.dt_s, acceleration_g=b.acceleration_g, metadata={"scale_factor": 2.0})
    target = design_target(1.0, 0.6)
    prepared = prepare_pairs([RecordPair(a, b)], target=target, band=(0.5, 3.0))
    f = prepared.scaling.factors["R5+R6"]
    first, second = prepared.pairs[0].first, prepared.pairs[0].second
    assert np.array_equal(first.acceleration_g, a.acceleration_g * f)
    assert np.array_equal(second.acceleration_g, b.acceleration_g * f)
    assert first.metadata["scale_factor"] == f and second.metadata["scale_factor"] == 2.0 * f
    T = np.asarray(prepared.scaling.periods_s)
    padded = np.concatenate([b.acceleration_mps2, np.zeros(10)])
    expected = f * rotd100(a.acceleration_mps2, padded, a.dt_s, T, 0.05) / G
    assert np.allclose(prepared.scaling.spectra_g["R5+R6"], expected, rtol=1e-13, atol=0)
    assert prepare_pairs([RecordPair(a, b)]).scaling is None
    with pytest.raises(InputError, match="needs both a target"):
        prepare_pairs([RecordPair(a, b)], target=target)


def test_target_files_csv_and_yaml(tmp_path):
    csv = tmp_path / "t.csv"
    csv.write_text("# damping: 0.02\nperiod_s, sa_g\n0.1, 0.5\n1.0, 1.0\n4.0, 0.25\n")
    yml = tmp_path / "t.yaml"
    yml.write_text("periods_s: [0.1, 1.0, 4.0]\nsa_g: [0.5, 1.0, 0.25]\n")
    a, b = read_target_spectrum(csv), read_target_spectrum(yml)
    assert a.damping == 0.02 and b.damping == 0.05 and a.periods_s == b.periods_s == (0.1, 1.0, 4.0)
    # log-log between the points: at T = 2 s, 1.0 (2/1)^(log(0.25)/log(4)) = 0.5 (round-off)
    assert points_target(a).sa_g(np.array([2.0]))[0] == pytest.approx(0.5, rel=1e-12)
    bad = tmp_path / "bad.csv"
    bad.write_text("0.1, 0.5\n0.05, 1.0\n")
    with pytest.raises(RecordFormatError, match=r"bad.csv:2: period 0.05 s after 0.1 s"):
        read_target_spectrum(bad)
    with pytest.raises(ParameterError, match="periods within the target"):
        scale_records([_noise(1)], points_target(a), (0.05, 3.0))


def test_option_texts():
    assert parse_band("0.5:3") == (0.5, 3.0)
    assert parse_design_spectrum("1.0,0.6").design == (1.0, 0.6, 8.0)
    assert [m.period for m in parse_modes("0.5:0.05:1.3,0.2:0.02:-0.4")] == [0.5, 0.2]
    for bad, fn in (("3:0.5", parse_band), ("1.0", parse_design_spectrum), ("0.5:0.05", parse_modes)):
        with pytest.raises(ParameterError):
            fn(bad)
    with pytest.raises(InputError, match="needs both a target"):
        prepare_records([_noise(1)], target=design_target(1.0, 0.6))


def test_floor_record_is_the_exact_sdof_absolute_acceleration(tmp_path):
    # one mode, G = 1: the floor history is the oscillator's absolute acceleration (the same
    # exact recurrence; round-off), written and read back as a YAML record (g, same dt)
    rec = _noise(5)
    fl = floor_record(rec, modes_from(period=0.5, damping=0.05))
    exact = sdof_absolute_acceleration(rec.acceleration_mps2, rec.dt_s, 0.5, 0.05) / G
    assert fl.dt_s == rec.dt_s and np.max(np.abs(fl.acceleration_g - exact)) < 1e-12 * fl.pga_g
    path = tmp_path / "FF-7_floor.yaml"
    write_yaml_record(fl, path)
    back = read_record(path)
    assert back.name == "R5-floor" and back.metadata["derived_from"] == "R5" and "table_pga_g" not in back.metadata
    assert np.max(np.abs(back.acceleration_g - fl.acceleration_g)) < 1e-15
    assert back.metadata["modes"] == "0.5:0.05:1"


def test_text_records_in_the_lookup(tmp_path):
    # a gal column with a time column reads as the same record in g (1e-15 g: a multiplication
    # and a division by G * 100 in floating point)
    rec = _noise(6, n=50)
    f = tmp_path / "r.csv"
    f.write_text("t,acc\n" + "".join(f"{i * 0.01:.4f},{float(v * G * 100)!r}\n" for i, v in enumerate(rec.acceleration_g)))
    opts = TextOptions(column="acc", time_column=1, units="gal")
    rs = resolve_records([str(f)], text_options=opts)
    assert np.max(np.abs(rs.records[0].acceleration_g - rec.acceleration_g)) < 1e-15
    assert math.isclose(rs.records[0].dt_s, 0.01, rel_tol=1e-12)
    with pytest.raises(RecordFormatError, match="needs --dt"):
        resolve_records([str(f)])


def test_batch_floor_block_turns_every_record_into_its_floor_motion(tmp_path):
    # a verify job's floor: block applies core.floor to each record (the same function as
    # records floor: identical arrays); its problems are listed with their key paths
    from records_fixtures import EXAMPLES
    from srbdesign.errors import ConfigError
    from srbdesign.study.runner import load_config

    pulse = EXAMPLES / "pulse.yaml"
    cfg_path = tmp_path / "study.yaml"
    cfg_path.write_text(f"jobs:\n  - {{name: v, kind: verify, records: [{pulse}], beta: 0.1, target: 1,"
                        " floor: {period: 0.5, damping: 0.05}}\n")
    job = load_config(cfg_path).jobs[0]
    expected = floor_record(read_record(pulse), modes_from(period=0.5, damping=0.05))
    assert [r.name for r in job.records] == ["pulse-floor"]
    assert np.array_equal(job.records[0].acceleration_g, expected.acceleration_g)
    cfg_path.write_text(f"jobs:\n  - {{name: v, kind: verify, records: [{pulse}], beta: 0.1, target: 1,"
                        " floor: {period: -1, dampin: 0.05}}\n")
    with pytest.raises(ConfigError) as info:
        load_config(cfg_path)
    text = str(info.value)
    assert "jobs[0].floor.period" in text and "jobs[0].floor.dampin" in text


def test_floor_record_above_20_g_is_refused():
    # review: a floor record is checked like every record (core.excitation.MAX_ACCEL = 20 g):
    # a 1 g sine at the mode's period, 2 % damping and G = 10 amplifies to ~ G / (2 zeta) >> 20 g
    t = np.arange(3000) * 0.01
    ground = Record(name="sine", dt_s=0.01, acceleration_g=np.sin(2 * np.pi * t / 0.5))
    with pytest.raises(ParameterError, match=r"floor motion of sine \(0.5:0.02:10\) = 'PGA .* g': expected a "
                                             r"floor record of at most 20 g"):
        floor_record(ground, parse_modes("0.5:0.02:10"))


def test_floor_errors_name_the_keys_of_the_block():
    # review: "--floor-period" / "either --modes or --period" named options that batch configs and
    # records floor do not have; the CLI names its options, a block its key paths
    from srbdesign.design.floor_records import modes_from_block
    with pytest.raises(ParameterError, match=r"^--damping = 5.0"):
        modes_from(0.5, 5.0)
    with pytest.raises(ParameterError, match=r"either jobs\[0\].floor.modes or jobs\[0\].floor.period"):
        modes_from_block({"period": 0.5, "modes": "0.5:0.05:1"}, "jobs[0].floor")
    with pytest.raises(ParameterError, match=r"^jobs\[0\].floor.period = None: expected a building period"):
        modes_from_block({"damping": 0.05}, "jobs[0].floor")
