"""Benchmark of vertical ground motion: a record run with its vertical against the same run
without it, measured in one run (a ratio, since these machines are noisy).

    python tests/benchmarks/bench_vertical.py

Cases: the design example's ARI-SRB (Table 1 bearing, R_m = 0.005, beta = 0.24) under each of
the shared PEER records that has a vertical (``../shared/records/vertical``; a synthetic 40 s
three-component record where absent), without the vertical, with it (friction ``constant``)
and with it (friction ``normal``); the C kernel. Runs in a plain install (no pytest needed).
"""

from __future__ import annotations

import csv
import dataclasses
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from srbdesign.core import SampledExcitation, make_bearing, simulate  # noqa: E402
from srbdesign.units import G  # noqa: E402

SHARED = Path(os.environ.get("SRBDESIGN_SHARED", HERE.parents[2] / "shared")) / "records"
BEARING = dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105, R_m=0.005, beta=0.24)


def records() -> list[tuple[str, float, np.ndarray, np.ndarray]]:
    """(id, dt, x_g'' [m/s^2], z_g'' [m/s^2] up) of every shared three-component record."""
    from srbdesign.io import read_at2

    table = SHARED / "vertical" / "VERTICALS.tsv"
    if not table.is_file():
        rng = np.random.default_rng(5)
        a, z = (np.convolve(rng.standard_normal(8001), np.ones(10) / 10, mode="same") for _ in range(2))
        return [("synthetic", 0.005, a / np.abs(a).max() * 0.4 * G, z / np.abs(z).max() * 0.3 * G)]
    peer = {r["id"]: r["file"] for r in csv.DictReader((SHARED / "peer" / "MANIFEST.tsv").open(), delimiter="\t")}
    out = []
    for row in csv.DictReader(table.open(), delimiter="\t"):
        h = read_at2(SHARED / "peer" / peer[row["id"].split("+")[0]])
        v = read_at2(SHARED / "vertical" / row["file_up"])
        n = min(len(h.acceleration_g), len(v.acceleration_g))
        sign = -1.0 if "DWN" in row["file_up"] else 1.0
        out.append((row["id"], h.dt_s, np.asarray(h.acceleration_g[:n]) * G,
                    sign * np.asarray(v.acceleration_g[:n]) * G))
    return out


def run_all(b, cases, vertical: bool) -> float:
    t0 = time.perf_counter()
    for _id, dt, a, z in cases:
        simulate(b, SampledExcitation(dt, a, vertical=z if vertical else None), store_history=False)
    return time.perf_counter() - t0


def main() -> None:
    cases = records()
    b = make_bearing(**BEARING)
    bn = dataclasses.replace(b, friction_model="normal")
    runs = {"without": (b, False), "constant": (b, True), "normal": (bn, True)}
    times: dict[str, list[float]] = {k: [] for k in runs}
    for bb, vert in runs.values():  # warm-up
        run_all(bb, cases, vert)
    for _ in range(7):  # interleaved, so that load changes hit all three alike
        for name, (bb, vert) in runs.items():
            times[name].append(run_all(bb, cases, vert))
    med = {k: statistics.median(v) for k, v in times.items()}
    samples = sum(a.size for _i, _dt, a, _z in cases)
    print(f"{len(cases)} three-component records ({samples} samples), design-example ARI-SRB, C kernel:")
    print(f"  without the vertical: {med['without'] * 1e3:.1f} ms")
    for k in ("constant", "normal"):
        print(f"  with it, friction {k}: {med[k] * 1e3:.1f} ms ({med[k] / med['without']:.2f}x)")


if __name__ == "__main__":
    main()
