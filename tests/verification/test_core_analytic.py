"""Analytic checks of the core integrator (srbdesign.core.simulate).

Each test names the closed form it checks and why its tolerance is what it is. The integrator
is exact for piecewise-linear forcing, so where the check is analytic the tolerance is a
small multiple of round-off accumulated over the run, not a discretisation error.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import Harmonic, SampledExcitation, make_bearing, simulate
from srbdesign.core.integrator import potential_energy
from srbdesign.units import G


def pulse_then_free(a_mps2: float, t_pulse: float, t_total: float, dt: float) -> SampledExcitation:
    """A rectangular-ish ground pulse (linear up/down over one sample) followed by rest."""
    n = int(round(t_total / dt)) + 1
    t = np.arange(n) * dt
    acc = np.where((t > 0) & (t < t_pulse), a_mps2, 0.0)
    return SampledExcitation(dt, acc, "pulse")


# --- eq (10): the sloped-range plateau -------------------------------------------------------

def test_srb_sloped_range_transmits_eq10_constant(table1_kwargs):
    """Eq (10): in the sloped range an SRB transmits exactly g(theta_u+theta_l)/2 + F_D/m.

    Paper, Section 2.3.2: 0.0822 g for theta_l = 3 deg, mu* = 0.0561 (F_D = 550 N on 1 t).
    This holds while the roller rolls; at rest (stick, possible here since the slope alone does
    not overcome friction) the bearing transmits the ground acceleration, which is smaller.
    With d derived for continuity (d = 2 R theta_l) the arc range never exceeds the plateau,
    so the whole-run peak equals it. Tolerances: 1e-12 relative (round-off of the closed form);
    the paper's 0.0822 is rounded to 4 decimals (+-5e-5 g).
    """
    kw = dict(table1_kwargs)
    kw.pop("d")
    b = make_bearing(**kw)  # SRB: R_m = 0, beta = 0
    r = simulate(b, Harmonic(0.3 * G, 1.0))
    plateau = G * math.radians(3.0) / 2 + 550.0 / 1000.0
    # rolling (v != 0) in the sloped range; at rest the bearing transmits x_g'' (stick)
    in_slope = (np.abs(r.x) > b.d * (1 + 1e-9)) & (r.v != 0.0)
    outward = in_slope & (np.sign(r.x) == np.sign(r.v))
    inward = in_slope & (np.sign(r.x) != np.sign(r.v))
    assert outward.sum() > 1000 and inward.sum() > 1000
    # eq (10) with sgn(x) = sgn(x'): the plateau; with opposite signs: |F_D/m - g theta/2|
    np.testing.assert_allclose(np.abs(r.a_abs[outward]), plateau, rtol=1e-12)
    inner = abs(550.0 / 1000.0 - G * math.radians(3.0) / 2)
    np.testing.assert_allclose(np.abs(r.a_abs[inward]), inner, rtol=1e-12)
    assert r.peak_acceleration == pytest.approx(plateau, rel=1e-12)
    assert r.peak_acceleration_g == pytest.approx(0.0822, abs=5e-5)
    assert b.constant_acceleration == pytest.approx(plateau, rel=1e-15)


# --- frictionless free oscillation in the arc range --------------------------------------------

@pytest.mark.parametrize(
    "theta_u, R_m, beta, flat",
    [(0.0, 0.0, 0.0, True), (0.0, 0.2, 0.0, True), (0.0, 0.005, 0.3, True),
     (2.0, 0.0, 0.0, False), (2.0, 0.2, 0.45, False)],
    ids=["SRB-eq12", "IRM-eq15", "ARI-eq22", "SRB-eq11", "ARI-eq21"],
)
def test_frictionless_arc_period(theta_u, R_m, beta, flat):
    """Eqs (11)/(12), (14)/(15), (21)/(22) without friction are linear oscillators:
    ``M x'' + k x = 0`` after the pulse, so successive velocity zeros are ``pi sqrt(M/k)`` apart,
    with ``M = (1+3/8 R_m+beta) m`` and ``k = (1+R_m/2) m g/(2R)`` (both sloped) or
    ``(1+R_m) m g/(4R)`` (one flat). Tolerance 1e-9 relative: event times are located to
    round-off (~1e-15 s), accumulated over ~20 cycles of ~1 s.
    """
    b = make_bearing(m=1000.0, theta_u_deg=theta_u, theta_l_deg=3.0, F_D=0.0, R=0.1,
                     R_m=R_m, beta=beta)
    assert b.one_plate_flat is flat
    k = (1 + R_m) * 1000 * G / 0.4 if flat else (1 + R_m / 2) * 1000 * G / 0.2
    M = (1 + 0.375 * R_m + beta) * 1000
    r = simulate(b, pulse_then_free(0.02 * G, 0.05, 20.0, 0.01))
    assert r.peak_displacement < b.d  # stayed in the arc range
    rev = r.event_t[r.event_kind == 3]
    assert rev.size >= 20
    half = np.diff(rev[2:])
    np.testing.assert_allclose(half, math.pi * math.sqrt(M / k), rtol=1e-9)


# --- Coulomb decay ---------------------------------------------------------------------------

def test_coulomb_decay_per_half_cycle():
    """Free vibration with Coulomb friction in the arc range (eq 12): each half cycle the
    amplitude drops by exactly ``2 F_D / k`` and the half period stays ``pi sqrt(M/k)``;
    motion stops at the first extremum with ``k |x| <= F_D`` (stick, Section 2.2).
    Tolerance 1e-9 relative to the initial amplitude (closed-form steps, round-off only).
    """
    F_D = 5.0
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=F_D, R=0.1)
    k, M = b.k_arc, b.M
    r = simulate(b, pulse_then_free(0.03 * G, 0.04, 30.0, 0.01))
    ev = r.events
    t_free = 0.05
    ext = [e for e in ev if e.kind in ("reversal", "stick") and e.t > t_free]
    amps = np.abs([e.x for e in ext])
    assert amps.size >= 5
    drops = -np.diff(amps)
    np.testing.assert_allclose(drops[:-1], 2 * F_D / k, rtol=1e-9 * amps[0] / (2 * F_D / k))
    halves = np.diff([e.t for e in ext])
    np.testing.assert_allclose(halves, math.pi * math.sqrt(M / k), rtol=1e-9)
    assert ext[-1].kind == "stick"
    assert k * abs(ext[-1].x) <= F_D
    assert k * abs(ext[-2].x) > F_D
    assert r.x[-1] == ext[-1].x  # stays put after sticking


# --- stick and breakaway ----------------------------------------------------------------------

def test_breakaway_at_exact_instant():
    """Stick holds while ``|(1+R_m/2) m x_g''| <= F_D`` at x = 0 (Sections 2.2, 3.1). Under a
    ramp ``x_g'' = alpha t`` breakaway is at ``t* = F_D / ((1+R_m/2) m alpha)``, between samples.
    Tolerance 1e-12 relative: a linear equation solved in closed form.
    """
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1, R_m=0.005, beta=0.2)
    alpha = 0.7  # m/s^3
    dt = 0.013
    t = np.arange(0, 200) * dt
    r = simulate(b, SampledExcitation(dt, alpha * t))
    first = r.events[0]
    assert first.kind == "breakaway"
    assert first.t == pytest.approx(550.0 / ((1 + 0.0025) * 1000 * alpha), rel=1e-12)
    before = r.t < first.t
    assert np.all(r.x[before] == 0.0) and np.all(r.v[before] == 0.0)
    assert first.x == 0.0


def test_below_friction_never_moves(table1_kwargs):
    """A harmonic with ``m A_g < F_D`` can never break the bearing away: x stays exactly 0 and
    the transmitted acceleration is the ground's (no relative motion)."""
    b = make_bearing(**table1_kwargs)
    h = Harmonic(0.9 * 550.0 / 1000.0, 0.5, T=20.0)
    r = simulate(b, h)
    assert np.all(r.x == 0.0)
    assert r.event_t.size == 0
    assert r.peak_acceleration == pytest.approx(0.9 * 0.55, rel=1e-6)


