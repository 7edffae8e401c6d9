"""srbdesign.study.sweep directly (not through the CLI): planning, assembling with the paper's
indices, the per-set summary of records sweeps and the Figure 11 read-out.

The assembling tests feed hand-made peaks for every planned task, so the expected indices are
computed here from eqs (17), (18), (23), (24) as printed in the paper, independently of the code.
"""

import math

import pytest

from srbdesign.core.excitation import Harmonic
from srbdesign.core.integrator import simulate
from srbdesign.design.analysis import bearing_from_options
from srbdesign.study import sweep as sw
from srbdesign.units import G

HARMONIC = {"amplitude": 0.3, "period": 1.0, "ramp_time": 3.0, "duration": 8.0}


def _job(**extra):
    job = {"parameter": "beta", "values": [0.0, 0.1, 0.2], "base": dict(HARMONIC),
           "series": [{"label": "", "overrides": {}}], "loops": False}
    job.update(extra)
    return job


def _fake_results(tasks, peaks):
    """A result per task: peaks chosen by ``peaks(task)`` -> (A [g], D [m])."""
    out = {}
    for t in tasks:
        a, d = peaks(t)
        out[t] = {"peak_acceleration_g": a, "peak_displacement_m": d, "left_arc_range": True,
                  "residual_displacement_m": 0.0, "model": "test", "warnings": []}
    return out


def test_plan_is_deduplicated_and_tasks_are_values():
    # the baseline (beta = 0) is the same simulation at every point of the beta sweep: planned once
    job = _job(baseline={"label": "IRM-SRB", "overrides": {"beta": 0.0}})
    tasks = sw.plan(job)
    assert len(tasks) == len(set(tasks)) == 3
    assert sw.sim_task({**HARMONIC, "beta": 0.1}) in tasks  # equal by value, not identity
    assert all(isinstance(t, sw.SimTask) and t.record is None for t in tasks)


def test_assemble_err_indices_eqs_17_18():
    job = _job(parameter="roller_mass_ratio", values=[0.0, 0.01], compare="err",
               baseline={"label": "SRB", "overrides": {"roller_mass_ratio": 0.0}})
    tasks = sw.plan(job)

    def peaks(t):
        rm = dict(t.bearing).get("roller_mass_ratio", 0.0)
        return 0.2 + rm, 0.05 - rm  # A grows, D falls with R_m
    doc, _plot = sw.assemble(job, _fake_results(tasks, peaks))
    pt = doc["series"][0]["points"][1]
    A, D, A0, D0 = 0.21, 0.04, 0.2, 0.05
    # eq (17): Err_a = (A_IRM/A_SRB - 1) x 100; eq (18): Err_d = (D_IRM/D_SRB - 1) x 100
    assert pt["Err_a_pct"] == pytest.approx((A / A0 - 1) * 100, rel=1e-12)  # same arithmetic
    assert pt["Err_d_pct"] == pytest.approx((D / D0 - 1) * 100, rel=1e-12)
    assert doc["series"][0]["points"][0]["Err_a_pct"] == 0.0  # the baseline against itself
    assert doc["compare"] == {"indices": ["Err_a_pct", "Err_d_pct"], "equations": "eqs (17), (18)"}


def test_assemble_records_r_indices_and_set_summary_eqs_23_24():
    info = {"k1": {"id": "FF-1", "set": "far-field", "pga_g": 0.3, "pgv_mps": 0.3},
            "k2": {"id": "NF-1", "set": "near-fault", "pga_g": 0.5, "pgv_mps": 0.8},
            "k3": {"id": "FF-2", "set": "far-field", "pga_g": 0.2, "pgv_mps": 0.2}}
    job = _job(values=[0.2], records=list(info), compare="r", base={},
               baseline={"label": "IRM-SRB", "overrides": {"beta": 0.0}})
    tasks = sw.plan(job)
    assert all(t.record in info and t.harmonic is None for t in tasks)
    irm = {"k1": (0.30, 0.10), "k2": (0.40, 0.20), "k3": (0.20, 0.05)}
    ari = {"k1": (0.24, 0.06), "k2": (0.36, 0.15), "k3": (0.22, 0.04)}

    def peaks(t):
        return (ari if dict(t.bearing).get("beta") else irm)[t.record]
    doc, _ = sw.assemble(job, _fake_results(tasks, peaks), info)
    pt = doc["series"][0]["points"][0]
    rows = {r["id"]: r for r in pt["records"]}
    for k, rid in (("k1", "FF-1"), ("k2", "NF-1"), ("k3", "FF-2")):
        (a, d), (a0, d0) = ari[k], irm[k]
        # eq (23): R_a = (A_ARI/A_IRM - 1) x 100; eq (24): R_d = (1 - D_ARI/D_IRM) x 100
        assert rows[rid]["R_a_pct"] == pytest.approx((a / a0 - 1) * 100, rel=1e-12)
        assert rows[rid]["R_d_pct"] == pytest.approx((1 - d / d0) * 100, rel=1e-12)
    ff = pt["summary"]["far-field"]
    assert ff["records"] == 2 and pt["summary"]["all"]["records"] == 3
    assert ff["peak_acceleration_g"] == pytest.approx({"mean": 0.23, "max": 0.24, "min": 0.22}, rel=1e-12)
    assert pt["summary"]["near-fault"]["R_d_pct"]["max"] == pytest.approx(25.0, rel=1e-12)
    assert doc["excitation"]["records"] == ["FF-1", "NF-1", "FF-2"]


def test_figure_11_read_out_meets_its_definition():
    """The largest beta whose eq (16) peak stays at or below the target: the read-out beta is
    feasible, and a beta within 2 x beta_tol above it is not (checked by separate simulations)."""
    opts = {"amplitude": 0.4, "period": 0.5, "ramp_time": 3.0, "duration": 8.0,
            "roller_mass_ratio": 0.005}
    target = 0.10
    res = sw.run_task(sw.max_beta_task(opts, target, 2e-3, 0.05, 2.0))
    assert res["beta"] is not None and not res["capped_at_beta_max"]
    exc = Harmonic(0.4 * G, 0.5, 3.0, 8.0)
    bearing = bearing_from_options(opts)
    at = simulate(bearing.with_beta(res["beta"]), exc, store_history=False).peak_acceleration_g
    above = simulate(bearing.with_beta(res["beta"] + 4e-3), exc, store_history=False).peak_acceleration_g
    assert at <= target < above
    assert res["peak_acceleration_g"] == at  # the read-out reports the run at its beta
    assert math.isclose(res["target_g"], target)

