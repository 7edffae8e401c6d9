"""Analytic checks of the velocity and relative-acceleration peaks, max |x_u'| and max |x_u''|.

The inerter force is b x_u'' (eq 19), so the design checks need max |x_u''| as exactly as the
acceleration peak: interior extrema of the closed form and both one-sided values at events.
Both cases are a frictionless bearing in the arc range, M x'' + k x = -c f (eqs 21/22, F_D = 0),
whose solution from rest is known in closed form.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import Harmonic, SampledExcitation, make_bearing, simulate


@pytest.fixture
def frictionless():
    """Table 1 geometry, R_m = 0.005, beta = 0.24 (an ARI-SRB), no friction."""
    return make_bearing(m=1000.0, theta_l_deg=3.0, mu_star=0.0, R=0.1, d=0.0105, R_m=0.005, beta=0.24)


def test_ramp_then_constant_ground_acceleration_is_exact(frictionless):
    """f rises linearly from 0 to f0 over dt, then stays: piecewise linear, so the kernel is exact.

    On [0, dt] x = -(c f0 / (k dt)) (t - sin(w t) / w); after dt, x = -c f0 / k + C cos + D sin
    with C = x(dt) + c f0 / k, D = x'(dt) / w, so max |x'| = w sqrt(C^2 + D^2) and
    max |x''| = w^2 sqrt(C^2 + D^2) (on [0, dt], w dt < pi/2, both stay below these).
    dt = 0.23 arc periods puts the extrema between samples: the sample values alone fall short
    by ~5e-4, the closed-form interior extrema must find them. Tolerance 1e-12: each sub-step is
    closed form, so only round-off (~1e-16 per step over ~60 steps) separates the two.
    """
    b = frictionless
    M, c, k = b.M, b.c, b.k_arc
    w = math.sqrt(k / M)
    dt = 0.23 * b.arc_period
    x1 = -(c / (k * dt)) * (dt - math.sin(w * dt) / w)  # per unit f0
    v1 = -(c / (k * dt)) * (1.0 - math.cos(w * dt))
    amp = math.hypot(x1 + c / k, v1 / w)
    f0 = 0.5 * b.d / (c / k + amp)  # max |x| <= c f0 / k + amp f0 = d / 2: stays in the arc range
    a = np.full(60, f0)
    a[0] = 0.0
    r = simulate(b, SampledExcitation(dt, a))
    assert r.peak_displacement < b.d
    assert r.peak_velocity == pytest.approx(w * amp * f0, rel=1e-12, abs=0)
    assert r.peak_relative_acceleration == pytest.approx(w * w * amp * f0, rel=1e-12, abs=0)
    assert np.abs(r.v).max() < r.peak_velocity * (1 - 1e-5)  # found between the samples


def test_harmonic_from_rest_with_commensurate_frequencies(frictionless):
    """Eq (16) without ramp (T_0 = 0), f = A_g sin(W t), with W = w / 3.

    From rest x = X (sin W t - (W / w) sin w t), X = -(c A_g / M) / (w^2 - W^2) = -c A_g / (8 M W^2).
    Then x'' = X W^2 (3 sin 3 W t - sin W t), whose maximum modulus 4 |X| W^2 = c A_g / (2 M) is
    reached at W t = 3 pi / 2; x' = 4 X W cos(W t) sin^2(W t), maximum 8 |X| W / (3 sqrt 3)
    = c A_g / (3 sqrt(3) M W).

    The kernel is exact for the piecewise-linear interpolation of the sine, which differs from it
    by O((W h)^2): the error falls by 4 when the samples per cycle double (checked), and the
    Richardson extrapolation (4 e_1600 - e_800) / 3 removes that term, leaving O((W h)^4) ~ 4e-9
    at 800 samples a cycle; tolerance 5e-8. The exact harmonic path (the default) has no sampling
    error: round-off, 1e-12.
    """
    b = frictionless
    M, c = b.M, b.c
    W = math.sqrt(b.k_arc / M) / 3.0
    A_g = 0.5 * b.d / ((4.0 / 3.0) * c / (8.0 * M * W * W))  # max |x| = (4/3)|X| = d / 2
    exact = {"peak_relative_acceleration": c * A_g / (2.0 * M),
             "peak_velocity": c * A_g / (3.0 * math.sqrt(3.0) * M * W)}
    T_g = 2.0 * math.pi / W
    runs = {n: simulate(b, Harmonic(A_g, T_g, 0.0, 3.0 * T_g, samples_per_cycle=n, exact=False),
                        store_history=False)
            for n in (800, 1600)}
    closed = simulate(b, Harmonic(A_g, T_g, 0.0, 3.0 * T_g), store_history=False)
    for name, value in exact.items():
        assert getattr(closed, name) == pytest.approx(value, rel=1e-12, abs=0), name
        e800, e1600 = (getattr(runs[n], name) / value - 1.0 for n in (800, 1600))
        assert 3.8 < e800 / e1600 < 4.2, (name, e800, e1600)  # second order in h
        assert abs((4.0 * e1600 - e800) / 3.0) < 5e-8, (name, e800, e1600)
    assert runs[1600].peak_displacement < b.d
