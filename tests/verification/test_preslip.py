"""Pre-slip friction (docs/model.md, "Pre-slip friction"): the elastic-perfectly-plastic friction
element of stiffness k_0 against an analytic solution, the energy balance, the independent
DOP853 reference (tests/verification/reference_ivp.py, ``reference_preslip``) and the ideal
Coulomb limit k_0 -> infinity."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from random_cases import bearings, random_record
from reference_ivp import reference_preslip

from srbdesign.core import Harmonic, SampledExcitation, _kernel, make_bearing, simulate
from srbdesign.core.kernel_contract import KernelState
from srbdesign.units import G

KINDS = {"stick": 1, "breakaway": 2, "enter_slope": 4, "enter_arc": 5}


def test_free_vibration_in_the_sloped_range():
    """Analytic: in the elastic regime in a sloped range (eq 20: F_r = F_slope, constant) with no
    ground motion, M x'' = -k_0 (x - x_a) - F_slope from rest at the anchor x_a (f_a = 0) is free
    vibration at w = sqrt(k_0/M) about x_a - F_slope/k_0:
    x(t) = x_a - (F_slope/k_0)(1 - cos w t), x' = -(F_slope/k_0) w sin w t (closed form).
    The element force stays within [-2 F_slope, 0], below F_D = 0.1 m g: no slip, no event.
    Tolerance 1e-9 of the amplitude F_slope/k_0 over 40 periods: the Taylor series is cut at
    2e-17 a sub-step, and ~2000 sub-steps add round-off of a few ulps each (seen: ~1e-12)."""
    b = make_bearing(m=1000.0, theta_l_deg=3.0, mu_star=0.1, R=0.1, friction_stiffness=1e6)
    k0, M = 1e6, b.M
    w = math.sqrt(k0 / M)
    xa, amp = 3.0 * b.d, b.F_slope / k0
    T = 40 * 2 * math.pi / w
    for n in (7, 101, 400):
        t = np.linspace(0.0, T * n / 400, n + 1)
        k = _kernel.integrate(t, np.zeros_like(t), M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False,
                              start=KernelState(0.0, xa, 0.0, 0, 1, 0, 0, xa, 0.0), k0=k0)
        te = float(t[-1])
        assert k.event_t.size == 0 and k.mode_end == 0 and k.zone_end == 1
        assert abs(k.x_end - (xa - amp * (1.0 - math.cos(w * te)))) <= 1e-9 * amp
        assert abs(k.v_end + amp * w * math.sin(w * te)) <= 1e-9 * amp * w
        # the acceleration's peak: F_slope/M at t = 0 (x'' = -(F_slope/M) cos w t, x_g'' = 0)
        assert k.peak_acceleration == pytest.approx(b.F_slope / M, rel=1e-12)
        assert k.peak_displacement == pytest.approx(xa, rel=1e-15)


def _reference(kw, b, k0, dt, a):
    return reference_preslip(m=kw["m"], theta_u_deg=kw["theta_u_deg"], theta_l_deg=kw["theta_l_deg"],
                             F_D=b.F_D, R=b.R, d=b.d, R_m=kw["R_m"], beta=kw["beta"], k0=k0,
                             record=dict(dt=dt, accel_mps2=a))


@settings(max_examples=6, deadline=None, derandomize=True, suppress_health_check=list(HealthCheck))
@given(kw=bearings, seed=st.integers(0, 10_000), pga=st.floats(0.1, 0.8),
       log_k0=st.floats(4.0, 6.5))
def test_against_the_reference(kw, seed, pga, log_k0):
    """The kernel against the independent DOP853 reference with the elastic-plastic element
    (rtol 1e-10, every event and sample a restart), on the random bearings and records of
    random_cases.py (150 samples at 0.01 s). Tolerance 1e-8 relative on the peaks (the records'
    reference test holds 1e-9 for the Coulomb element; the element's events are crossings of a
    third state f, located by solve_ivp to its own tolerance, ~1e-10), event kinds equal, event
    times to 1e-8 s."""
    a = random_record(seed, pga, 5)[:150]
    dt, k0 = 0.01, 10.0 ** log_k0
    b = make_bearing(**kw, friction_stiffness=k0)
    core = simulate(b, SampledExcitation(dt, a))
    ref = _reference(kw, b, k0, dt, a)
    assert core.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=1e-8)
    assert core.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=1e-8, abs=1e-14)
    ref_k = [KINDS[e[1]] for e in ref["events"]]
    assert core.event_kind.tolist() == ref_k
    np.testing.assert_allclose(core.event_t, [e[0] for e in ref["events"]], rtol=0, atol=1e-8)


@pytest.mark.parametrize("k0", [1e5, 1e7])
def test_energy_balance(k0):
    """Energy balance with the element's stored energy: the work of the ground W_in = friction
    dissipation (F_D |dx| while sliding; nothing while elastic) + kinetic + potential + element
    energy f^2/(2 k_0) at the end. Each term is integrated in closed form (the ground's work as a
    polynomial product): 1e-9 of W_in (seen ~1e-13)."""
    b = make_bearing(m=2000.0, theta_l_deg=3.0, mu_star=0.05, R=0.1, R_m=0.005, beta=0.4,
                     friction_stiffness=k0)
    r = simulate(b, SampledExcitation(0.01, random_record(4, 0.5, 5)))
    total = r.friction_work + r.kinetic_energy + r.potential_energy + r.friction_element_energy
    assert r.input_work > 0.0 and r.count("stick") > 0
    assert abs(r.input_work - total) <= 1e-9 * r.input_work


def test_stiff_element_tends_to_coulomb():
    """k_0 -> infinity: the displacement history tends to the ideal Coulomb one (the element's
    elastic excursions are 2 F_D/k_0). Measured on a random record (400 samples, 0.4 g): the
    peak displacement's distance to the Coulomb run is 8.8e-3, 2.2e-3, 5.9e-4, 1.7e-4 relative
    at k_0 = 1e8 ... 1e11 (~3.7x a decade: rate ~k_0^-0.57; the end displacement's ~k_0^-1);
    held below 1e-3 at 1e11 with a rate in (0.3, 1.2). The peak acceleration came to 1.0008 ...
    0.99998 of the Coulomb one here, but need not converge in general (the element rings
    undamped at sqrt(k_0/M) after each stick, with the amplitude of the Coulomb jump it
    replaces): it is held within twice the Coulomb one."""
    kw = dict(m=1000.0, theta_l_deg=3.0, mu_star=0.05, R=0.1, R_m=0.2, beta=0.5)
    exc = SampledExcitation(0.01, random_record(1, 0.4, 5))
    coulomb = simulate(make_bearing(**kw), exc)
    errors = []
    for k0 in (1e8, 1e9, 1e10, 1e11):
        r = simulate(make_bearing(**kw, friction_stiffness=min(k0, 1e10)), exc) if k0 <= 1e10 else None
        if r is None:  # beyond the option's range: the kernel itself
            b = make_bearing(**kw)
            t, ag = exc.samples()
            r = _kernel.integrate(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False, k0=k0)
        errors.append(abs(r.peak_displacement - coulomb.peak_displacement) / coulomb.peak_displacement)
        assert r.peak_acceleration <= 2.0 * coulomb.peak_acceleration
    assert all(e1 < e0 for e0, e1 in zip(errors, errors[1:]))
    assert errors[-1] < 1e-3
    rate = -math.log10(errors[-1] / errors[0]) / 3.0
    assert 0.3 < rate < 1.2


@pytest.mark.parametrize("k0", [1e5, 1e8])
def test_continuation_from_the_end_state(k0):
    """The kernel is causal: a run from a run's end state (its anchor included: KernelState
    anchor_x, anchor_f) over the further samples ends where the whole run ends, bit for bit (the
    residual check continues a record's run this way over its zero tail)."""
    b = make_bearing(m=1500.0, theta_l_deg=4.0, mu_star=0.06, R=0.2, R_m=0.005, beta=0.3)
    a = random_record(9, 0.5, 5)
    t = np.arange(a.size) * 0.01
    args = (b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
    whole = _kernel.integrate(t, a, *args, k0=k0)
    n = 211
    first = _kernel.integrate(t[:n], a[:n], *args, k0=k0)
    rest = _kernel.integrate(t[n - 1:], a[n - 1:], *args, k0=k0, start=first.end_state(float(t[n - 1])))
    assert abs(first.anchor_f_end) == b.F_D  # anchored by a stick before the split: the anchor matters
    assert (rest.x_end, rest.v_end, rest.mode_end, rest.zone_end, rest.anchor_x_end, rest.anchor_f_end) == \
        (whole.x_end, whole.v_end, whole.mode_end, whole.zone_end, whole.anchor_x_end, whole.anchor_f_end)
    assert max(first.peak_displacement, rest.peak_displacement) == whole.peak_displacement


@pytest.mark.parametrize("k0", [1e5, 1e6])
def test_exact_harmonic_against_the_reference(k0):
    """The exact eq (16) path with pre-slip friction (_ckernel_harmonic.inc.c + _ckernel_preslip.inc.c)
    against the DOP853 reference with the element under the exact sine (Table 1 ARI-SRB, beta =
    0.24, A_g = 0.3 g, T_g = 1 s, ramp 3 s, 8 s). Tolerance 1e-8 on the peaks (the harmonic
    reference tests hold 1e-5; the reference's rtol 1e-10 sets what agrees here: seen 2e-10),
    the same event log length."""
    kw = dict(theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.24)
    ref = reference_preslip(m=1000.0, k0=k0, harmonic=dict(A_g_mps2=0.3 * G, T_g=1.0, T_0=3.0, T=8.0), **kw)
    core = simulate(make_bearing(m=1000.0, **kw, friction_stiffness=k0), Harmonic(0.3 * G, 1.0, 3.0, 8.0))
    assert core.peak_acceleration == pytest.approx(ref["peak_acceleration_mps2"], rel=1e-8)
    assert core.peak_displacement == pytest.approx(ref["peak_displacement_m"], rel=1e-8)
    assert core.event_kind.tolist() == [KINDS[e[1]] for e in ref["events"]]