# --- energy balance ---------------------------------------------------------------------------

def random_record(seed: int, n: int = 4000, dt: float = 0.01, pga_g: float = 0.4) -> SampledExcitation:
    """A broadband synthetic record (filtered noise with a build-up and decay envelope)."""
    rng = np.random.default_rng(seed)
    a = np.convolve(rng.standard_normal(n), np.ones(8) / 8, mode="same")
    t = np.arange(n) * dt
    a *= np.minimum(t / 3, 1) * np.exp(-np.maximum(t - 20, 0) / 5)
    return SampledExcitation(dt, a / np.abs(a).max() * pga_g * G, f"noise-{seed}")


@pytest.mark.parametrize(
    "R_m, beta, excitation",
    [(0.0, 0.0, "harmonic"), (0.005, 0.0, "harmonic"), (0.005, 0.24, "harmonic"),
     (0.2, 0.45, "record"), (0.005, 0.16, "record")],
    ids=["SRB-harm", "IRM-harm", "ARI-harm", "ARI-Rm0.2-rec", "ARI-rec"],
)
def test_energy_balance(table1_kwargs, R_m, beta, excitation):
    """Energy balance over a whole run: input work ``-c \\int x_g'' x_u' dt`` = friction
    dissipation ``\\int F_D |x_u'| dt`` + kinetic ``M v^2/2`` (roller rotation and inerter
    included in M) + potential ``\\int F_r dx``. Tolerance 1e-6 of the input work (the
    brief's requirement; the closed-form steps give ~1e-12)."""
    b = make_bearing(**table1_kwargs, R_m=R_m, beta=beta)
    exc = Harmonic(0.3 * G, 1.0) if excitation == "harmonic" else random_record(3)
    r = simulate(b, exc, store_history=False)
    lhs = r.input_work
    rhs = r.friction_work + r.kinetic_energy + r.potential_energy
    assert lhs > 0
    assert abs(lhs - rhs) <= 1e-6 * lhs
    assert r.potential_energy == pytest.approx(potential_energy(b, r.x_end))


