"""Platform spectra in the verification (per record, per suite), the AC156 required spectrum,
the qualification check and their interface (API, CLI, batch keys)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import srbdesign
from srbdesign.cli import app
from srbdesign.core import SampledExcitation, simulate
from srbdesign.core.platform_spectrum import history_spectrum
from srbdesign.design import platform as pf
from srbdesign.units import G

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
PULSE = REPO / "records" / "examples" / "pulse.yaml"  # the project's own synthetic record
BEARING = ["--beta", "0.2", "--target", "0.1"]


def invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


# --- AC156 (ICC-ES AC156 Section 6.5.1) -------------------------------------------------------

@pytest.mark.parametrize("S_DS, zh, flx, rig", [
    (1.0, 0.0, 1.0, 0.4),    # at grade: S_DS and 0.4 S_DS
    (1.0, 0.2, 1.4, 0.56),   # (1 + 2 z/h) = 1.4
    (1.0, 0.5, 1.6, 0.8),    # A_FLX-H capped at 1.6 S_DS
    (0.8, 1.0, 1.28, 0.96),  # roof: both capped (1.6 S_DS, 1.2 S_DS)
])
def test_ac156_plateaus_and_shape(S_DS, zh, flx, rig):
    f = np.array([1.0, 1.3, 5.0, 8.3, math.sqrt(8.3 * 33.3), 33.3, 50.0])
    sa = pf.ac156_sa_g(f, S_DS, zh)
    assert pf.ac156_plateaus(S_DS, zh) == pytest.approx((flx, rig), rel=1e-12)
    assert math.isnan(sa[0])  # below 1.3 Hz the standard gives no ordinate
    assert sa[1:4] == pytest.approx([flx] * 3, rel=1e-12)
    assert sa[4] == pytest.approx(math.sqrt(flx * rig), rel=1e-12)  # log-log straight line
    assert sa[5:] == pytest.approx([rig] * 2, rel=1e-12)


def test_ac156_input_is_checked():
    from srbdesign.errors import ParameterError

    with pytest.raises(ParameterError, match="z/h"):
        pf.ac156_required(1.0, 1.5)
    with pytest.raises(ParameterError, match="S_DS"):
        pf.parse_ac156("0,0.5")
    with pytest.raises(ParameterError, match="S_DS,z/h"):
        pf.parse_ac156("1.0")


def test_required_spectrum_file_by_frequency(tmp_path):
    # a header naming a frequency [Hz]: T = 1 / f, the points reversed; log-log in between
    path = tmp_path / "rrs.csv"
    path.write_text("frequency_hz, sa_g\n1.0, 0.5\n10.0, 2.0\n40.0, 1.0\n")
    req = pf.required_from_file(path)
    assert req.points[0] == pytest.approx((1 / 40, 0.1, 1.0))
    sa = req.sa_g(np.array([0.1, 1.0, math.sqrt(0.1), 2.0]))
    assert sa[:3] == pytest.approx([2.0, 0.5, 1.0], rel=1e-12) and math.isnan(sa[3])
    path.write_text("frequency_hz, sa_g\n10.0, 0.5\n1.0, 2.0\n")
    from srbdesign.errors import RecordFormatError

    with pytest.raises(RecordFormatError, match="expected increasing frequencies"):
        pf.required_from_file(path)


# --- the verification -------------------------------------------------------------------------

@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4)


@pytest.fixture(scope="module")
def pulse():
    return srbdesign.read_record(PULSE)


def test_verify_rows_and_suite_spectra(design, pulse):
    # each row is the exact filter of its own runs' rows; the suite block their mean and max
    small = pulse.scaled_to_pga(0.2)
    options = pf.SpectrumOptions(n_periods=30)
    v = srbdesign.verify(design, [pulse, small], platform_spectrum=options)
    bearing = design.model()
    for row, rec in zip(v.records, (pulse, small)):
        exc = SampledExcitation(rec.dt_s, rec.acceleration_mps2, rec.name)
        for key, b in (("ari", bearing), ("irm", bearing.with_beta(0.0))):
            r = simulate(b, exc)
            s = history_spectrum(r.t, r.a_abs, options.periods, 0.05)
            assert np.array_equal(getattr(row.platform_spectrum, f"{key}_sa_g"), tuple((s.sa / G).tolist()))
            assert np.array_equal(getattr(row.platform_spectrum, f"{key}_psa_g"), tuple((s.psa / G).tolist()))
    doc = v.to_dict()
    block = doc["platform_spectrum"]
    rows = [r["platform_spectrum"] for r in doc["records"]]
    for key in pf.KEYS:
        assert block[f"mean_{key}"] == pytest.approx(np.mean([r[key] for r in rows], axis=0), rel=1e-15)
        assert block[f"max_{key}"] == pytest.approx(np.max([r[key] for r in rows], axis=0), rel=0)
    assert set(rows[0]) == {"periods_s", "damping", "ari_psa_g", "irm_psa_g", "ari_sa_g", "irm_sa_g"}
    assert "required_spectrum" not in block and len(block["periods_s"]) == 30


def test_without_the_option_nothing_changes(design, pulse):
    doc = srbdesign.verify(design, [pulse]).to_dict()
    assert "platform_spectrum" not in doc and "platform_spectrum" not in doc["records"][0]
    assert all(r["check"] != "platform spectrum" for r in doc["design_checks"])


def test_required_spectrum_ratio_and_check(design, pulse, tmp_path):
    # demand = ARI SA by the suite rule (one record: max); ratio = demand / required per period;
    # a required spectrum of 0.01 g everywhere is exceeded: the check and the design fail
    low = tmp_path / "low.csv"
    low.write_text("period_s, sa_g\n0.01, 0.01\n5.0, 0.01\n")
    v = srbdesign.verify(design, [pulse], required_spectrum=pf.required_from_file(low))
    block = v.to_dict()["platform_spectrum"]
    demand = np.asarray(block["max_ari_sa_g"])
    assert block["spectrum_ratio"] == pytest.approx(demand / 0.01, rel=1e-12)
    assert block["spectrum_ratio_max"] == pytest.approx(demand.max() / 0.01, rel=1e-12)
    assert block["passed"] is False and v.passed is False
    row = [r for r in v.design_checks if r["check"] == "platform spectrum"][0]
    assert row["status"] == "fail" and row["value"] == block["spectrum_ratio_max"]
    high = srbdesign.verify(design, [pulse], required_spectrum=pf.ac156_required(2.0, 1.0))
    hb = high.to_dict()["platform_spectrum"]
    periods = np.asarray(hb["periods_s"])
    assert all(r is None for r, T in zip(hb["spectrum_ratio"], periods) if T > 1 / 1.3)  # no ordinate
    assert hb["passed"] is True and hb["required_spectrum"]["A_FLX_H_g"] == pytest.approx(3.2)


def test_required_spectrum_at_another_damping_is_refused(design, pulse, tmp_path):
    from srbdesign.errors import InputError

    path = tmp_path / "rrs.csv"
    path.write_text("# damping: 0.02\nperiod_s, sa_g\n0.01, 1\n5.0, 1\n")
    with pytest.raises(InputError, match="damping 0.02.*give --damping 0.02"):
        srbdesign.verify(design, [pulse], required_spectrum=pf.required_from_file(path))


# --- the command line -------------------------------------------------------------------------

def test_cli_verify_platform_spectrum_json_csv_and_plot(tmp_path):
    csv_path, plot = tmp_path / "ps.csv", tmp_path / "figs"
    plot.mkdir()
    r = invoke("verify", PULSE, *BEARING, "--platform-spectrum", "--n-periods", 12, "--t-max", 2.0,
               "--damping", 0.05, "--ac156", "1.0,0.25", "--spectrum-csv", csv_path, "--plot", plot, "--json")
    assert r.exit_code in (0, 1), r.output
    doc = json.loads(r.stdout)
    block = doc["platform_spectrum"]
    assert len(block["periods_s"]) == 12 and block["periods_s"][-1] == pytest.approx(2.0)
    assert {"mean_ari_psa_g", "max_irm_sa_g", "required_spectrum", "spectrum_ratio_max"} <= set(block)
    assert set(doc["records"][0]["platform_spectrum"]) >= {"periods_s", "ari_psa_g", "irm_psa_g", "ari_sa_g", "irm_sa_g"}
    lines = csv_path.read_text().splitlines()
    assert lines[0].startswith("# ") and lines[1].startswith("period_s,frequency_hz") and len(lines) == 14
    assert (plot / "platform_spectrum.png").is_file() and (plot / "pulse_platform_spectrum.png").is_file()


def test_cli_verify_spectrum_options_need_the_spectrum():
    r = invoke("verify", PULSE, *BEARING, "--damping", 0.02)
    assert r.exit_code == 1
    assert "--damping: options of the platform spectrum; add --platform-spectrum" in r.stderr
    r = invoke("verify", PULSE, *BEARING, "--ac156", "1,0.5", "--required-spectrum", PULSE)
    assert r.exit_code == 1 and "exclude each other" in r.stderr


def test_cli_analyze_record_platform_spectrum():
    r = invoke("analyze", "record", PULSE, "--beta", 0.2, "--platform-spectrum", "--n-periods", 5, "--json")
    assert r.exit_code == 0, r.output
    block = json.loads(r.stdout)["platform_spectrum"]
    assert set(block) == {"periods_s", "damping", "ari_psa_g", "irm_psa_g", "ari_sa_g", "irm_sa_g"}
    assert len(block["ari_sa_g"]) == 5


# --- batch keys -------------------------------------------------------------------------------

def test_batch_keys_are_checked(tmp_path):
    from srbdesign.errors import ConfigError
    from srbdesign.study.config import load_config

    path = tmp_path / "c.yaml"
    path.write_text(f"""name: c
