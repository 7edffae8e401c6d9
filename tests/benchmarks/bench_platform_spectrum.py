"""Benchmark of the platform spectra: prints times and ratios measured in one run.

    python tests/benchmarks/bench_platform_spectrum.py [--quick]

The 42 PEER records (../shared/records/peer) on the design example (size --pga 0.4 --target
0.1 --mass 4000 --srbs 4), ARI-SRB and IRM-SRB: the platform spectra of all 84 runs at the 100
default periods (5 % damping) with the compiled filter, against the same runs' kernel time
(with histories), the `records spectrum` of the 42 ground motions (numpy, the same 100 periods)
the numpy twin of the filter (on a few runs, scaled), and the peaks also taken inside the
intervals (subdivide 4). The goal is the first under 1 s on
this machine. These machines are noisy: compare the ratios, not the absolute times. Runs in a
plain install (no pytest needed).
"""

from __future__ import annotations

import os
import statistics
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
PEER_DIR = Path(os.environ.get("SRBDESIGN_SHARED", HERE.parents[2] / "shared")) / "records" / "peer"


def median_time(fn, repeat):
    """Median wall time [s] of ``repeat`` calls (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(quick: bool) -> None:
    import srbdesign
    from srbdesign.core import SampledExcitation, simulate
    from srbdesign.core import platform_spectrum as ps
    from srbdesign.core.spectrum import default_periods, response_spectrum
    from srbdesign.io.lookup import resolve_records

    if not PEER_DIR.is_dir():
        sys.exit(f"the shared PEER records are not at {PEER_DIR} (set SRBDESIGN_SHARED)")
    records = resolve_records(["all"], PEER_DIR).records
    bearing = srbdesign.size(pga=0.4, target=0.1, mass=4000, srbs=4).model()
    periods = default_periods()
    runs = []

    def kernel():
        runs.clear()
        for r in records:
            exc = SampledExcitation(r.dt_s, r.acceleration_mps2, r.name)
            runs.append(simulate(bearing, exc))
            runs.append(simulate(bearing.with_beta(0.0), exc))

    repeat = 1 if quick else 3
    t_kernel = median_time(kernel, repeat)
    rows = sum(r.t.size for r in runs)
    print(f"{len(records)} records, {len(runs)} runs (ARI-SRB, IRM-SRB), {rows} rows, {periods.size} periods; "
          f"filter: {ps.filter_backend()}")
    t_spec = median_time(lambda: [ps.history_spectrum(r.t, r.a_abs, periods) for r in runs], repeat)
    c0 = time.process_time()
    [ps.history_spectrum(r.t, r.a_abs, periods) for r in runs]
    c_spec = time.process_time() - c0  # CPU time: what the filter costs on a machine not shared
    t_rec = median_time(lambda: [response_spectrum(r.acceleration_mps2, r.dt_s, periods) for r in records], repeat)
    t_sub = median_time(lambda: [ps.history_spectrum(r.t, r.a_abs, periods, subdivide=4) for r in runs], repeat)
    few = runs[:2]
    os.environ["SRBDESIGN_KERNEL"] = "python"
    t_np_few = median_time(lambda: [ps.history_spectrum(r.t, r.a_abs, periods) for r in few], 1)
    del os.environ["SRBDESIGN_KERNEL"]
    t_np = t_np_few * rows / sum(r.t.size for r in few)
    per = t_spec / (rows * periods.size) * 1e9
    print(f"platform spectra, 84 runs x 100 periods      {t_spec:8.3f} s  ({per:.2f} ns a row and period)"
          f"  goal < 1 s: {'met' if t_spec < 1.0 else 'NOT met'}; CPU time {c_spec:.3f} s")
    print(f"the same with --subdivide 4 (peaks at 4x the rows) {t_sub:6.3f} s  ratio to rows only = {t_sub / t_spec:.2f}")
    print(f"kernel runs with histories (the same 84)     {t_kernel:8.3f} s  spectra / kernel = {t_spec / t_kernel:.2f}")
    print(f"records spectrum of the 42 ground motions    {t_rec:8.3f} s  spectra / records spectrum = {t_spec / t_rec:.3f}")
    print(f"numpy twin of the filter (scaled from 2 runs) {t_np:7.3f} s  numpy / C = {t_np / t_spec:.1f}")


if __name__ == "__main__":
    main("--quick" in sys.argv[1:])
