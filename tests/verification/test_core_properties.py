"""Property-based checks of the integrator over random bearings and random records (hypothesis).

For any admissible bearing and any piecewise-linear ground motion the closed-form kernel must
finish (no stall), keep the energy balance of eqs (20)-(22) to 1e-6 of the input work (the
brief's figure), never let the velocity change sign without a velocity-zero event, and keep
|x_u|, |x_u'|, |x_u''| and |x_u'' + x_g''| within the peaks it reports.

The arc-range step writes x_u as a particular solution of size ~4 R mu* plus a sinusoid, so its
absolute round-off is ~1e-16 x 4 R mu*; for motions of a few nanometres that is 1e-7 of the
travel (seen: 2.4e-7 relative at 4e-8 m). Below a micron of travel the balance is therefore
checked against the work of friction over one micron instead.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from random_cases import bearings, random_record

from srbdesign.core import SampledExcitation, make_bearing, simulate
from srbdesign.units import G


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(kw=bearings, seed=st.integers(0, 2**32 - 1), pga=st.floats(0.02, 1.5),
       dt=st.sampled_from([0.001, 0.005, 0.02, 0.1]), smooth=st.integers(1, 12))
def test_random_bearings_and_records(kw, seed, pga, dt, smooth):
    a = random_record(seed, pga, smooth)
    b = make_bearing(**kw)
    r = simulate(b, SampledExcitation(dt, a))
    # energy balance (closed-form work and dissipation)
    rhs = r.friction_work + r.kinetic_energy + r.potential_energy
    scale = max(r.input_work, b.F_D * 1e-6, 1e-12)
    assert abs(r.input_work - rhs) <= 1e-6 * scale
    # histories within the reported peaks
    assert np.all(np.abs(r.x) <= r.peak_displacement * (1 + 1e-12) + 1e-15)
    assert np.all(np.abs(r.a_abs) <= r.peak_acceleration * (1 + 1e-12) + 1e-15)
    assert np.all(np.abs(r.v) <= r.peak_velocity * (1 + 1e-12) + 1e-15)
    # x_u'' = a_abs - x_g'' (x_g'' linear between samples); the subtraction costs ~1e-16 of |x_g''|
    rel = r.a_abs - np.interp(r.t, np.arange(a.size) * dt, a)
    assert np.all(np.abs(rel) <= r.peak_relative_acceleration * (1 + 1e-12) + 1e-12 * pga * G)
    # the velocity never changes sign between two history points without passing through zero
    v = r.v
    assert not np.any(v[1:] * v[:-1] < 0)
