"""The core against an independent second implementation (tests/verification/reference_ivp.py:
scipy solve_ivp, DOP853, rtol 1e-10, event location, restarted at every event and sample),
written from the paper without reading the core.

Tolerance 1e-5 relative on the peaks (the brief's figure). For records both implementations
solve the same piecewise-linear forcing, and agree far closer (~1e-10). For the harmonic the
reference uses the exact sine, as the core's exact harmonic path does (the default; histories
kept at 4000 points a cycle); 1e-5 stays the brief's figure (the long harmonic case is held to 1e-9 in
test_harmonic_exact.py).
"""

from __future__ import annotations

import numpy as np
import pytest
from reference_ivp import reference_simulate

from srbdesign.core import Harmonic, SampledExcitation, make_bearing, simulate
from srbdesign.units import G

HARMONIC_CASES = [
    # (label, bearing kwargs, A_g [g], T_g [s])
    ("SRB-table1", dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105), 0.3, 1.0),
    ("IRM-Rm0.2", dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.2), 0.3, 1.0),
    ("ARI-beta0.24", dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.24), 0.3, 1.0),
    ("ARI-both-sloped", dict(theta_u_deg=1.5, theta_l_deg=2.5, F_D=300.0, R=0.15, d=0.012, R_m=0.05, beta=0.4), 0.5, 0.7),
    ("ARI-recentring", dict(theta_u_deg=0.0, theta_l_deg=8.0, F_D=200.0, R=0.1, R_m=0.005, beta=0.3), 0.6, 0.5),
]


def ref_kwargs(m, kw):
    """The reference takes R and d explicitly: give it the pair the core resolved."""
    b = make_bearing(m=m, **kw)
    return {"R_m": 0.0, "beta": 0.0, **kw, "m": m, "R": b.R, "d": b.d}


def compare(core, ref, rtol):
    assert core.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=rtol)
    assert core.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=rtol)


@pytest.mark.parametrize("label, kw, A_g, T_g", HARMONIC_CASES, ids=[c[0] for c in HARMONIC_CASES])
def test_harmonic_against_reference(label, kw, A_g, T_g):
    T_0, T = 5 * T_g, 20 * T_g  # shortened eq (16) ramp to keep the reference quick
    ref = reference_simulate(**ref_kwargs(1000.0, kw),
                             harmonic=dict(A_g_mps2=A_g * G, T_g=T_g, T_0=T_0, T=T))
    core = simulate(make_bearing(m=1000.0, **kw), Harmonic(A_g * G, T_g, T_0, T, samples_per_cycle=4000))
    compare(core, ref, 1e-5)
    assert core.count("reversal") == ref["n_reversals"]
    assert core.count("stick") == ref["n_sticks"]


def noise_record(seed, n=800, dt=0.01, pga=0.4):
    rng = np.random.default_rng(seed)
    a = np.convolve(rng.standard_normal(n), np.ones(6) / 6, mode="same")
    return dt, a / np.abs(a).max() * pga * G


@pytest.mark.parametrize("seed, kw", [
    (1, dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.45)),
    (2, dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105)),
    (3, dict(theta_u_deg=2.0, theta_l_deg=2.0, F_D=100.0, R=0.2, R_m=0.3, beta=1.0)),
], ids=["ARI", "SRB", "ARI-both-sloped-low-friction"])
def test_record_against_reference(seed, kw):
    dt, a = noise_record(seed)
    ref = reference_simulate(**ref_kwargs(1000.0, kw), record=dict(dt=dt, accel_mps2=a))
    core = simulate(make_bearing(m=1000.0, **kw), SampledExcitation(dt, a))
    compare(core, ref, 1e-9)
    kinds = {"stick": 1, "breakaway": 2, "reversal": 3, "enter_slope": 4, "enter_arc": 5}
    ref_t = np.array([e[0] for e in ref["events"]])
    ref_k = np.array([kinds[e[1]] for e in ref["events"]])
    assert core.event_t.size == ref_t.size
    np.testing.assert_array_equal(core.event_kind, ref_k)
    np.testing.assert_allclose(core.event_t, ref_t, rtol=0, atol=1e-9)  # events to ~round-off


@pytest.mark.shared
def test_real_record_against_reference(shared_peer_dir):
    """FF-7 (Landers, Yermo 360, PEER AT2), the design example's record, first 20 s."""
    from srbdesign.io import resolve_record

    rec = resolve_record("FF-7", shared_peer_dir)
    a = rec.acceleration_mps2[:1001]
    kw = dict(theta_u_deg=0.0, theta_l_deg=5.0, F_D=2200.0, R=0.1, R_m=0.005, beta=0.295)
    ref = reference_simulate(**ref_kwargs(4000.0, kw), record=dict(dt=rec.dt_s, accel_mps2=a))
    core = simulate(make_bearing(m=4000.0, **kw), SampledExcitation(rec.dt_s, a))
    compare(core, ref, 1e-9)
