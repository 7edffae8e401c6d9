"""Benchmark of the core (the integrator, sizing and verification): prints times and ratios measured in one run.

    python tests/benchmarks/bench_core.py [--quick]

Cases: one eq (16) harmonic run (Table 1 ARI-SRB, A_g = 0.3 g, T_g = 1 s, 200 cycles), and
`size --pga 0.4 --target 0.1`, each on the exact and the sampled harmonic path; one
40 s record at dt = 0.005 s (synthetic, so it runs anywhere); each against the independent
scipy solve_ivp implementation (tests/verification/reference_ivp.py) at equal accuracy (both
agree to ~1e-6 on the peaks); the whole Section 4 sizing; verification of all available PEER
records (ARI and IRM); the compiled C kernel against the plain-Python fallback kernel on the
harmonic case; and the cold start of a CLI call. These machines are noisy: compare the ratios,
not the absolute times. Runs in a plain install (no pytest needed).
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "verification"))
sys.path.insert(0, str(HERE.parent))

from reference_ivp import reference_simulate  # noqa: E402

from srbdesign.core import Harmonic, SampledExcitation, _kernel, _pykernel, make_bearing, simulate  # noqa: E402
from srbdesign.units import G  # noqa: E402

#: the shared PEER records, as tests/records_fixtures.py finds them (that module needs pytest)
PEER_DIR = Path(os.environ.get("SRBDESIGN_SHARED", HERE.parents[2] / "shared")) / "records" / "peer"
TABLE1 = dict(m=1000.0, theta_u_deg=0.0, theta_l_deg=3.0, F_D=550.0, R=0.1, d=0.0105)


def best_of(fn, repeat=5):
    """Median wall time [s] of ``repeat`` calls (after one warm-up call)."""
    fn()
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def once(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def synthetic_record(duration=40.0, dt=0.005, pga=0.4, seed=5):
    rng = np.random.default_rng(seed)
    n = int(round(duration / dt)) + 1
    a = np.convolve(rng.standard_normal(n), np.ones(10) / 10, mode="same")
    t = np.arange(n) * dt
    a *= np.minimum(t / 4, 1) * np.exp(-np.maximum(t - 25, 0) / 5)
    return dt, a / np.abs(a).max() * pga * G


def harmonic_ratio(cycles=200, repeat=5):
    """(core time, reference time, relative peak difference) for the eq (16) case."""
    T_g = 1.0
    T_0, T = 25.0 * cycles / 200, float(cycles)
    b = make_bearing(**TABLE1, R_m=0.005, beta=0.24)
    h = Harmonic(0.3 * G, T_g, T_0, T)
    t_core = best_of(lambda: simulate(b, h, store_history=False), repeat)
    core = simulate(b, h, store_history=False)
    t_ref, ref = once(lambda: reference_simulate(**TABLE1, R_m=0.005, beta=0.24, rtol=1e-8, atol=1e-12,
                                                 harmonic=dict(A_g_mps2=0.3 * G, T_g=T_g, T_0=T_0, T=T)))
    diff = max(abs(core.peak_acceleration / ref["peak_acceleration_mps2"] - 1),
               abs(core.peak_displacement / ref["peak_displacement_m"] - 1))
    return t_core, t_ref, diff


def exact_against_sampled(repeat=20):
    """(exact, sampled) warm times [s], measured in this run, of the Table 1 ARI-SRB eq (16) run
    (A_g 0.3 g, T_g 1 s, 200 cycles) with peaks only and with histories at 800 points a cycle,
    and of `size --pga 0.4 --target 0.1` (the library call)."""
    from dataclasses import replace
    from functools import partial
    from unittest import mock

    from srbdesign.design import size

    b = make_bearing(**TABLE1, R_m=0.005, beta=0.24)
    h = Harmonic(0.3 * G, 1.0)
    run = [best_of(lambda e=e: simulate(b, replace(h, exact=e), store_history=False), repeat)
           for e in (True, False)]
    hist = [best_of(lambda e=e: simulate(b, replace(h, exact=e)), 5) for e in (True, False)]
    sized = [best_of(lambda: size(pga=0.4, target=0.1), 5)]
    sampled = partial(Harmonic, exact=False)  # size's runs on the sampled path, as before eq (16) was integrated in closed form
    with mock.patch("srbdesign.design.sizing.Harmonic", sampled):
        sized.append(best_of(lambda: size(pga=0.4, target=0.1), 3))
    return run, hist, sized


def early_stop_ratio(repeat=7):
    """(full, early-stop) warm times [s] of `size --pga 0.4 --target 0.1` (the library call), the
    second with the beta search's target-only runs stopped once past the target
    (``find_beta_interval(early_stop=True)``: the same beta, stopped trace rows), alternated in
    this run so that the machine's load falls on both alike."""
    from functools import partial
    from unittest import mock

    from srbdesign.core.beta_search import find_beta_interval
    from srbdesign.design import size

    fast = partial(find_beta_interval, early_stop=True)
    full, early = [], []
    for _ in range(repeat):
        full.append(best_of(lambda: size(pga=0.4, target=0.1), 1))
        with mock.patch("srbdesign.design.sizing.find_beta_interval", fast):
            early.append(best_of(lambda: size(pga=0.4, target=0.1), 1))
    return statistics.median(full), statistics.median(early)


