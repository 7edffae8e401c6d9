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


STOP_CASES = [
    # (seed, bearing, D_s [m], k_s [N/m], zeta_s): undamped to overdamped, stops beyond the arc
    # range and (the last) inside it; random records of 0.6 g that reach them
    (1, dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.45), 0.03, 1e6, 0.0),
    (2, dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105), 0.04, 3e6, 0.2),
    (3, dict(theta_u_deg=2.0, theta_l_deg=2.0, F_D=100.0, R=0.2, R_m=0.3, beta=1.0), 0.02, 2e5, 1.5),
    (4, dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.05), 0.03, 1e6, 0.1),
]


@pytest.mark.parametrize("seed, kw, D_s, k_s, zeta", STOP_CASES, ids=["undamped", "damped", "overdamped", "inside-arc"])
def test_record_with_stops_against_reference(seed, kw, D_s, k_s, zeta):
    """End stops (docs/end-stops.md) against the reference's own stop events (solve_ivp with the
    Kelvin-Voigt force, impact / release / re-contact as terminal events): the tolerances of
    the record cases above (peaks 1e-9, the same events, their times to 1e-9 s; seen 2e-10 and
    7e-10), and the stop's own results (impacts exactly, peak force and impact velocity 1e-9)."""
    from srbdesign.core.stops import make_stop

    dt, a = noise_record(seed, pga=0.6)
    b = make_bearing(m=1000.0, **kw)
    stop = make_stop(D_s, k_s, damping=zeta)
    ref = reference_simulate(**ref_kwargs(1000.0, kw), record=dict(dt=dt, accel_mps2=a), stop=stop.kernel(b.M))
    core = simulate(b.with_stop(stop), SampledExcitation(dt, a))
    assert core.impacts == ref["n_impacts"] > 0
    compare(core, ref, 1e-9)
    assert core.peak_stop_force == pytest.approx(ref["peak_stop_force_N"], rel=1e-9)
    assert core.peak_impact_velocity == pytest.approx(ref["peak_impact_velocity_mps"], rel=1e-9)
    kinds = {"stick": 1, "breakaway": 2, "reversal": 3, "enter_slope": 4, "enter_arc": 5,
             "stop_impact": 6, "stop_release": 7, "stop_recontact": 8}
    np.testing.assert_array_equal(core.event_kind, [kinds[e[1]] for e in ref["events"]])
    np.testing.assert_allclose(core.event_t, [e[0] for e in ref["events"]], rtol=0, atol=1e-9)


def test_harmonic_with_stops_against_reference():
    """The exact eq (16) path with stops against the reference (the harmonic cases' 1e-5)."""
    from srbdesign.core.stops import make_stop

    kw = dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.24)
    b = make_bearing(m=1000.0, **kw)
    stop = make_stop(0.02, 1e6, restitution=0.6)
    ref = reference_simulate(**ref_kwargs(1000.0, kw), harmonic=dict(A_g_mps2=0.4 * G, T_g=1.0, T_0=3.0, T=8.0),
                             stop=stop.kernel(b.M))
    core = simulate(b.with_stop(stop), Harmonic(0.4 * G, 1.0, 3.0, 8.0, samples_per_cycle=4000))
    assert core.impacts == ref["n_impacts"] > 0
    compare(core, ref, 1e-5)
    assert core.peak_stop_force == pytest.approx(ref["peak_stop_force_N"], rel=1e-5)
