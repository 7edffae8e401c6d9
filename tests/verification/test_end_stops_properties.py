"""Property-based checks of the end stops over random bearings, stops and records (hypothesis),
as tests/verification/test_core_properties.py does without them: the kernel finishes (no
stall), keeps the energy balance with the stop terms (W_in = KE + PE + E_f + W_stop) to 1e-9 of
the input work (seen ~1e-14; the looser bound covers motions of a few nanometres, see that
file), never lets the velocity change sign between history points, keeps every history value
within its reported peak, the stop force included, and never lets the stop pull.
"""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st
from random_cases import bearings, random_record

from srbdesign.core import SampledExcitation, make_bearing, simulate
from srbdesign.core.stops import make_stop
from srbdesign.units import G


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(kw=bearings, seed=st.integers(0, 2**32 - 1), pga=st.floats(0.1, 1.5),
       dt=st.sampled_from([0.001, 0.005, 0.02]), smooth=st.integers(1, 12),
       stroke=st.floats(0.2, 3.0), stiffness=st.floats(2.0, 6.0), zeta=st.sampled_from([0.0, 0.02, 0.3, 1.0, 3.0]))
def test_random_bearings_stops_and_records(kw, seed, pga, dt, smooth, stroke, stiffness, zeta):
    a = random_record(seed, pga, smooth)
    b = make_bearing(**kw)
    # the stroke relative to the arc range, the stiffness relative to the weight per metre
    b = b.with_stop(make_stop(stroke * b.d, 10**stiffness * b.m * G, damping=zeta))
    r = simulate(b, SampledExcitation(dt, a))
    rhs = r.friction_work + r.kinetic_energy + r.potential_energy + r.stop_work
    scale = max(r.input_work, b.F_D * 1e-6, 1e-12)
    assert abs(r.input_work - rhs) <= 1e-9 * scale
    assert r.stop_dissipated_energy >= -1e-9 * scale
    assert np.all(np.abs(r.x) <= r.peak_displacement * (1 + 1e-12) + 1e-15)
    assert np.all(np.abs(r.a_abs) <= r.peak_acceleration * (1 + 1e-12) + 1e-15)
    assert np.all(np.abs(r.v) <= r.peak_velocity * (1 + 1e-12) + 1e-15)
    assert np.all(r.stop_force <= r.peak_stop_force * (1 + 1e-12) + 1e-9)
    assert not np.any(r.v[1:] * r.v[:-1] < 0)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(kw=bearings, A_g=st.floats(0.1, 1.5), T_g=st.floats(0.2, 3.0), stroke=st.floats(0.2, 3.0),
       stiffness=st.floats(2.0, 6.0), zeta=st.sampled_from([0.0, 0.02, 0.3, 1.0, 3.0]))
@example(kw=dict(m=100.0, theta_u_deg=0.0, theta_l_deg=1.0, mu_star=0.0, R=1.0, R_m=0.0, beta=0.0),
         A_g=1.0, T_g=2.0, stroke=1.0, stiffness=6.0, zeta=3.0)
@example(kw=dict(m=125.0, theta_u_deg=0.5, theta_l_deg=1.0, mu_star=0.1, R=0.021484375, R_m=0.0, beta=0.0),
         A_g=0.1, T_g=1.53125, stroke=1.0, stiffness=2.0, zeta=0.0)
def test_random_bearings_stops_and_exact_sines(kw, A_g, T_g, stroke, stiffness, zeta):
    """The same on the exact eq (16) path (a short ramp and 6 cycles). The explicit example
    (found by hypothesis) holds a stiff, overdamped stop (c_s/M ~ 1.9e4 /s) for ~74 % of the last
    knot interval: ~146 000 sub-steps of 1/lambda, which the stall guard once refused as "no
    progress"; it now counts sub-steps at the fastest rate (``fastest_rate``) too. The second
    (also found by hypothesis) has m A_g = F_D: a sine's peak that reaches friction within
    round-off stalled the stick step (tests/verification/test_no_stall.py)."""
    from srbdesign.core import Harmonic

    b = make_bearing(**kw)
    b = b.with_stop(make_stop(stroke * b.d, 10**stiffness * b.m * G, damping=zeta))
    r = simulate(b, Harmonic(A_g * G, T_g, 2 * T_g, 6 * T_g, samples_per_cycle=200))
    rhs = r.friction_work + r.kinetic_energy + r.potential_energy + r.stop_work
    assert abs(r.input_work - rhs) <= 1e-9 * max(r.input_work, b.F_D * 1e-6, 1e-12)
    assert np.all(np.abs(r.a_abs) <= r.peak_acceleration * (1 + 1e-12) + 1e-15)
    assert np.all(r.stop_force <= r.peak_stop_force * (1 + 1e-12) + 1e-9)
    assert not np.any(r.v[1:] * r.v[:-1] < 0)