def record_ratio(duration=40.0, repeat=5):
    dt, a = synthetic_record(duration)
    b = make_bearing(**TABLE1, R_m=0.005, beta=0.24)
    exc = SampledExcitation(dt, a)
    t_core = best_of(lambda: simulate(b, exc, store_history=False), repeat)
    core = simulate(b, exc, store_history=False)
    t_ref, ref = once(lambda: reference_simulate(**TABLE1, R_m=0.005, beta=0.24, rtol=1e-8, atol=1e-12,
                                                 record=dict(dt=dt, accel_mps2=a)))
    diff = max(abs(core.peak_acceleration / ref["peak_acceleration_mps2"] - 1),
               abs(core.peak_displacement / ref["peak_displacement_m"] - 1))
    return t_core, t_ref, diff


def sizing_time(repeat=3):
    from srbdesign.design import size

    return best_of(lambda: size(pga=0.4, target=0.1), repeat)


def verify_time(repeat=3):
    from srbdesign.design import verify_records
    from srbdesign.design.results import design_of_bearing
    from srbdesign.io import resolve_records

    if not (PEER_DIR / "MANIFEST.tsv").is_file():
        return None, 0, None
    t_read, rs = once(lambda: resolve_records(["all"], PEER_DIR))
    b = make_bearing(**TABLE1, R_m=0.005, beta=0.24)
    t = best_of(lambda: verify_records(design_of_bearing(b, target_g=0.0822), rs.records), repeat)
    return t, len(rs.records), t_read


def fallback_ratio(cycles=200):
    """(C time, Python time) of one eq (16) harmonic run (Table 1 ARI-SRB, A_g = 0.4 g), or None
    when the C kernel is not built."""
    if _kernel.c_kernel_error() is not None:
        return None
    b = make_bearing(**TABLE1, R_m=0.005, beta=0.24)
    t, ag = Harmonic(0.4 * G, 1.0, 25.0 * cycles / 200, float(cycles)).samples()
    args = (t, ag, b.M, b.c, b.F_D, b.k_arc, b.F_slope, b.d, False)
    t_c = best_of(lambda: _kernel._c_integrate(*args))
    t_py = once(lambda: _pykernel.integrate(*args))[0]
    return t_c, t_py


