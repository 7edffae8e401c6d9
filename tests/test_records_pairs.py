"""The 32 shared horizontal pairs: every file reads, NPTS and DT as PAIRS.tsv says,
and each pair verifies with the resultant between its bounds.

Source: ``../shared/records/pairs/PAIRS.tsv`` (NPTS and DT of AT2 line 4, PGA = max |value|).
"""

from __future__ import annotations

import csv
import math

import pytest

from records_fixtures import SHARED
from srbdesign.core import make_bearing
from srbdesign.core.bidirectional import make_pair, simulate_pair
from srbdesign.io import read_record

PAIRS_DIR = SHARED / "records" / "pairs"


ROWS = (list(csv.DictReader((PAIRS_DIR / "PAIRS.tsv").open(encoding="utf-8"), delimiter="\t"))
        if (PAIRS_DIR / "PAIRS.tsv").is_file() else [])
MISSING = pytest.mark.skipif(not ROWS, reason=f"horizontal pairs not found at {PAIRS_DIR}")


def pair_rows() -> list:
    """pytest params, one per PAIRS.tsv row (id = the pair's ID); one skipping param if absent."""
    if not ROWS:
        return [pytest.param(None, id="no-shared", marks=MISSING)]
    return [pytest.param(row, id=row["id"]) for row in ROWS]


@MISSING
def test_there_are_32_pairs_of_64_files():
    files = {r["file_h1"] for r in ROWS} | {r["file_h2"] for r in ROWS}
    assert len(ROWS) == 32 and len(files) == 64


@pytest.mark.shared
@pytest.mark.parametrize("row", pair_rows())
def test_pair_reads_with_npts_dt_and_pga_of_the_table(row):
    """NPTS exact, DT exact (both from line 4), PGA to the table's 4 decimals; unequal lengths
    (FF-4, FF-6, NF-2) are padded to the longer one with a note."""
    h1, h2 = read_record(PAIRS_DIR / row["file_h1"]), read_record(PAIRS_DIR / row["file_h2"])
    assert (h1.npts, h2.npts) == (int(row["npts_h1"]), int(row["npts_h2"]))
    assert h1.dt_s == h2.dt_s == float(row["dt_s"])
    assert h1.pga_g == pytest.approx(float(row["pga_h1_g"]), abs=5e-5)
    assert h2.pga_g == pytest.approx(float(row["pga_h2_g"]), abs=5e-5)
    pair = make_pair(h1.dt_s, h1.acceleration_mps2, h2.dt_s, h2.acceleration_mps2, (h1.name, h2.name))
    assert pair.npts == max(h1.npts, h2.npts)
    assert len(pair.notes) == (h1.npts != h2.npts)


@pytest.mark.shared
@pytest.mark.parametrize("row", pair_rows()[::4])
def test_real_pair_resultant_between_layer_peak_and_root_sum_square(row):
    """The design example on real pairs at an oblique angle (triangle inequalities, 1e-12 round-off)."""
    h1, h2 = read_record(PAIRS_DIR / row["file_h1"]), read_record(PAIRS_DIR / row["file_h2"])
    pair = make_pair(h1.dt_s, h1.acceleration_mps2, h2.dt_s, h2.acceleration_mps2, (h1.name, h2.name))
    bearing = make_bearing(m=4000.0, theta_l_deg=5.0, F_D=2200.0, R=0.1, R_m=0.005, beta=0.29375)
    pr = simulate_pair(bearing, pair, math.radians(35))
    for res, px, py in ((pr.resultant.acceleration, pr.x.peak_acceleration, pr.y.peak_acceleration),
                        (pr.resultant.displacement, pr.x.peak_displacement, pr.y.peak_displacement)):
        assert max(px, py) <= res <= math.hypot(px, py) * (1 + 1e-12)
