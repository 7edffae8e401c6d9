"""Benchmark of the end stops (docs/end-stops.md): a record run with impacts against the same run
without stops, ratios measured in one run.

    python tests/benchmarks/bench_stops.py

The paper's design example (4 t, beta 0.2937; Section 4) on the near-fault PEER record NF-14
(where present; its free run moves 1.08 m) and on a 40 s synthetic record scaled to 0.6 g, each
without stops and with stops at 0.10 m (k_s = 5e6 N/m, e = 0.5), histories off (as in sizing and
verification) and on. The target of the brief: the run with impacts within 1.5x of the one
without. These machines are noisy: compare the ratios, not the absolute times.
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from srbdesign.core import SampledExcitation, make_bearing, simulate  # noqa: E402
from srbdesign.core.stops import make_stop  # noqa: E402
from srbdesign.units import G  # noqa: E402

PEER_DIR = Path(os.environ.get("SRBDESIGN_SHARED", HERE.parents[2] / "shared")) / "records" / "peer"


def best_of(fn, repeat=7):
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def records():
    rng = np.random.default_rng(5)
    a = np.convolve(rng.standard_normal(8001), np.ones(10) / 10, mode="same")
    yield "synthetic 40 s, 0.6 g", SampledExcitation(0.005, a / np.abs(a).max() * 0.6 * G)
    hits = sorted(PEER_DIR.glob("NF-14_*.AT2")) if PEER_DIR.is_dir() else []
    if hits:
        from srbdesign.io import read_record

        rec = read_record(hits[0])
        yield f"NF-14 ({rec.npts} points)", SampledExcitation(rec.dt_s, rec.acceleration_mps2)


def main() -> None:
    from srbdesign.core import _kernel

    bearing = make_bearing(m=4000.0, theta_u_deg=0.0, theta_l_deg=3.5, mu_star=0.0561, R=0.1,
                           R_m=0.005, beta=0.2937)
    stops = bearing.with_stop(make_stop(0.10, 5e6, restitution=0.5))
    print(f"kernel: {_kernel.backend()}")
    for name, exc in records():
        for store in (False, True):
            free = best_of(lambda exc=exc, store=store: simulate(bearing, exc, store_history=store))
            hit = best_of(lambda exc=exc, store=store: simulate(stops, exc, store_history=store))
            r = simulate(stops, exc, store_history=False)
            print(f"{name}, histories {'on ' if store else 'off'}: without stops {free * 1e3:.2f} ms, "
                  f"with stops {hit * 1e3:.2f} ms ({r.impacts} impacts, peak stop force "
                  f"{r.peak_stop_force:.3g} N): ratio {hit / free:.2f} (target <= 1.5)")


if __name__ == "__main__":
    main()
