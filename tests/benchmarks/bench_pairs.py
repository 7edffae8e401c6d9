"""Benchmark of two-component verification: prints times and ratios measured in one run.

    SRBDESIGN_SHARED=/path/to/shared python tests/benchmarks/bench_pairs.py [--pool]

The Section 4 design example (4 t, theta_l = 5 deg, 550 N per SRB, beta = 0.29375) verified on
all 32 shared horizontal pairs at the 12 orientations 0:180:15 deg, ARI-SRB and IRM-SRB
(768 pair runs, 1536 layer simulations). Reported: reading the 64 files; the whole sweep, warm
(wall and CPU time); the share of the 1-D kernel (both layers simulated, no resultant); and,
with ``--pool``, the same sweep in a 2-process pool. These machines are shared and noisy:
compare the ratios, not the absolute times.
"""

from __future__ import annotations

import csv
import math
import os
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from srbdesign.core import make_bearing, simulate
from srbdesign.core.bidirectional import angle_grid, make_pair, rotate, sweep_angles
from srbdesign.io import read_record

REPO = Path(__file__).resolve().parents[2]
PAIRS = Path(os.environ.get("SRBDESIGN_SHARED", REPO.parent / "shared")) / "records" / "pairs"
BEARING = make_bearing(m=4000.0, theta_l_deg=5.0, F_D=2200.0, R=0.1, R_m=0.005, beta=0.29375)
ANGLES = angle_grid(0.0, math.pi, math.radians(15))


def read_pairs():
    rows = list(csv.DictReader((PAIRS / "PAIRS.tsv").open(encoding="utf-8"), delimiter="\t"))
    out = []
    for row in rows:
        h1, h2 = read_record(PAIRS / row["file_h1"]), read_record(PAIRS / row["file_h2"])
        out.append(make_pair(h1.dt_s, h1.acceleration_mps2, h2.dt_s, h2.acceleration_mps2, (h1.name, h2.name)))
    return out


def sweep(pair):
    return sweep_angles(BEARING, pair, ANGLES)


def kernel_only(pairs):
    for pair in pairs:
        for angle in ANGLES:
            ex, ey = rotate(pair, angle)
            for b in (BEARING, BEARING.with_beta(0.0)):
                simulate(b, ex)
                simulate(b, ey)


def timed(fn, *args):
    w, c = time.perf_counter(), time.process_time()
    out = fn(*args)
    return time.perf_counter() - w, time.process_time() - c, out


def main() -> None:
    if not (PAIRS / "PAIRS.tsv").is_file():
        sys.exit(f"horizontal pairs not found at {PAIRS} (set SRBDESIGN_SHARED)")
    t_read, _, pairs = timed(read_pairs)
    print(f"read 64 files: {t_read:.2f} s ({sum(2 * p.npts for p in pairs)} samples)")
    [sweep(p) for p in pairs[:2]]                      # warm-up
    wall, cpu, results = timed(lambda: [sweep(p) for p in pairs])
    n = len(pairs) * len(ANGLES)
    print(f"sweep, 32 pairs x 12 angles x (ARI, IRM): {wall:.2f} s wall, {cpu:.2f} s CPU "
          f"({n} orientations, {4 * n} layer simulations); target < 5 s")
    k_wall, _, _ = timed(kernel_only, pairs)
    print(f"  of which the 1-D kernel (both layers, histories kept): {k_wall:.2f} s "
          f"= {k_wall / wall:.2f} of the sweep; resultant peaks the rest")
    worst = max(results, key=lambda s: s.worst.ari.resultant.acceleration)
    print(f"  largest ARI resultant: {worst.worst.ari.peak_resultant_acceleration_g:.4f} g "
          f"({worst.worst.ari.x.bearing.beta:g} beta, {worst.worst.ari.angle_deg:.0f} deg)")
    if "--pool" in sys.argv:
        with ProcessPoolExecutor(2) as pool:
            list(pool.map(sweep, pairs[:2]))           # start the workers
            p_wall, _, _ = timed(lambda: list(pool.map(sweep, pairs)))
        print(f"2-process pool: {p_wall:.2f} s wall = {p_wall / wall:.2f} of the serial sweep")


if __name__ == "__main__":
    main()