jobs:
  - name: v
    kind: verify
    records: [{PULSE}]
    beta: 0.2
    target: 0.1
    platform_spectrum: {{damping: 1.5, n_period: 3}}
    ac156: [1.0, 2.0]
""")
    with pytest.raises(ConfigError) as err:
        load_config(path)
    text = str(err.value)
    assert "jobs[0].platform_spectrum" in text and "jobs[0].ac156" in text
    path.write_text(path.read_text().replace("{damping: 1.5, n_period: 3}", "{n_periods: 7}")
                    .replace("[1.0, 2.0]", "'1.0,0.5'"))
    job = load_config(path).jobs[0]
    options, required = job.spectra
    assert options.n_periods == 7 and required.ac156 == (1.0, 0.5)


# --- record pairs -------------------------------------------------------------------------------

def test_pairs_per_layer_and_rotd100(design, pulse):
    # a pair of the pulse and its half: per layer the one-component spectra of each layer's
    # run, the pair's row and the suite the RotD100 of the two layers
    from dataclasses import replace

    from srbdesign.core.platform_spectrum import history_rotd100
    from srbdesign.io.pairs import RecordPair

    pair = RecordPair(pulse, replace(pulse.scaled_to_pga(pulse.pga_g / 2), name="pulse-half"))
    options = pf.SpectrumOptions(n_periods=8)
    v = srbdesign.design.verify_records(design, [pair], platform_spectrum=options, keep_histories=True,
                                        required_spectrum=pf.ac156_required(1.0, 0.5))
    worst = v.responses
    row = v.records[0]
    ari = simulate(design.model(), SampledExcitation(pulse.dt_s, pulse.acceleration_mps2, "x"))
    s = history_spectrum(ari.t, ari.a_abs, options.periods)
    assert np.array_equal(row.layers["x"].platform_spectrum.ari_sa_g, tuple((s.sa / G).tolist()))
    w = worst[pair.id]
    psa, sa = history_rotd100(w.ari.x.t, w.ari.x.a_abs, w.ari.y.t, w.ari.y.a_abs, options.periods)
    assert np.array_equal(row.platform_spectrum.ari_psa_g, tuple((psa / G).tolist()))
    doc = v.to_dict()
    assert doc["platform_spectrum"]["combination"] == "RotD100 of the two layers"
    assert doc["platform_spectrum"]["max_ari_sa_g"] == pytest.approx((sa / G).tolist(), rel=0)
    assert doc["design_checks"][-1]["check"] == "platform spectrum"  # after the checks of every pair
    assert "platform_spectrum" in doc["records"][0]["layers"]["y"]


def test_batch_verify_job_writes_the_platform_table_figures_and_report(tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text(f"""name: c
jobs:
  - name: v
    kind: verify
    records: [{PULSE}]
    beta: 0.2
    target: 0.1
    platform_spectrum: {{n_periods: 6}}
    ac156: '1.0,0.5'
""")
    res = runner.invoke(app, ["run", str(cfg), "--out", str(tmp_path / "out"), "--jobs", "1"])
    assert res.exit_code in (0, 1), res.output
    out = tmp_path / "out"
    doc = json.loads((out / "jobs" / "v.json").read_text())
    block = doc["platform_spectrum"]
    assert len(block["periods_s"]) == 6 and "spectrum_ratio_max" in block
    table = (out / "tables" / "v_platform_spectrum.csv").read_text().splitlines()
    assert table[1].startswith("period_s,frequency_hz") and len(table) == 8
    assert (out / "figures" / "v" / "platform_spectrum.png").is_file()
    assert (out / "figures" / "v" / "platform_spectrum_pulse.png").is_file()
    report = (out / "report.md").read_text()
    assert "Platform spectra" in report and "figures/v/platform_spectrum.png" in report
