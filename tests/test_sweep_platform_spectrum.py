"""Platform spectra of ``srbdesign sweep`` (and sweep jobs of batch configs): per swept value the
suite's spectra are those of ``verify --platform-spectrum`` of the same bearing and records, the
pre-slip stiffness k_0 -> infinity tends to the Coulomb spectrum, and the interface (JSON keys,
CSV, figure, batch key, refusals)."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

import srbdesign
from srbdesign.cli import app
from srbdesign.design import platform as pf
from srbdesign.design.analysis import bearing_from_options
from srbdesign.design.overrides import apply_overrides
from srbdesign.study.runner import config_from_dict, run_configs
from srbdesign.study.sweep_spectrum import band_peaks

runner = CliRunner()
REPO = Path(__file__).resolve().parents[1]
RECORDS = [REPO / "records" / "examples" / n for n in ("pulse.yaml", "sine-burst.yaml")]  # the project's own
OPTIONS = pf.SpectrumOptions(n_periods=12, t_min=0.02, t_max=2.0)  # few periods: fast
K0 = [1e6, 1e8]


@pytest.fixture(scope="module")
def design():
    return srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4)


def _bearing_options(design) -> dict:
    b = design.to_dict()["bearing"]
    return {"mass": b["mass_kg"], "srbs": b["srbs"], "theta_u": b["theta_u_deg"], "theta_l": b["theta_l_deg"],
            "friction": b["F_D_N"], "arc_radius": b["arc_radius_m"], "roller_mass_ratio": b["roller_mass_ratio"],
            "beta": b["beta"]}


def _sweep(tmp: Path, job: dict) -> dict:
    cfg = config_from_dict({"jobs": [{"name": "s", "kind": "sweep", **job}]}, "s")
    (jr,), = run_configs([cfg], [tmp], 1)
    assert jr.status == "ok", jr.error
    return jr.doc


@pytest.fixture(scope="module")
def k0_sweep(design, tmp_path_factory):
    out = tmp_path_factory.mktemp("k0")
    doc = _sweep(out, {"parameter": "friction_stiffness", "values": K0, "records": [str(p) for p in RECORDS],
                       "platform_spectrum": {"n_periods": 12, "t_min": 0.02, "t_max": 2.0},
                       **_bearing_options(design)})
    return doc, out


def _verify_block(design, k0):
    d = design if k0 is None else apply_overrides(design, {"friction_stiffness": k0})[0]
    v = srbdesign.verify(d, [srbdesign.read_record(p) for p in RECORDS], platform_spectrum=OPTIONS)
    return d, v.platform_spectrum.to_dict()


@pytest.mark.parametrize("j", range(len(K0)))
def test_sweep_block_equals_verify(design, k0_sweep, j):
    # the same bearing (checked equal as a dataclass), the same record samples, the same kernel
    # and the same filter and numpy mean/max: the numbers are bit for bit verify's (exact).
    doc, _ = k0_sweep
    d, ref = _verify_block(design, K0[j])
    opts = {**_bearing_options(design), "friction_stiffness": K0[j]}
    assert bearing_from_options(opts) == d.model()
    block = doc["series"][0]["points"][j]["platform_spectrum"]
    for key, val in ref.items():
        assert block[key] == val, key


def test_sweep_block_equals_verify_coulomb(design, tmp_path):
    # no k_0 (ideal Coulomb): a sweep over another parameter (beta, with the design's own value
    # among them) gives at that value verify's block of the design itself, exact as above
    beta = design.beta
    doc = _sweep(tmp_path, {"parameter": "beta", "values": [0.0, beta], "records": [str(p) for p in RECORDS],
                            "platform_spectrum": {"n_periods": 12, "t_min": 0.02, "t_max": 2.0},
                            **_bearing_options(design)})
    _, ref = _verify_block(design, None)
    block = doc["series"][0]["points"][1]["platform_spectrum"]
    for key, val in ref.items():
        assert block[key] == val, key
    # at beta = 0 the ARI-SRB is the IRM-SRB (one run, the same spectrum)
    b0 = doc["series"][0]["points"][0]["platform_spectrum"]
    assert b0["mean_ari_sa_g"] == b0["mean_irm_sa_g"] == block["mean_irm_sa_g"]


def test_large_k0_tends_to_coulomb(design, tmp_path):
    # docs/model.md (pre-slip friction): the Coulomb jump becomes a rise over (pi/2) sqrt(M/k_0)
    # (1.1 ms at 1e10 N/m on M = 5190 kg, 2 % of the band's shortest period 0.05 s: a step
    # spread over t_r excites a period T short of the step by O((t_r/T)^2), 0.05 % here) and
    # the rows' interpolant of the ringing is within 0.2 %: so at 1e10 the 5-20 Hz peaks are
    # within 1 % of Coulomb's (0.15 % seen), and closer than at 1e8 (a loose check: per
    # period the convergence is not monotone, the ringing at f_0 crosses the band)
    doc = _sweep(tmp_path, {"parameter": "friction_stiffness", "values": [1e8, 1e10],
                            "records": [str(p) for p in RECORDS],
                            "platform_spectrum": {"n_periods": 12, "t_min": 0.02, "t_max": 2.0},
                            **_bearing_options(design)})
    _, ref = _verify_block(design, None)
    coulomb = band_peaks(ref)
    far, near = (p["platform_spectrum"]["band"] for p in doc["series"][0]["points"])
    for k in ("mean_ari_sa_g", "mean_irm_sa_g", "max_ari_psa_g"):
        assert abs(near[k] / coulomb[k] - 1) < 0.01, (k, near[k], coulomb[k])
        assert abs(near[k] - coulomb[k]) <= abs(far[k] - coulomb[k]) + 1e-12, k


def test_summary_csv_and_figure(k0_sweep):
    doc, out = k0_sweep
    s = doc["platform_spectrum_summary"]
    assert s["band_hz"] == [5.0, 20.0] and s["damping"] == 0.05
    assert [r["value"] for r in s["rows"]] == K0
    for r, p in zip(s["rows"], doc["series"][0]["points"]):
        band = p["platform_spectrum"]["band"]
        T = np.asarray(p["platform_spectrum"]["periods_s"])
        inside = (1 / T >= 5.0 - 1e-9) & (1 / T <= 20.0 + 1e-9)
        assert band["periods_in_band"] == int(inside.sum()) > 0
        assert r["mean_ari_sa_g"] == max(np.asarray(p["platform_spectrum"]["mean_ari_sa_g"])[inside])
    with open(out / "tables" / "s_platform_spectrum.csv") as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    assert [float(r["k_0"]) for r in rows] == K0
    assert float(rows[0]["max_irm_psa_g"]) == pytest.approx(s["rows"][0]["max_irm_psa_g"], rel=1e-15)
    assert (out / "figures" / "s" / "platform_spectrum.png").stat().st_size > 0
    report = (out / "report.md").read_text()
    assert "platform_spectrum.png" in report and "largest suite ordinate 5-20 Hz" in report


def _invoke(*args):
    return runner.invoke(app, [str(a) for a in args])


def test_cli_json_keys(tmp_path, design):
    b = _bearing_options(design)
    r = _invoke("sweep", "--parameter", "k_0", "--values", "1e7", "--records", RECORDS[0], "--mass", b["mass"],
                "--theta-l", b["theta_l"], "--friction", b["friction"] * 4, "--beta", b["beta"],
                "--platform-spectrum", "--n-periods", 8, "--damping", 0.1, "--out", tmp_path / "o", "--json")
    assert r.exit_code == 0, r.output
    doc = json.loads(r.output)
    block = doc["series"][0]["points"][0]["platform_spectrum"]
    assert {"periods_s", "damping", "subdivide", "band", *(f"{s}_{k}" for s in ("mean", "max") for k in pf.KEYS)} \
        == set(block)
    assert block["damping"] == 0.1 and len(block["periods_s"]) == 8
    assert doc["platform_spectrum_summary"]["rows"][0]["value"] == 1e7


def test_refusals(tmp_path):
    # the spectrum flags without --platform-spectrum, as verify
    r = _invoke("sweep", "--parameter", "k_0", "--values", "1e7", "--records", RECORDS[0], "--damping", 0.1,
                "--out", tmp_path / "a")
    assert r.exit_code == 1 and "add --platform-spectrum" in r.output
    # a harmonic sweep: refused (the platform spectrum is a suite's)
    r = _invoke("sweep", "--parameter", "k_0", "--values", "1e7", "--amplitude", 0.3, "--period", 1,
                "--platform-spectrum", "--out", tmp_path / "b")
    assert r.exit_code == 1 and "platform_spectrum" in r.output and "records sweep" in r.output
    # batch: a bad block names its key
    from srbdesign.errors import ConfigError

    with pytest.raises(ConfigError, match="platform_spectrum"):
        config_from_dict({"jobs": [{"name": "s", "kind": "sweep", "parameter": "k_0", "values": [1e7],
                                    "records": [str(RECORDS[0])], "platform_spectrum": {"dampin": 0.1}}]}, "s")


def test_irm_run_is_the_beta0_baseline():
    # "do not run twice": with a beta = 0 baseline the IRM-SRB run of the spectrum is the
    # baseline's task (one task), and a point at beta = 0 is its own IRM-SRB run
    from srbdesign.study import sweep as sw

    job = {"parameter": "beta", "values": [0.0, 0.2], "series": [{"label": "", "overrides": {}}],
           "base": {"mass": 4000.0}, "records": ["r1", "r2"],
           "baseline": {"label": "IRM", "overrides": {"beta": 0.0}},
           "platform_spectrum": {"damping": 0.05, "t_min": 0.02, "t_max": 2.0, "n_periods": 4, "subdivide": 1}}
    tasks = sw.plan(job)
    assert len(tasks) == 2 * 2  # per record: beta = 0.2 and beta = 0 (point, IRM-SRB and baseline)
    assert all(t.spectrum is not None for t in tasks)
    plain = sw.plan({k: v for k, v in job.items() if k != "platform_spectrum"})
    assert len(plain) == 4 and all(t.spectrum is None for t in plain)  # without: the same runs, no spectra


def test_a_sweep_over_scale_pga_runs_each_value_on_the_scaled_records(tmp_path):
    # A records sweep whose parameter is scale_pga (symbol PGA) runs each point on the records
    # scaled to that PGA, as Record.scaled_to_pga (verify --scale-pga) scales them: the [g]
    # samples times PGA / PGA0, then the one g constant. Same samples, same bearing, same
    # kernel: bit for bit (exact). The rows report the scaled PGA. (Before, every value ran the
    # records as read and printed the same numbers: a silent wrong answer.)
    from srbdesign.core.excitation import SampledExcitation
    from srbdesign.core.integrator import simulate

    values = [0.2, 0.45]
    doc = _sweep(tmp_path, {"parameter": "scale_pga", "values": values, "records": [str(RECORDS[0])],
                            "mass": 4000.0, "theta_l": 4.0, "friction": 400.0, "beta": 0.2})
    bearing = bearing_from_options({"mass": 4000.0, "theta_l": 4.0, "friction": 400.0, "beta": 0.2})
    rec = srbdesign.read_record(RECORDS[0])
    peaks = []
    for point, pga in zip(doc["series"][0]["points"], values):
        scaled = rec.scaled_to_pga(pga)
        r = simulate(bearing, SampledExcitation(scaled.dt_s, scaled.acceleration_mps2, scaled.name),
                     store_history=False)
        (row,) = point["records"]
        assert row["peak_displacement_m"] == r.peak_displacement
        assert row["peak_acceleration_g"] == r.peak_acceleration_g
        assert row["pga_g"] == pytest.approx(pga, rel=1e-15)  # factor times the read PGA: one rounding
        peaks.append(row["peak_displacement_m"])
    assert peaks[0] < peaks[1]  # a larger PGA moves the bearing further (not the same number twice)
