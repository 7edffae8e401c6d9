"""The one friction conversion (srbdesign.core.models.friction_forms): F_D per bearing, the
total F_D of eq (10) and mu* = F_D / (m g) of Section 2.3.2, and the layers above that use it."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from srbdesign.core.models import friction_forms, make_bearing
from srbdesign.design.results import BearingSpec, design_of_bearing, summary_of
from srbdesign.units import G


def test_the_papers_values():
    """Section 2.3.2 / Table 1: m = 1 ton, F_D = 550 N gives mu* = 0.0561 (the paper rounds to
    4 decimals: tolerance half a unit of the last, 5e-5). Section 4's design example: four SRBs
    of 550 N each share F_D = 2200 N over m = 4 ton, the same mu*."""
    one = friction_forms(1000.0, per_bearing=550.0)
    assert one.total == 550.0 and one.mu_star == pytest.approx(0.0561, abs=5e-5)
    four = friction_forms(4000.0, 4, per_bearing=550.0)
    assert four.total == 2200.0  # 550 x 4 is exact in binary
    assert four.mu_star == pytest.approx(0.0561, abs=5e-5)


@settings(max_examples=200, deadline=None, derandomize=True, database=None)
@given(m=st.floats(1.0, 1e6), srbs=st.integers(1, 50),
       per=st.one_of(st.just(0.0), st.floats(1e-3, 1e6)))
def test_forms_agree_and_the_given_form_is_kept(m, srbs, per):
    """Each form from each other: the form given comes back bit for bit, and the others agree
    to a few ulps (two roundings per conversion: rel 1e-14). Forces from 1 mN (subnormal ones,
    below 1e-308 N, lose relative precision and are no friction of any bearing)."""
    a = friction_forms(m, srbs, per_bearing=per)
    assert a.per_bearing == per and a.total == per * srbs and a.mu_star == per * srbs / (m * G)
    b = friction_forms(m, srbs, total=a.total)
    assert b.total == a.total and b.per_bearing == pytest.approx(per, rel=1e-14, abs=0.0)
    c = friction_forms(m, srbs, mu_star=a.mu_star)
    assert c.mu_star == a.mu_star and c.total == pytest.approx(a.total, rel=1e-14, abs=0.0)


@pytest.mark.parametrize("given", [{}, {"per_bearing": 1.0, "total": 2.0},
                                   {"total": 2.0, "mu_star": 0.1}])
def test_exactly_one_form(given):
    with pytest.raises(ValueError, match="exactly one"):
        friction_forms(1000.0, 2, **given)


def test_the_layers_use_it():
    """The core Bearing, a design's bearing block and its summary give the same numbers as
    friction_forms (bit for bit: they call it)."""
    bearing = make_bearing(m=4000.0, theta_l_deg=5.0, mu_star=0.0561, R=0.1)
    f = friction_forms(4000.0, 4, total=bearing.F_D)
    assert bearing.F_D == friction_forms(4000.0, mu_star=0.0561).total
    assert bearing.mu_star == f.mu_star
    spec = design_of_bearing(bearing, target_g=0.1, srbs=4).bearing
    assert (spec.F_D_N, spec.F_D_total_N, spec.mu_star) == (f.per_bearing, f.total, f.mu_star)
    block = BearingSpec(mass_kg=4000.0, srbs=4, theta_u_deg=0.0, theta_l_deg=5.0, F_D_N=550.0,
                        F_D_total_N=None, mu_star=None, arc_radius_m=0.1, arc_range_m=None,
                        roller_mass_ratio=0.0, beta=0.0)
    summary = summary_of(block)
    assert summary["F_D_total_N"] == 2200.0 and summary["F_D_N"] == 550.0
    assert summary["mu_star"] == friction_forms(4000.0, 4, per_bearing=550.0).mu_star