# --- step convergence ---------------------------------------------------------------------

@pytest.mark.parametrize("beta", [0.0, 0.24])
def test_harmonic_sampling_convergence(table1_kwargs, beta):
    """Halving the sampling step of eq (16) (800 -> 1600 samples a cycle) changes the peaks by
    less than 1e-5 relative (the brief's requirement). The only approximation is the
    piecewise-linear sampling of the sine (error O(h^2))."""
    b = make_bearing(**table1_kwargs, R_m=0.005, beta=beta)
    r1 = simulate(b, Harmonic(0.3 * G, 1.0, samples_per_cycle=800), store_history=False)
    r2 = simulate(b, Harmonic(0.3 * G, 1.0, samples_per_cycle=1600), store_history=False)
    assert abs(r1.peak_acceleration / r2.peak_acceleration - 1) < 1e-5
    assert abs(r1.peak_displacement / r2.peak_displacement - 1) < 1e-5


def test_record_refinement_is_exact(table1_kwargs):
    """For a record the forcing *is* piecewise linear, so inserting the midpoints (the same
    forcing sampled twice as finely) must leave the response unchanged to round-off: the
    integrator has no step error. Tolerance 1e-10 relative (round-off over 4000 steps)."""
    b = make_bearing(**table1_kwargs, R_m=0.005, beta=0.24)
    rec = random_record(7)
    fine = np.interp(np.arange(2 * rec.accel.size - 1) * rec.dt / 2,
                     np.arange(rec.accel.size) * rec.dt, rec.accel)
    r1 = simulate(b, rec, store_history=False)
    r2 = simulate(b, SampledExcitation(rec.dt / 2, fine), store_history=False)
    assert r1.peak_acceleration == pytest.approx(r2.peak_acceleration, rel=1e-10)
    assert r1.peak_displacement == pytest.approx(r2.peak_displacement, rel=1e-10)
    assert r1.x_end == pytest.approx(r2.x_end, rel=1e-8, abs=1e-12)


@pytest.mark.parametrize("R_m, beta", [(0.0, 0.0), (0.005, 0.3)])
def test_touching_the_friction_threshold_is_no_motion(R_m, beta):
    """Sections 2.2, 3.1: the bearing breaks away only when the holding force *exceeds* F_D. A
    ground acceleration whose holding force reaches exactly F_D at one sample and falls back
    (c x_g'' = F_D at the peak) leaves it at rest: no event, x = 0 throughout, zero work."""
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1, R_m=R_m, beta=beta)
    peak = b.F_D / b.c
    for sign in (1.0, -1.0):
        acc = sign * np.array([0.0, 0.5 * peak, peak, 0.3 * peak, 0.0, -0.2 * peak, 0.0])
        r = simulate(b, SampledExcitation(0.01, acc))
        assert r.event_t.size == 0
        assert np.all(r.x == 0.0)
        assert r.input_work == 0.0 and r.friction_work == 0.0
