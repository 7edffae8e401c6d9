"""Section 3.3 of the paper (Figures 20, 21): ARI-SRB against IRM-SRB on the real records.

Needs ../shared/records/peer (skipped, naming the path, where absent). The paper gives signs and
trends, not numbers (its averages are not reported here), so these tests check signs and orderings.
"""

from __future__ import annotations

import pytest

from records_fixtures import require_peer_dir
from srbdesign.core import make_bearing
from srbdesign.design import verify_records
from srbdesign.design.results import design_of_bearing
from srbdesign.io import resolve_records

pytestmark = pytest.mark.shared

BETAS = (0.45, 0.24, 0.16, 0.10)


@pytest.fixture(scope="module")
def section33():
    rs = resolve_records(["all"], require_peer_dir())
    b = make_bearing(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005)
    out = {}
    for beta in BETAS:
        check = verify_records(design_of_bearing(b.with_beta(beta), target_g=0.0822), rs.records)
        out[beta] = {r.id: r.to_dict() for r in check.records}
    return out


def test_all_42_records_available(section33):
    assert len(section33[0.45]) == 42


def test_R_d_positive_and_growing_with_beta(section33):
    """'All the calculations of R_d are positive ... under all the ground motion records for each
    ARI-SRB model'; 'increasing the value of beta is helpful for displacement control'."""
    for rid in section33[0.45]:
        rd = [section33[beta][rid]["R_d_pct"] for beta in BETAS]
        assert all(x > 0 for x in rd), (rid, rd)
        assert rd[0] > rd[1] > rd[2] > rd[3], (rid, rd)


def test_R_a_positive_except_FF7(section33):
    """'All the calculations of R_a are positive except when beta = 0.24, 0.16 and 0.1 under FF-7'."""
    for beta in BETAS:
        negative = sorted(rid for rid, r in section33[beta].items() if r["R_a_pct"] <= 0)
        assert negative == ([] if beta == 0.45 else ["FF-7"]), (beta, negative)


def test_roller_leaves_arc_range(section33):
    """'The peak displacement responses ... under all the ground motion records ... exceed d'.
    One exception here: FF-22 (TCU088 EW, PGV 0.14 m/s, the smallest of all) peaks at
    0.0095 m < d = 0.0105 m for the IRM-SRB, and lower for the ARI-SRBs. The paper's statement
    does not hold for this file; see docs/validation.md (notes)."""
    for beta in BETAS:
        inside = sorted(rid for rid, r in section33[beta].items()
                        if not (r["left_arc_range"] and r["irm_left_arc_range"]))
        assert inside == ["FF-22"], (beta, inside)
