"""Command-line options override a design file's values (verify, Section 4 step 3); no function
changes the design it is given."""

from __future__ import annotations

import math

import pytest

from srbdesign.design import apply_overrides, load_design, size


@pytest.fixture(scope="module")
def design():
    return size(pga=0.4, target=0.1, mass=4000.0, srbs=4)


def test_no_options_no_change(design):
    new, changed = apply_overrides(design, {})
    assert changed == [] and new == design


def test_beta_and_target_override(design):
    new, changed = apply_overrides(design, {"beta": 0.1, "target": 0.12})
    assert new.bearing.beta == 0.1 and new.beta == 0.1 and new.target_g == 0.12
    assert any(c.startswith("beta: ") for c in changed) and any(c.startswith("target_g: ") for c in changed)
    assert design.bearing.beta != 0.1 and design.harmonic_check is not None  # the original is not modified


def test_slope_override_rederives_arc_range(design):
    """A new slope without a new d: d follows from R again (continuity, d = 2 R theta_l)."""
    new, _ = apply_overrides(design, {"theta_l": 4.0})
    b = new.model()
    assert b.d == pytest.approx(2 * 0.1 * math.radians(4.0))
    assert b.warnings == ()


def test_friction_overrides(design):
    new, _ = apply_overrides(design, {"friction": 500.0})
    assert new.bearing.F_D_total_N == pytest.approx(2000.0)  # per SRB x 4
    new, _ = apply_overrides(design, {"friction_ratio": 0.05})
    assert new.bearing.F_D_total_N == pytest.approx(0.05 * 4000 * 9.81)
    assert new.bearing.F_D_N == pytest.approx(0.05 * 4000 * 9.81 / 4)


def test_overridden_design_is_consistent_and_rereads(design, tmp_path):
    """A design written back after overrides: top-level keys follow the bearing, the sizing
    blocks that described the old bearing are set aside, and read_design accepts it."""
    from srbdesign.design.design_file import read_design, write_design

    new, changed = apply_overrides(design, {"theta_l": 3.0})
    doc = new.to_dict()
    assert doc["theta_l_deg"] == 3.0 and doc["bearing"]["theta_l_deg"] == 3.0
    assert doc["constant_acceleration_g"] == pytest.approx(math.radians(3) / 2 + doc["mu_star"])
    assert "harmonic_check" not in doc and "theta_l_deg" in doc["sizing_before_changes"]["note"]
    write_design(doc, tmp_path / "d.yaml")
    again = read_design(tmp_path / "d.yaml")
    assert again["bearing"]["arc_range_m"] == pytest.approx(2 * 0.1 * math.radians(3.0))


def test_friction_and_ratio_together_is_an_error(design):
    from srbdesign.errors import ParameterError

    with pytest.raises(ParameterError, match="only one of them"):
        apply_overrides(design, {"friction": 500.0, "friction_ratio": 0.05})


def test_mu_star_design_with_new_mass_keeps_mu_star(tmp_path):
    """A design file giving friction only as mu*: a --mass override keeps mu* (F_D follows the
    new mass); the total is derived once, from the overridden block."""
    p = tmp_path / "d.yaml"
    p.write_text("pga_g: 0.4\ntarget_g: 0.1\nbearing:\n  mass_kg: 1000\n  theta_u_deg: 0\n"
                 "  theta_l_deg: 5\n  mu_star: 0.0561\n  arc_radius_m: 0.1\n  arc_range_m: 0.0174533\n"
                 "  roller_mass_ratio: 0.005\n  beta: 0.3\n")
    new, _ = apply_overrides(load_design(p), {"mass": 2000.0})
    b = new.model()
    assert b.F_D == pytest.approx(0.0561 * 2000 * 9.81)