def cold_start():
    """Wall time of `srbdesign analyze harmonic ... --json` in a fresh interpreter, and of a bare
    `python -c pass`, so the ratio shows what srbdesign adds (imports)."""
    cmd = [sys.executable, "-m", "srbdesign", "analyze", "harmonic", "--amplitude", "0.3", "--period", "1", "--json"]
    subprocess.run(cmd, capture_output=True, check=True)  # warm the file-system cache
    t_cli = min(once(lambda: subprocess.run(cmd, capture_output=True, check=True))[0] for _ in range(3))
    t_py = min(once(lambda: subprocess.run([sys.executable, "-c", "pass"], check=True))[0] for _ in range(3))
    return t_cli, t_py


def main(quick: bool = False) -> None:
    print("srbdesign core benchmark (median of warm runs; one process, one machine)")
    tc, tr, diff = harmonic_ratio(cycles=40 if quick else 200)
    print(f"harmonic eq (16), {40 if quick else 200} cycles: core {tc * 1e3:.2f} ms, solve_ivp {tr * 1e3:.0f} ms, "
          f"ratio {tr / tc:.0f}x (target >= 20x; warm target < 10 ms), peaks agree to {diff:.1e}")
    (run_e, run_s), (hist_e, hist_s), (size_e, size_s) = exact_against_sampled()
    print(f"harmonic eq (16) Table 1 ARI-SRB, 200 cycles: exact {run_e * 1e3:.2f} ms, sampled (800 a cycle) "
          f"{run_s * 1e3:.2f} ms, ratio {run_s / run_e:.1f}x (target: exact < 1 ms)")
    print(f"  the same keeping histories at 800 a cycle: exact {hist_e * 1e3:.1f} ms (rows evaluated inside the "
          f"coarse sub-steps), sampled {hist_s * 1e3:.1f} ms, ratio {hist_s / hist_e:.2f}x (target: >= 1x)")
    print(f"size --pga 0.4 --target 0.1 (library call): exact {size_e * 1e3:.1f} ms, sampled {size_s * 1e3:.1f} ms, "
          f"ratio {size_s / size_e:.1f}x (target: exact < 25 ms)")
    t_full, t_early = early_stop_ratio()
    print(f"  the same with the beta search's infeasible runs stopped past the target: {t_early * 1e3:.1f} ms, "
          f"full runs {t_full * 1e3:.1f} ms, ratio {t_full / t_early:.2f}x")
    tc, tr, diff = record_ratio(duration=10.0 if quick else 40.0)
    print(f"record {10 if quick else 40} s at dt = 0.005 s: core {tc * 1e3:.2f} ms, solve_ivp {tr * 1e3:.0f} ms, "
          f"ratio {tr / tc:.0f}x (target >= 20x), peaks agree to {diff:.1e}")
    ts = sizing_time()
    print(f"sizing (srbdesign size --pga 0.4 --target 0.1, all harmonic runs): {ts * 1e3:.0f} ms (target < 300 ms)")
    tv, n, tread = verify_time()
    if tv is None:
        print("verify: skipped (../shared/records/peer not found)")
    else:
        print(f"verify {n} records, ARI and IRM: {tv * 1e3:.0f} ms warm (target < 2 s); reading them: {tread * 1e3:.0f} ms")
    fb = fallback_ratio(cycles=40 if quick else 200)
    if fb is None:
        print("C against Python kernel: skipped (the C kernel is not built)")
    else:
        print(f"C against Python kernel, harmonic {40 if quick else 200} cycles: C {fb[0] * 1e3:.2f} ms, "
              f"Python {fb[1] * 1e3:.0f} ms, ratio {fb[1] / fb[0]:.0f}x")
    t_cli, t_py = cold_start()
    print(f"cold start: CLI analyze call {t_cli * 1e3:.0f} ms against bare python {t_py * 1e3:.0f} ms "
          f"(srbdesign adds {(t_cli - t_py) * 1e3:.0f} ms; target < 1 s)")


if __name__ == "__main__":
    main(quick="--quick" in sys.argv)
