"""End stops (docs/end-stops.md): analytic impacts, the stiff-stop limit, the energy balance with
the stop's terms, and the two kernels bit-identical.

Sources:
- a free impact on a linear spring (undamped): the contact is half a period of ``M x'' = -k_s x``
  from ``x' = v0``, so the peak force is ``v0 sqrt(k_s M)``, the contact lasts ``pi sqrt(M/k_s)``,
  the peak penetration is ``v0 sqrt(M/k_s)`` and the rebound is ``v0``;
- with a Kelvin-Voigt damper that never pulls, contact ends where ``k_s delta + c_s delta' = 0``;
  solving the damped oscillator there gives a rebound ``e v0`` with
  ``e = exp(-zeta (pi - 2 asin zeta)/sqrt(1 - zeta^2))`` (docs/end-stops.md, Restitution), which
  :func:`srbdesign.core.stops.zeta_of_restitution` inverts;
- ``M`` of eq (20) includes the inerter's inertance ``b = beta m``: the mass that strikes.

The bearing has flat plates (theta = 0, a huge R: the flat limit of eqs 21/22, followed to round-off
by the arc step, tests/verification/test_flat_limit.py) and no friction, so that a ground pulse
sets it coasting at ``v0`` onto the stop with no other force. Tolerance 1e-13 relative: the
contact is the oscillator's Taylor series to 2e-17 a term and every event is refined to round-off
(seen: at most 4e-16); 1e-13 allows libm differences of a few ulps between platforms.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from srbdesign.core import SampledExcitation, _kernel, simulate
from srbdesign.core.models import Bearing, make_bearing
from srbdesign.core.stops import (
    anagnostopoulos_zeta,
    make_stop,
    restitution_of_zeta,
    zeta_of_restitution,
)
from srbdesign.errors import ParameterError

RTOL = 1e-13
M_KG = 4000.0
D_S = 0.05


def flat_bearing(beta: float = 0.0, stop=None) -> Bearing:
    """Flat plates, no friction: between impacts nothing acts on the bearing. (A slope of
    1 mrad on the lower plate, which a Bearing needs, acts only beyond the 10 m arc range; in
    it the force k_arc x_u, k_arc = m g / (4 R) at R = 1e300 m, is below 1e-295 N.)"""
    return Bearing(M_KG, 0.0, 1e-3, 0.0, 1e300, 10.0, 0.0, beta, (), stop)


def pulse(A: float = 2.0, dt: float = 0.01, n_on: int = 10, n: int = 300) -> SampledExcitation:
    """x_g'' = -A for n_on steps, then linear to 0 over one step and 0 after: v0 = (c/M) A (n_on + 1/2) dt."""
    a = np.zeros(n)
    a[: n_on + 1] = -A
    return SampledExcitation(dt, a)


def first(r, kind: str):
    code = {v: k for k, v in _kernel.EVENT_NAMES.items()}[kind]
    i = int(np.flatnonzero(r.event_kind == code)[0])
    return float(r.event_t[i]), float(r.event_x[i]), float(r.event_v[i])


@pytest.fixture(params=["c", "python"])
def kernel(request, monkeypatch):
    if request.param == "c" and _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    monkeypatch.setenv(_kernel.ENV, request.param)
    return request.param


@pytest.mark.parametrize("beta", [0.0, 0.7])
@pytest.mark.parametrize("k_s", [1e6, 1e8])
def test_undamped_impact(kernel, beta, k_s):
    b = flat_bearing(beta, make_stop(D_S, k_s))
    r = simulate(b, pulse())
    M = b.M  # (1 + beta) m: the inertance strikes too
    assert M == pytest.approx((1.0 + beta) * M_KG, rel=1e-15)
    t_in, x_in, v0 = first(r, "stop_impact")
    t_out, x_out, v_out = first(r, "stop_release")
    assert x_in == D_S and x_out == D_S
    assert v0 == pytest.approx(b.c / M * 2.0 * 10.5 * 0.01, rel=RTOL)  # the pulse's velocity
    assert r.peak_impact_velocity == pytest.approx(v0, rel=RTOL)
    assert r.peak_stop_force == pytest.approx(v0 * math.sqrt(k_s * M), rel=RTOL)
    assert t_out - t_in == pytest.approx(math.pi * math.sqrt(M / k_s), rel=RTOL)
    assert v_out == pytest.approx(-v0, rel=RTOL)
    assert r.peak_displacement - D_S == pytest.approx(v0 * math.sqrt(M / k_s), rel=1e-9)  # delta ~ 1e-3 of D_s
    # the stop returns what it took: its work over a whole contact is zero to round-off
    assert abs(r.stop_work) <= 1e-13 * 0.5 * M * v0 * v0


@pytest.mark.parametrize("e", [0.9, 0.5, 0.2, 0.05])
def test_restitution(kernel, e):
    k_s = 1e7
    b = flat_bearing(0.3, make_stop(D_S, k_s, restitution=e))
    r = simulate(b, pulse())
    _, _, v0 = first(r, "stop_impact")
    t_out, x_out, v_out = first(r, "stop_release")
    assert x_out > D_S  # released where F_s = 0, before |x| returns to D_s
    assert v_out == pytest.approx(-e * v0, rel=RTOL)
    # it coasts from stop to stop, each impact taking a factor e off the speed; the stops
    # took the kinetic energy lost (n impacts, free at the end)
    n = r.impacts
    assert n >= 1 and r.stop_contact_end == 0
    assert abs(r.v_end) == pytest.approx(e**n * v0, rel=n * RTOL)
    assert r.stop_work == pytest.approx(0.5 * b.M * v0 * v0 * (1 - e ** (2 * n)), rel=1e-12)


def test_restitution_relation():
    for e in (1.0, 0.99, 0.7, 0.3, 0.135335283236613, 0.01, 1e-4):
        zeta = zeta_of_restitution(e)
        assert restitution_of_zeta(zeta) == pytest.approx(e, rel=1e-14)
    assert restitution_of_zeta(1.0) == pytest.approx(math.exp(-2.0), rel=1e-15)
    # continuous across zeta = 1 (critical damping)
    assert restitution_of_zeta(1.0 - 1e-9) == pytest.approx(restitution_of_zeta(1.0 + 1e-9), rel=1e-7)
    # the classical relation (a contact that may pull) damps less for the same e
    assert anagnostopoulos_zeta(0.5) < zeta_of_restitution(0.5)
    with pytest.raises(ParameterError, match="restitution"):
        make_stop(0.1, 1e6, restitution=1.5)
    with pytest.raises(ParameterError, match="not both"):
        make_stop(0.1, 1e6, restitution=0.5, damping=0.1)


def test_stiff_stop_limit(kernel):
    """As k_s grows the peak displacement tends to D_s, as v0 sqrt(M/k_s)."""
    over = []
    for k_s in (1e6, 1e8, 1e10, 1e12):
        b = flat_bearing(0.0, make_stop(D_S, k_s))
        r = simulate(b, pulse())
        v0 = r.peak_impact_velocity
        over.append(r.peak_displacement - D_S)
        assert over[-1] == pytest.approx(v0 * math.sqrt(b.M / k_s), rel=1e-13 * D_S / over[-1] + 1e-13)
    assert all(b < a / 9.9 for a, b in zip(over, over[1:]))  # 10x per factor 100 in k_s
    assert over[-1] < 1e-3 * D_S


def random_cases(n, seed=7):
    rng = np.random.default_rng(seed)
    for i in range(n):
        b = make_bearing(m=rng.uniform(500, 20000), theta_l_deg=rng.uniform(1, 8),
                         theta_u_deg=rng.choice([0.0, 2.0]), mu_star=rng.uniform(0, 0.12),
                         R=rng.uniform(0.3, 3), R_m=rng.choice([0.0, 0.005]), beta=rng.uniform(0, 0.5))
        a = np.cumsum(rng.normal(0, 0.6, 1500))
        a -= np.linspace(a[0], a[-1], a.size)
        a *= rng.uniform(2, 6) / np.abs(a).max()
        # stops beyond and inside the arc range, soft to stiff, undamped to overdamped
        D = rng.uniform(0.4, 2.0) * b.d
        k_s = 10 ** rng.uniform(4, 8) * b.m / 1000.0
        stop = make_stop(D, k_s, damping=[0.0, 0.05, 0.3, 1.0, 2.5][i % 5])
        yield i, b.with_stop(stop), SampledExcitation(0.01, a)


@pytest.mark.parametrize("i,bearing,record", list(random_cases(12)), ids=lambda v: str(v) if isinstance(v, int) else "")
def test_energy_balance_with_stops(kernel, i, bearing, record):
    """W_in = KE + PE + E_f + W_stop (dissipated + stored), each in closed form, to 1e-12 of W_in:
    the series and work integrals are exact to round-off (seen: below 1.3e-14)."""
    r = simulate(bearing, record)
    assert r.impacts > 0
    rhs = r.kinetic_energy + r.potential_energy + r.friction_work + r.stop_dissipated_energy + r.stop_stored_energy
    assert abs(r.input_work - rhs) <= 1e-12 * r.input_work
    assert r.stop_dissipated_energy >= -1e-12 * r.input_work
    # histories within the reported peaks, the stop force included
    assert np.all(np.abs(r.a_abs) <= r.peak_acceleration * (1 + 1e-12))
    assert np.all(r.stop_force <= r.peak_stop_force * (1 + 1e-12) + 1e-9)
    assert not np.any(r.v[1:] * r.v[:-1] < 0)


def test_kernels_bit_identical():
    if _kernel.c_kernel_error() is not None:
        pytest.skip(_kernel.c_kernel_error())
    import os

    fields = list(_kernel.KernelResult.__dataclass_fields__)
    for _, b, rec in random_cases(12, seed=3):
        t, ag = rec.samples()
        out = []
        for which in ("c", "python"):
            os.environ[_kernel.ENV] = which
            try:
                out.append(_kernel.integrate(t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, True, 0.0,
                                             b.stop.kernel(b.M)))
            finally:
                del os.environ[_kernel.ENV]
        c, p = out
        assert c.n_impacts > 0
        for f in fields:
            assert np.array_equal(np.asarray(getattr(c, f)), np.asarray(getattr(p, f))), f


def test_stick_against_the_stop(kernel):
    """A steady push onto the stop: it comes to rest pressed on it, held by friction, with
    |c A - k_s delta| <= F_D (Sections 2.2, 3.1 with the stop's spring in the holding force)."""
    F_D, k_s, A = 800.0, 2e6, 1.5
    b = Bearing(M_KG, 0.0, 1e-3, F_D, 1e300, 10.0, 0.0, 0.0, (), make_stop(D_S, k_s, damping=0.4))
    r = simulate(b, SampledExcitation(0.01, np.full(600, -A)))
    assert r.v_end == 0.0 and r.stop_contact_end == 1
    delta = r.x_end - D_S
    assert abs(b.c * A - k_s * delta) <= F_D * (1 + 1e-12)
    assert r.count("stick") >= 1
    rhs = r.kinetic_energy + r.potential_energy + r.friction_work + r.stop_work
    assert abs(r.input_work - rhs) <= 1e-12 * r.input_work


def test_no_stop_no_keys():
    """Without a stop nothing of it shows: no stop keys, no stop events, zero stop results."""
    b = make_bearing(m=1000.0, theta_l_deg=3.0, F_D=550.0, R=0.1)
    r = simulate(b, pulse(A=3.0, n=200))
    s = r.summary()
    assert not {"impacts", "peak_stop_force_N", "stop_energy_J"} & set(s)
    assert "stop_impact" not in s["events"]
    assert r.impacts == 0 and r.stop_work == 0.0


def harmonic_cases():
    """Eq (16) ramps onto stops: inside and beyond the arc range, undamped to overdamped."""

    rng = np.random.default_rng(2)
    for i in range(6):
        b = make_bearing(m=4000.0, theta_l_deg=rng.uniform(1, 8), theta_u_deg=rng.uniform(0, 5),
                         mu_star=rng.uniform(0, 0.1), R=rng.uniform(0.3, 3), beta=rng.uniform(0, 0.4))
        stop = make_stop(rng.uniform(0.5, 2.0) * b.d, 10 ** rng.uniform(5, 7.5),
                         damping=[0.0, 0.05, 0.3, 1.0, 2.5, 0.1][i])
        kw = dict(A_g=rng.uniform(2, 5), T_g=rng.uniform(0.5, 2), T=8.0, T_0=2.0)
        yield b.with_stop(stop), kw


@pytest.mark.parametrize("bearing,kw", list(harmonic_cases()), ids=[f"case{i}" for i in range(6)])
def test_exact_harmonic_with_stops(bearing, kw):
    """The exact eq (16) path with stops: the same as the finely sampled sine (20000 samples a
    cycle: the piecewise-linear sampling error, O(h^2), is ~1e-8 there; seen <= 6e-8, bound 1e-6),
    the energy balance to 1e-12, and C = Python bit for bit."""
    from srbdesign.core import Harmonic

    exact = simulate(bearing, Harmonic(**kw))
    rhs = exact.kinetic_energy + exact.potential_energy + exact.friction_work + exact.stop_work
    assert abs(exact.input_work - rhs) <= 1e-12 * exact.input_work
    fine = simulate(bearing, Harmonic(**kw, samples_per_cycle=20000, exact=False), store_history=False)
    assert exact.impacts == fine.impacts
    for name in ("peak_acceleration", "peak_displacement", "peak_stop_force", "stop_work"):
        a, b = getattr(exact, name), getattr(fine, name)
        assert abs(a - b) <= 1e-6 * max(abs(a), 1e-30) or a == b == 0.0, name
    if _kernel.c_kernel_error() is None:
        import os

        os.environ[_kernel.ENV] = "python"
        try:
            py = simulate(bearing, Harmonic(**kw))
        finally:
            del os.environ[_kernel.ENV]
        for f in ("t", "x", "v", "a_abs", "event_t", "event_kind", "peak_acceleration", "input_work",
                  "friction_work", "stop_work", "peak_stop_force", "impacts", "x_end", "v_end"):
            assert np.array_equal(np.asarray(getattr(exact, f)), np.asarray(getattr(py, f))), f
