"""Events closer than half an ulp of the current time never stall the integrator.

Found on FF-22 (Chi-Chi TCU088 EW) scaled by 8.4865 under the Section 3.3 bearing: at
t = 34.7296 s, stuck in the sloped range, the holding force H = c f + F_r was 2.3 nN short of
-F_D (above the round-off tolerance, 1.6 nN) while it changed by -0.86 MN/s, so breakaway came
2.7e-15 s later, less than half an ulp of t (7.1e-15 s): t + tau rounded back to t, where the
slip regime is (rightly) not yet pushed in its direction and the bearing sticks again, at the
same time, under the same forcing, 100,000 times ("the integrator made no progress"). The
kernels now take such an event at the next representable time (an error below one ulp).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from reference_ivp import reference_simulate

from records_fixtures import require_peer_dir
from srbdesign.core import SampledExcitation, _kernel, _pykernel, make_bearing, simulate

TABLE1 = dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105)


def sub_ulp_breakaway(b, i=6945, dt=0.005, short_N=2e-9, rise=5.0):
    """A record that holds the stuck bearing ``short_N`` [N] below breakaway at the sample
    ``t_i`` and then ramps the ground acceleration by ``rise`` [m/s^2] in one step ``dt`` [s],
    so steeply that breakaway is due less than half an ulp of ``t_i`` later."""
    n = i + 40
    t = np.arange(n, dtype=float) * dt
    a_i = (b.F_D - short_N) / b.c
    ag = np.zeros(n)
    ag[i] = a_i
    ag[i + 1:] = a_i + rise
    return t, ag


def test_breakaway_below_half_an_ulp_is_taken_at_the_next_time():
    b = make_bearing(m=1000.0, **TABLE1)
    t, ag = sub_ulp_breakaway(b)
    i = 6945
    ti = float(t[i])
    # the case is the one that stalled: the force gap exceeds the stick test's tolerance (eq 10
    # holding force at rest in the arc range, x = 0: H = c f), so no breakaway at t_i itself,
    # and the linear crossing time of the kernel rounds back to t_i
    gap = b.F_D - b.c * ag[i]
    assert gap > 1e-12 * (b.F_D + abs(b.c * ag[i]))
    tau = gap / (b.c * (ag[i + 1] - ag[i]) / (t[i + 1] - ti))
    assert tau > 0.0 and ti + tau == ti
    for run in (_kernel.integrate, _pykernel.integrate):
        k = run(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
        assert k.status == _kernel.STATUS_OK
        assert k.event_kind[0] == _kernel.EV_BREAKAWAY
        # one ulp after t_i: the first time at which the breakaway has happened
        assert k.event_t[0] == math.nextafter(ti, math.inf)
    # and the motion after it is the physical one: against the independent DOP853 reference
    # (its own breakaway search), peaks to 1e-9 as in test_against_reference.py
    core = simulate(b, SampledExcitation(t[1] - t[0], ag))
    ref = reference_simulate(m=1000.0, **TABLE1, record=dict(dt=t[1] - t[0], accel_mps2=ag))
    assert core.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=1e-9)
    assert core.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=1e-9)
    assert [e.kind for e in core.events] == [e[1] for e in ref["events"]]


@pytest.mark.shared
@pytest.mark.parametrize("beta", [0.0, 0.1])
def test_ff22_scaled_runs_through(beta):
    """The reported case: FF-22 x 8.4865 (PGA 4.4 g), Section 3.3 bearing (R_m = 0.005), both
    kernels run to the end and agree (1e-12, as test_kernel_agreement.py)."""
    from srbdesign.io import resolve_record

    rec = resolve_record("FF-22", require_peer_dir())
    a = rec.acceleration_mps2 * 8.4865
    b = make_bearing(m=1000.0, **TABLE1, R_m=0.005, beta=beta)
    t = np.arange(a.size, dtype=float) * rec.dt_s
    c = _kernel.integrate(t, a, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
    p = _pykernel.integrate(t, a, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
    assert c.status == p.status == _kernel.STATUS_OK
    assert p.peak_displacement == pytest.approx(c.peak_displacement, rel=1e-12)
    assert np.array_equal(c.event_kind, p.event_kind)


@pytest.mark.parametrize("kernel", ["c", "python"])
@pytest.mark.parametrize("m, R, T_g", [(125.0, 0.021484375, 1.53125), (100.0, 0.5, 1.0), (1000.0, 0.1, 0.4)])
def test_a_sine_whose_peak_just_reaches_friction_runs_through(monkeypatch, kernel, m, R, T_g):
    """Exact eq (16) path with m A_g = F_D (A_g = mu* g; found by hypothesis, m = 125 kg,
    R = 0.0215 m): at each peak the holding force c f reaches F_D within round-off (1 ulp above,
    inside tol_H) while turning back. The stick step's root finder takes g(0) >= 0, and a g(0)
    of -1 ulp made it report a breakaway at once that slip_restart refused: sub-steps of 1 ulp,
    ~1e7 of them across the peak, "the integrator made no progress" (the first case; the other
    two hold the same condition at other masses and periods). Now the run finishes in both
    kernels, and the bearing does not move: the force never exceeds friction by more than
    round-off, so the peak displacement is round-off (bound 1e-15 d, seen ~1e-29 d)."""
    from srbdesign.core import Harmonic
    from srbdesign.units import G

    if kernel == "c" and _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    monkeypatch.setenv("SRBDESIGN_KERNEL", kernel)
    mu = 0.1
    b = make_bearing(m=m, theta_u_deg=0.5, theta_l_deg=1.0, mu_star=mu, R=R, R_m=0.0, beta=0.0)
    r = simulate(b, Harmonic(mu * G, T_g, 2 * T_g, 6 * T_g, samples_per_cycle=200))
    assert r.peak_displacement <= 1e-15 * b.d
