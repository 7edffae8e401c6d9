"""The paper's harmonic-excitation results (Sections 2.3, 3.2.1 and 4), reproduced.

The paper reads these numbers off its figures (Figure 11) or reports them rounded, so the
tolerances are those of a read-off: +-0.02 on beta for Section 3.2.1 (the brief's figure), and
+-0.01 on the design example's beta = 0.295 (reported to three decimals, found by the paper's
own search whose tolerance is not stated). Values the paper does not report in this copy are not used.
"""

from __future__ import annotations

import math

import pytest

from srbdesign.core import Harmonic, make_bearing, simulate
from srbdesign.core.beta_search import find_max_beta
from srbdesign.core.eq10 import solve_eq10
from srbdesign.units import G

TABLE1 = dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105)


def test_irm_peaks_grow_with_roller_mass():
    """Section 2.3.2 (Figure 5c, d): with A_g = 0.3 g, T_g = 1 s, the IRM-SRB's peak acceleration
    and displacement grow with R_m, and exceed the SRB's 0.0822 g."""
    peaks = []
    for R_m in (0.0, 0.1, 0.2, 0.3, 0.4, 0.5):
        r = simulate(make_bearing(**TABLE1, R_m=R_m), Harmonic(0.3 * G, 1.0), store_history=False)
        peaks.append((r.peak_acceleration_g, r.peak_displacement))
    acc, disp = zip(*peaks)
    assert all(b > a for a, b in zip(acc, acc[1:]))
    assert all(b > a for a, b in zip(disp, disp[1:]))
    assert all(a > 0.0822 for a in acc[1:])


def test_irm_peak_acceleration_independent_of_long_periods():
    """Section 2.3.4: for T_g >= 0.4 s the roller is in the sloped range and the peak
    acceleration no longer depends on T_g (within 1 %, a read-off of Figure 7c); for
    T_g <= 0.3 s the roller stays in the arc range and the IRM-SRB peak is below 0.0822 g."""
    b = make_bearing(**TABLE1, R_m=0.2)
    long = [simulate(b, Harmonic(0.3 * G, T), store_history=False) for T in (1.0, 2.0, 4.0)]
    a = [r.peak_acceleration_g for r in long]
    assert max(a) / min(a) - 1 < 0.01
    short = simulate(b, Harmonic(0.3 * G, 0.3), store_history=False)
    assert not short.left_arc_range
    assert short.peak_acceleration_g < 0.0822


def test_ari_peak_falls_then_rises_with_beta():
    """Section 3.2.1 (Figure 11): the ARI-SRB peak acceleration first falls, then rises with beta."""
    b = make_bearing(**TABLE1, R_m=0.005)
    h = Harmonic(0.3 * G, 1.0)
    acc = [simulate(b.with_beta(beta), h, store_history=False).peak_acceleration_g
           for beta in (0.0, 0.1, 0.2, 0.3, 0.45)]
    i_min = acc.index(min(acc))
    assert 0 < i_min < len(acc) - 1
    assert all(x > y for x, y in zip(acc[:i_min], acc[1:i_min + 1]))
    assert all(y > x for x, y in zip(acc[i_min:], acc[i_min + 1:]))


def test_ari_peak_displacement_falls_with_beta():
    """Section 3.2.1 (Figure 12) and conclusion (2): peak displacement is inversely related to beta."""
    b = make_bearing(**TABLE1, R_m=0.005)
    h = Harmonic(0.3 * G, 1.0)
    d = [simulate(b.with_beta(beta), h, store_history=False).peak_displacement
         for beta in (0.0, 0.1, 0.2, 0.3, 0.45)]
    assert all(y < x for x, y in zip(d, d[1:]))


@pytest.mark.parametrize("A_g, beta_paper", [(0.2, 0.45), (0.3, 0.24), (0.4, 0.16), (0.6, 0.10)])
def test_section_321_maximum_beta(A_g, beta_paper):
    """Section 3.2.1: with the Table 1 bearing and R_m = 0.005, T_g = 1 s, the largest beta keeping
    the peak at or below 0.0822 g is about 0.45, 0.24, 0.16, 0.10 for A_g = 0.2, 0.3, 0.4, 0.6 g
    (read off Figure 11: +-0.02)."""
    b = make_bearing(**TABLE1, R_m=0.005)
    res = find_max_beta(b, Harmonic(A_g * G, 1.0), 0.0822 * G)
    assert res.beta == pytest.approx(beta_paper, abs=0.02)
    assert res.best.peak_acceleration <= 0.0822 * G
    assert res.best.left_arc_range


def test_design_example_section4():
    """Section 4: 4 t on four SRBs, PGA demand 0.4 g, target 0.1 g -> theta_u = 0, theta_l = 5 deg,
    F_D = 550 N per SRB, and beta = 0.295 under eq (16) with T_g = 0.5 s (within 0.01)."""
    sol = solve_eq10(target=0.1 * G, m=4000.0, n_srbs=4)
    assert math.degrees(sol.theta_u) == 0.0
    assert math.degrees(sol.theta_l) == pytest.approx(5.0, abs=1e-12)
    assert sol.F_D_per_bearing == pytest.approx(550.0, rel=1e-12)
    assert sol.mu_star == pytest.approx(0.0561, abs=5e-5)  # the paper's rounding
    b = make_bearing(m=4000.0, theta_l_deg=5.0, F_D=sol.F_D_total, R=0.1, R_m=0.005)
    res = find_max_beta(b, Harmonic(0.4 * G, 0.5), 0.1 * G)
    assert res.beta == pytest.approx(0.295, abs=0.01)
