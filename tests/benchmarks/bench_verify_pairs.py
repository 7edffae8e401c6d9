"""Benchmark of one verification on record pairs through ``srbdesign.verify``: prints times and
ratios measured in one run (not a timed test).

    SRBDESIGN_SHARED=/path/to/shared python tests/benchmarks/bench_verify_pairs.py

The case of docs/verification.md: a design sized with friction bounds 0.85,1.2 and inertance
bounds 0.9,1.1 (5 property cases) and a capacity, verified on 7 real horizontal pairs (FF-2, FF-3,
FF-4, FF-5, FF-10, FF-12, FF-15 with their ``-pair`` components) scaled to the ASCE 7-16 design
spectrum (SDS 1.0, SD1 0.6) over 0.5-3 s on RotD100, at the 12 orientations 0:180:15 deg, in one
``verify`` call. Reported: the whole call (wall, CPU) and its parts, each measured on its own in
this run (CPU time: the machine is shared): reading the pairs; the layer runs (ARI in every case and orientation, and
the IRM); the residuals, by the previous algorithm (each record rerun from rest with its zero
tail, doubled until rest) and as verify does (from each run's end: the zero tail alone,
continued from the run's end state; the records run again then counted, zero); the resultant peaks. These machines are shared and noisy: compare
the shares, not the absolute times. Goal (a verification an engineer reruns while designing):
under 3 s wall on a 2-core machine.
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from unittest import mock

import srbdesign
from srbdesign.core import _kernel, integrator
from srbdesign.core.bidirectional import rotate
from srbdesign.core.checks import residual_displacement
from srbdesign.core.integrator import simulate
from srbdesign.core.resultant import resultant_peaks
from srbdesign.design.check_table import cases_of
from srbdesign.design.motion_runs import pair_excitation
from srbdesign.design.verification import resolve_motions

REPO = Path(__file__).resolve().parents[2]
PAIRS = Path(os.environ.get("SRBDESIGN_SHARED", REPO.parent / "shared")) / "records" / "pairs"
SPECS = [f"FF-{i}+FF-{i}-pair" for i in (2, 3, 4, 5, 10, 12, 15)]
ANGLES = "0:180:15"

sys.path.insert(0, str(REPO / "tests" / "verification"))
from test_residual_continuation import rerun_from_rest  # noqa: E402  (the previous algorithm)


def timed(fn, *args, **kw):
    w, c = time.perf_counter(), time.process_time()
    out = fn(*args, **kw)
    return time.perf_counter() - w, time.process_time() - c, out


def counting(fn, count):
    """``fn``, counting its calls in ``count[0]``."""
    def wrapped(*args, **kw):
        count[0] += 1
        return fn(*args, **kw)
    return wrapped


def parts(design, check) -> dict[str, float]:
    """The layer runs, residual runs and resultant peaks of ``check``'s work, each timed alone."""
    angles = [math.radians(a) for a in check.angles_deg]
    bx = design.model()
    cases = cases_of(design.friction_bounds, design.inertance_bounds)
    grounds = [rotate(pair_excitation(p), a) for p in check.motions for a in angles]
    out = {}
    t = time.process_time()
    runs = [(simulate(c.apply(bx), ex), simulate(c.apply(bx), ey), ex, ey) for c in cases for ex, ey in grounds]
    runs += [(simulate(bx.with_beta(0.0), ex), simulate(bx.with_beta(0.0), ey), ex, ey) for ex, ey in grounds]
    out["layer runs (histories kept)"] = time.process_time() - t
    ari = [(c.apply(bx), ex, ey, rx, ry) for c, (rx, ry, ex, ey) in
           zip([c for c in cases for _ in grounds], runs)]
    t = time.process_time()
    record_runs = 0
    for b, ex, ey, _, _ in ari:
        record_runs += rerun_from_rest(b, ex)[1] + rerun_from_rest(b, ey)[1]
    out[f"residuals, each record rerun from rest with its zero tail ({record_runs} runs of "
        f"{2 * len(ari)} records)"] = time.process_time() - t
    calls, tails = [0], [0]
    with mock.patch.object(integrator, "simulate", counting(integrator.simulate, calls)), \
            mock.patch.object(_kernel, "integrate", counting(_kernel.integrate, tails)):
        t = time.process_time()
        for b, ex, ey, rx, ry in ari:
            residual_displacement(b, ex, response=rx)
            residual_displacement(b, ey, response=ry)
        out[f"residuals from each run's end (as verify does: {calls[0]} records run again, "
            f"{tails[0]} zero tails continued)"] = time.process_time() - t
    t = time.process_time()
    for rx, ry, ex, ey in runs:
        resultant_peaks(rx, ex.samples(), ry, ey.samples())
    out["resultant peaks"] = time.process_time() - t
    return out


def main() -> None:
    if not (PAIRS / "PAIRS.tsv").is_file():
        sys.exit(f"horizontal pairs not found at {PAIRS} (set SRBDESIGN_SHARED)")
    design = srbdesign.size(pga=0.4, target=0.15, mass=2000, srbs=4, friction_bounds=(0.85, 1.2),
                            inertance_bounds=(0.9, 1.1), capacity=0.15)
    kw = dict(records_dir=PAIRS, angles=ANGLES, design_spectrum=(1.0, 0.6), scale_band=(0.5, 3.0))
    srbdesign.verify(design, SPECS[:1], **kw)  # warm-up: imports, catalog
    wall, cpu, check = timed(srbdesign.verify, design, SPECS, **kw)
    n_cases, n_angles = len(check.cases), len(check.angles_deg)
    print(f"verify: {len(SPECS)} pairs x {n_cases} cases x {n_angles} angles "
          f"(+ the IRM at every angle), design-spectrum scaling: {wall:.2f} s wall, {cpu:.2f} s CPU; "
          f"goal < 3 s")
    print(f"  suite {check.criterion} {check.suite_value_g:.4f} g (case {check.governing_case}), "
          f"passed {check.passed}")
    t_read, _, _ = timed(resolve_motions, SPECS, PAIRS)
    print(f"  reading the {2 * len(SPECS)} components: {t_read:.2f} s = {t_read / wall:.2f} of the call")
    for what, t in parts(design, check).items():
        print(f"  {what}: {t:.2f} s CPU = {t / cpu:.2f} of the call's CPU time")


if __name__ == "__main__":
    main()
