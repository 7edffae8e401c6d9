"""A huge arc radius is a flat surface: the arc-range step stays accurate as its
stiffness k = (1 + R_m/2) m g/(2R) (eq 21) or (1 + R_m) m g/(4R) (eq 22) goes to zero.

The flat-surface reference runs the same excitation through the sloped-range step of eq (20)
with zero slope force and d = 0 (for sampled forcing a cubic per step, a different code path
from the arc step): a Coulomb slider, M x'' = -F_D sgn(x') - c x_g''. With R (and so
d = R (theta_u + theta_l)) growing the peaks must converge to it, and the energy balance hold at
every R; on both paths, eq (16) sampled and exact.
"""

import math

import pytest

from srbdesign.core import _kernel, make_bearing, simulate
from srbdesign.core.excitation import Harmonic
from srbdesign.core.models import MAX_R
from srbdesign.errors import ParameterError
from srbdesign.units import G

EXPONENTS = range(-1, 201, 10)
CASES = {"both-sloped": (2.0, 3.0, 0.0561), "one-flat": (2.0, 0.0, 0.02)}


@pytest.fixture(scope="module", params=[(c, e) for c in CASES for e in (False, True)],
                ids=[f"{c}-{'exact' if e else 'sampled'}" for c in CASES for e in (False, True)])
def flat_case(request):
    case, exact = request.param
    theta_u, theta_l, mu = CASES[case]
    h = Harmonic(0.3 * G, 1.0, exact=exact)
    b0 = make_bearing(m=1000.0, theta_u_deg=theta_u, theta_l_deg=theta_l, mu_star=mu, R=0.1,
                      R_m=0.1, beta=0.2)
    if exact:
        t, ag = h.knots()
        flat = _kernel.integrate_harmonic(t, ag, h.A_g, h.T_g, h.ramp_time, b0.M, b0.c, b0.F_D, 1.0,
                                          0.0, 0.0, False)
    else:
        t, ag = h.samples()
        flat = _kernel.integrate(t, ag, b0.M, b0.c, b0.F_D, 1.0, 0.0, 0.0, False)
    return theta_u, theta_l, mu, h, flat


@pytest.mark.parametrize("exponent", EXPONENTS, ids=lambda e: f"R=1e{e}")
def test_huge_radius_converges_to_the_flat_surface(flat_case, exponent):
    theta_u, theta_l, mu, h, flat = flat_case
    b = make_bearing(m=1000.0, theta_u_deg=theta_u, theta_l_deg=theta_l, mu_star=mu,
                     R=10.0**exponent, R_m=0.1, beta=0.2)
    r = simulate(b, h, store_history=False)
    # energy balance of the closed-form work and dissipation integrals: round-off (seen: 1e-13
    # of the input work over the sweep); 1e-11 leaves room for the 160,000 steps' accumulation
    balance = r.input_work - r.friction_work - r.kinetic_energy - r.potential_energy
    assert abs(balance) <= 1e-11 * r.input_work
    # the restoring force k x perturbs the slider's acceleration by at most w^2 |x|, so its
    # displacements and accelerations relatively by O(w^2 T^2) over the duration T
    # (w^2 = k/M); seen: 1.6e-10 at R = 1e9 where w^2 T^2 = 1.7e-4, 8e-14 from R = 1e19 on.
    # Round-off: 1e-12.
    tol = (b.k_arc / b.M) * h.duration**2 + 1e-12
    if exponent >= 9:
        assert r.peak_displacement == pytest.approx(flat.peak_displacement, rel=tol, abs=0)
        assert r.peak_acceleration == pytest.approx(flat.peak_acceleration, rel=tol, abs=0)
    assert math.isfinite(r.peak_displacement) and r.input_work > 0.0


def test_radius_beyond_the_limit_is_refused():
    with pytest.raises(ParameterError, match=r"R \(arc radius\) = 1e\+301: expected at most 1e\+300 m"):
        make_bearing(m=1000.0, theta_l_deg=3.0, mu_star=0.05, R=1e301)
    make_bearing(m=1000.0, theta_l_deg=3.0, mu_star=0.05, R=MAX_R)
