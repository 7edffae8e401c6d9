"""The force-jump warning proposes the d where the restoring forces really meet.

The meeting point is computed here independently: the paper's arc-range and sloped-range
restoring forces (the bracketed terms of eqs 13-15 / 20-22 that multiply x_u or sgn x_u) are
written out term by term and their difference is bisected, instead of using the closed form
of :func:`srbdesign.core.models.meeting_arc_range`.
"""

from __future__ import annotations

import math

import pytest

from srbdesign.core.models import continuous_arc_range, make_bearing, meeting_arc_range, restoring_force
from srbdesign.units import G


def paper_forces(m, theta_u, theta_l, R, R_m):
    """(arc-range force at x, sloped-range force) from eqs (13)-(15), (20)-(22) [N]."""
    sloped = 0.5 * m * G * (theta_u + theta_l) + 0.5 * R_m * m * G * theta_l   # eqs (13), (20)
    if theta_u == 0.0 or theta_l == 0.0:
        def arc(x):
            return (1.0 + R_m) * m * G * x / (4.0 * R)                        # eqs (15), (22)
    else:
        def arc(x):
            return (1.0 + 0.5 * R_m) * m * G * x / (2.0 * R)                  # eqs (14), (21)
    return arc, sloped


def bisect_meeting(m, theta_u, theta_l, R, R_m):
    arc, sloped = paper_forces(m, theta_u, theta_l, R, R_m)
    lo, hi = 0.0, 1.0                      # arc(0) < sloped < arc(1 m) for these bearings
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if arc(mid) < sloped else (lo, mid)
    return 0.5 * (lo + hi)


# two `analyze harmonic` cases whose restoring forces jump at d: (theta_u, theta_l) [deg], R_m, and the
# meeting d [m] as the warning prints it (6 digits)
JUMP_CASES = [((1.0, 8.0), 0.3, 0.017302), ((5.0, 0.0), 0.3, 0.013426)]


@pytest.mark.parametrize("angles, R_m, d_printed", JUMP_CASES, ids=["both-sloped", "one-flat"])
def test_warning_proposes_meeting_point(angles, R_m, d_printed):
    """The warning's d is where k d = F_slope; bisection of the paper's forces agrees to 1e-12
    relative (bisection to 2^-200 m, so round-off of the force expressions only); the printed
    value is met to its printed 6 digits (+-5e-7 m)."""
    tu, tl = (math.radians(a) for a in angles)
    b = make_bearing(m=1000.0, theta_u_deg=angles[0], theta_l_deg=angles[1], mu_star=0.0561,
                     R=0.1, R_m=R_m, beta=0.2937)
    d_ref = bisect_meeting(1000.0, tu, tl, 0.1, R_m)
    assert meeting_arc_range(0.1, tu, tl, R_m) == pytest.approx(d_ref, rel=1e-12)
    assert d_ref == pytest.approx(d_printed, abs=5e-7)
    assert len(b.warnings) == 1
    assert f"d = {d_ref:.5g} m would make it continuous for R = 0.1 m" in b.warnings[0]
    # the bearing rebuilt with the proposed d has no jump (to round-off) and no warning
    fixed = make_bearing(m=1000.0, theta_u_deg=angles[0], theta_l_deg=angles[1], mu_star=0.0561,
                         R=0.1, d=meeting_arc_range(0.1, tu, tl, R_m), R_m=R_m)
    assert fixed.force_jump < 1e-12 and fixed.warnings == ()
    # the alternative R for the d in use meets the forces too (k is proportional to 1/R)
    R_alt = 0.1 * b.d / meeting_arc_range(0.1, tu, tl, R_m)
    assert meeting_arc_range(R_alt, tu, tl, R_m) == pytest.approx(b.d, rel=1e-12)


def test_meeting_point_without_roller_mass_is_the_srb_continuity():
    """R_m = 0: eqs (13)-(15) reduce to (10)-(12), so the meeting point is continuous_arc_range."""
    for tu, tl in ((0.0, 0.05), (0.02, 0.03), (0.04, 0.0)):
        assert meeting_arc_range(0.1, tu, tl) == pytest.approx(continuous_arc_range(0.1, tu, tl), rel=1e-15)


@pytest.mark.parametrize("angles", [(0.0, 5.0), (2.0, 3.0)], ids=["one-flat", "both-sloped"])
def test_restoring_force_is_the_paper_force(angles):
    """F_r(x) equals the paper's bracketed restoring terms on either side of d and is odd
    (exact expressions, tolerance 1e-14 relative for the different order of operations)."""
    tu, tl = (math.radians(a) for a in angles)
    b = make_bearing(m=1000.0, theta_u_deg=angles[0], theta_l_deg=angles[1], R=0.1, d=0.012, R_m=0.2)
    arc, sloped = paper_forces(1000.0, tu, tl, 0.1, 0.2)
    for x in (0.0, 0.003, 0.012, 0.0125, 0.05):
        expected = arc(x) if x <= 0.012 else sloped
        assert restoring_force(b, x) == pytest.approx(expected, rel=1e-14, abs=0.0)
        assert restoring_force(b, -x) == -restoring_force(b, x)
