"""Exact eq (16) forcing: the closed-form harmonic path against the sampled path,
analytic solutions, the energy balance and the independent DOP853 reference. (The eq (10)
plateau, the T_g independence and the paper's harmonic numbers in the other verification
modules run this path too: it is the default.)

The exact path (``Harmonic(..., exact=True)``, the default) integrates A(t) sin(2 pi t / T_g)
itself; the sampled path (``exact=False``) integrates its piecewise-linear interpolation at
``samples_per_cycle`` points a cycle, which differs from the sine by at most (W h)^2 / 8 of its
amplitude (W = 2 pi / T_g, h = T_g / n): second order.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest
from reference_ivp import reference_simulate

from srbdesign.core import Harmonic, _kernel, _pytaylor, excitation, make_bearing, simulate
from srbdesign.units import G


def random_case(seed):
    """A random bearing (every third one frictionless) and a short eq (16) run."""
    rng = np.random.default_rng(seed)
    mu = 0.0 if seed % 3 == 0 else float(rng.uniform(0.01, 0.1))
    b = make_bearing(m=1000.0, theta_u_deg=float(rng.uniform(0, 5)), theta_l_deg=float(rng.uniform(0.5, 5)),
                     mu_star=mu, R=float(rng.uniform(0.05, 1.0)), R_m=float(rng.uniform(0, 0.3)),
                     beta=float(rng.uniform(0, 0.6)))
    T_g = float(rng.uniform(0.4, 2.0))
    return b, Harmonic(float(rng.uniform(0.1, 0.6)) * G, T_g, T_0=2 * T_g, T=6 * T_g)


def rel_diff(r, s):
    return max(abs(s.peak_displacement / r.peak_displacement - 1),
               abs(s.peak_acceleration / r.peak_acceleration - 1))


@pytest.mark.parametrize("seed", range(8))
def test_sampled_path_converges_to_the_exact_one(seed):
    """The difference falls 4x per doubling of the sampling (second order; checked 3200 -> 25600)
    and at 25,600 samples a cycle is below (W h)^2 = 6e-8 (seen: at most 2e-8, 0.3 (W h)^2).
    A first estimate hoped for 1e-10 there: that is below the sampled path's own O(h^2) error. Its
    limit is the exact path, though: Richardson's extrapolation of the peak displacement,
    (4 x(25600) - x(12800)) / 3, cancels the h^2 term and agrees with the exact path to 1e-11
    (seen at most 5.3e-13 over these 8 bearings, 3 of them frictionless; the peak acceleration,
    reached at the kinks of stick-slip, does not converge smoothly enough for that)."""
    b, h = random_case(seed)
    exact = simulate(b, h, store_history=False)
    sampled = {n: simulate(b, dataclasses.replace(h, exact=False, samples_per_cycle=n), store_history=False)
               for n in (3200, 6400, 12800, 25600)}
    diffs = [rel_diff(exact, r) for r in sampled.values()]
    for coarse, fine in zip(diffs, diffs[1:]):
        assert 3.0 < coarse / fine < 5.0, diffs
    assert diffs[-1] < (2 * math.pi / 25600) ** 2, diffs
    limit = (4.0 * sampled[25600].peak_displacement - sampled[12800].peak_displacement) / 3.0
    assert limit == pytest.approx(exact.peak_displacement, rel=1e-11)


@pytest.mark.parametrize("seed", range(8))
def test_energy_balance_to_round_off(seed):
    """Input work = friction + kinetic + potential, all in closed form: round-off (seen 1e-14 of
    the input work); 1e-12."""
    b, h = random_case(seed)
    r = simulate(b, h, store_history=False)
    balance = r.input_work - r.friction_work - r.kinetic_energy - r.potential_energy
    assert abs(balance) <= 1e-12 * r.input_work


def test_resonance_grows_as_t_sin():
    """Frictionless, in the arc range, driven at its own frequency w = sqrt(k/M) with no ramp
    (eq 16 with T_0 = 0, eq 22): from rest x'' + w^2 x = -(c A_g / M) sin(w t) gives
    x = -(c A_g / (2 M w^2)) (sin w t - w t cos w t), growing linearly. The resonant case needs no
    special formula in the kernel; tolerance 1e-12 of the amplitude (round-off over 10 cycles)."""
    b = make_bearing(m=1000.0, theta_l_deg=5.0, mu_star=0.0, R=0.2, R_m=0.05, beta=0.3)
    w = math.sqrt(b.k_arc / b.M)
    T_g = 2 * math.pi / w
    X = 0.45 * b.d / (10 * math.pi)  # |x| <= X sqrt(1 + (w T)^2) < 0.91 d over T = 10 T_g
    A_g = X * 2 * b.M * w * w / b.c
    r = simulate(b, Harmonic(A_g, T_g, 0.0, 10 * T_g, samples_per_cycle=64))
    assert not r.left_arc_range
    wt = w * r.t
    expected = -X * (np.sin(wt) - wt * np.cos(wt))
    np.testing.assert_allclose(r.x, expected, rtol=0, atol=1e-12 * X * 20 * math.pi)
    # the peak: d/du (sin u - u cos u) = u sin u, so |x| is largest at the end, u = 20 pi: X 20 pi
    assert r.peak_displacement == pytest.approx(X * 20 * math.pi, rel=1e-12)


LONG_CASE = dict(theta_u_deg=2.553855295437244, theta_l_deg=1.5816121641108096, F_D=9284.102396170889,
                  R=0.13201634334341922, d=0.02119094593309587, R_m=0.15991882098014193,
                  beta=0.5564026740835242)


@pytest.mark.slow
def test_long_case_against_dop853_reference():
    """A long, heavy ARI-SRB case (random bearing, A_g = 0.587 g, T_g = 0.528 s, 200 cycles, 1120
    events) against tests/verification/reference_ivp.py (DOP853, rtol 1e-12, events) with max_step T_g/100: without it the reference steps over a
    9 ms excursion past d (x = 0.021214 m against d = 0.021191 m at t = 9.08 s) and misses two
    events; with it both agree to 9e-13 on the peak displacement and to 1.5e-12 s on every event
    time. Tolerance 1e-9 (the agreement asked of the closed-form path) on the peaks, 1e-9 s on the events."""
    m, A_g, T_g = 9120.257184881355, 0.5867451733846036 * G, 0.5284608044036658
    ref = reference_simulate(m=m, **LONG_CASE, harmonic=dict(A_g_mps2=A_g, T_g=T_g), rtol=1e-12,
                             atol=1e-15, max_step=T_g / 100)
    r = simulate(make_bearing(m=m, **LONG_CASE), Harmonic(A_g, T_g), store_history=False)
    assert r.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=1e-9)
    assert r.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=1e-9)
    ref_t = np.array([e[0] for e in ref["events"]])
    assert [e[1] for e in ref["events"]] == [e.kind for e in r.events]
    np.testing.assert_allclose(r.event_t, ref_t, rtol=0, atol=1e-9)


TABLE1_ARI = dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005,
                  beta=0.24)


@pytest.mark.parametrize("seed", [None, *range(4)], ids=["table1-ari", *map(str, range(4))])
def test_history_rows_inside_coarse_substeps(seed):
    """Histories are kept on the samples_per_cycle grid by evaluating each row inside the coarse
    sub-step that covers it. Against the former way, a sub-step cut at every row (knots = the
    grid): the same rows, the same events, the same values to round-off. Tolerances: event times
    1e-12 of the duration; histories 5e-12 of each one's peak (the former way restarts the Taylor
    series at every one of up to 160,000 rows, each restart rounding; seen at most 1.8e-12 on
    the Table 1 ARI-SRB at 0.3 g, 200 cycles). The peaks and the event log do not depend on
    whether histories are kept at all (the sub-steps are the same): identical."""
    if seed is None:
        b, h = make_bearing(**TABLE1_ARI), Harmonic(0.3 * G, 1.0)
    else:
        b, h = random_case(seed)
    new = simulate(b, h)
    grid, ag = h.samples()
    old = _kernel.integrate_harmonic(grid, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc,
                                     b.F_slope, b.d, True)
    assert new.n_substeps < old.n_substeps
    assert np.array_equal(new.event_kind, old.event_kind)
    assert np.abs(new.event_t - old.event_t).max(initial=0.0) <= 1e-12 * h.duration
    # every grid time is a row of both (the first one at a time: a left limit); the rows at
    # events are the event log's, and whether a right-limit row follows depends on a round-off
    # comparison of the two limits in frictionless cases, so those are not matched row by row
    rows = [np.searchsorted(r.t, grid) for r in (new, old)]
    assert all(np.array_equal(r.t[i], grid) for r, i in zip((new, old), rows))
    for name in ("x", "v", "a_abs"):
        a, b_ = getattr(new, name)[rows[0]], getattr(old, name)[rows[1]]
        assert np.abs(a - b_).max() <= 5e-12 * np.abs(b_).max(), name
    peaks_only = simulate(b, h, store_history=False)
    for name in ("peak_displacement", "peak_acceleration", "peak_velocity", "input_work", "x_end"):
        assert getattr(peaks_only, name) == getattr(new, name), name
    assert np.array_equal(peaks_only.event_t, new.event_t)


@pytest.mark.parametrize("seed", [None, *range(6)], ids=["table1-ari", *map(str, range(6))])
def test_substep_length_does_not_change_the_result(seed):
    """The exact path has no step-size error: a sub-step runs at most h_max from the start or the
    last event (default ``harmonic_substep``: T_g/8 here), and any other h_max (T_g/13,
    T_g/31, or the kernel's cap 1/max(w, 2 pi/T_g)) moves only where round-off falls: the same
    event log, event times within 1e-14 of the duration (seen 1.4e-15), peaks and input work
    within 1e-12 (seen 8.5e-14 over 1166 events on the Table 1 ARI-SRB)."""
    if seed is None:
        b, h = make_bearing(**TABLE1_ARI), Harmonic(0.3 * G, 1.0)
    else:
        b, h = random_case(seed)
    t, ag = h.knots()
    args = (t, ag, h.A_g, h.T_g, h.ramp_time, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
    ref = _kernel.integrate_harmonic(*args)
    assert ref.n_substeps == simulate(b, h, store_history=False).n_substeps  # the default h_max
    for h_max in (h.T_g / 13, h.T_g / 31, 1e9):
        r = _kernel.integrate_harmonic(*args, h_max=h_max)
        assert r.n_substeps != ref.n_substeps
        assert np.array_equal(r.event_kind, ref.event_kind)
        assert np.abs(r.event_t - ref.event_t).max(initial=0.0) <= 1e-14 * h.duration
        for name in ("peak_displacement", "peak_acceleration", "peak_velocity", "peak_relative_acceleration",
                     "input_work"):
            assert getattr(r, name) == pytest.approx(getattr(ref, name), rel=1e-12), name


def test_taylor_term_table():
    """The Taylor series are cut at the first n >= 4 with rho^n / n! < 2e-17 (rho = max(w, W) h),
    read from a table of rho_n = (2e-17 n!)^(1/n): each entry meets its definition to 1e-14
    (17 digits written, lgamma's error ~1e-15), the entries increase (which the scan relies on),
    and the C kernel's table (_ckernel_taylor.inc.c, where the source is at hand) is the Python
    kernel's, literal for literal."""
    table = _pytaylor.RHO_TERMS
    assert len(table) == _pytaylor.HN_MAX + 1
    for n in range(4, len(table)):
        assert n * math.log(table[n]) - math.lgamma(n + 1) == pytest.approx(math.log(2e-17), rel=1e-14)
        assert table[n] > table[n - 1]
    for rho, n in ((0.785, 18), (1.0, 19), (0.0, 4), (5.0, _pytaylor.HN_MAX)):
        assert _pytaylor.taylor_terms(rho) == n
    source = Path(__file__).resolve().parents[2] / "srbdesign" / "core" / "_ckernel_taylor.inc.c"
    if not source.is_file():
        pytest.skip(f"{source} not found (an installed wheel): the C table is not compared")
    body = re.search(r"rho_terms\[HN_MAX \+ 1\] = \{([^}]*)\}", source.read_text()).group(1)
    assert tuple(float(v) for v in body.replace("\n", " ").split(",")) == table


def test_long_run_fits_its_event_buffer_at_once(monkeypatch):
    """The C kernel's output arrays are sized before the call and the run is repeated with larger
    ones only when one fills up: since sub-steps end at events, the expected sub-step
    count (duration / h_max) sizes the event arrays. 2000 cycles of the Table 1 ARI-SRB at 0.3 g
    (~12,000 events, three times the fixed 4096 of before) take one pass."""
    if _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    h = Harmonic(0.3 * G, 1.0, 25.0, 2000.0)
    simulate(make_bearing(**TABLE1_ARI), Harmonic(0.3 * G, 1.0, 1.0, 2.0))  # load the kernel
    calls = []
    real = _kernel._c_harmonic
    monkeypatch.setattr(_kernel, "_c_harmonic", lambda *a: calls.append(1) or real(*a))
    r = simulate(make_bearing(**TABLE1_ARI), h, store_history=False)
    assert r.event_t.size > 2 * 4096
    assert len(calls) == 1


@pytest.mark.parametrize("T_0", [None, 0.0, 2.5, 30.0], ids=["default", "no-ramp", "off-grid", "past-the-end"])
def test_knots_are_grid_points_without_the_grid(T_0):
    """The exact path's knots (the start, T_0 inside the run, the end) are computed by
    themselves: the same times and eq (16) values, bit for bit, as the samples() grid has at
    those points; and a run without histories never builds that grid (800 points a cycle, which
    cost twice the run itself for each new excitation of a sweep)."""
    h = Harmonic(0.3 * G, 0.9, T_0, 27.0)
    misses = excitation._harmonic_samples.cache_info().misses
    simulate(make_bearing(**TABLE1_ARI), h, store_history=False)
    assert excitation._harmonic_samples.cache_info().misses == misses
    t, a = h.knots()
    grid_t, grid_a = h.samples()
    at = np.searchsorted(grid_t, t)
    assert np.array_equal(grid_t[at], t) and np.array_equal(grid_a[at], a)
    assert t.size == (3 if 0.0 < h.ramp_time < h.duration else 2)
