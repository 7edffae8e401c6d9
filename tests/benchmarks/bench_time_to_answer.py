"""Benchmark: the time a user waits for the command line and the batch report (docs/performance.md).

Run from the repository root (not collected by pytest; no assertions: these machines are noisy,
so what it prints are ratios measured in one run)::

    python tests/benchmarks/bench_time_to_answer.py [--repeats 5] [--records-dir DIR] [--paper | --cli]

Every command runs in a fresh interpreter; each line gives the median wall time and CPU time
(the process and its workers) over the repeats, and the ratio to a bare ``python -c pass``.
Then, in this process, the figure choices: one layout pass against ``bbox_inches="tight"``, and
the PNG encoder at zlib level 1 against the default 6, on a 38-curve hysteresis-loop figure.
With ``--paper`` also the eight paper configs, without ``--jobs`` and with ``--jobs 1``; with
``--cli`` only the command-line cases (the commands that answer at once: seconds).
"""

from __future__ import annotations

import argparse
import io
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _once(args: list[str] | None, records: str) -> tuple[float, float]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # as an installed wheel: bytecode cached
    tmp = tempfile.mkdtemp()
    try:
        if args is None:
            cmd = [sys.executable, "-c", "pass"]
        else:
            cmd = [sys.executable, "-m", "srbdesign",
                   *[a.replace("{out}", f"{tmp}/out").replace("{records}", records) for a in args]]
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        res = subprocess.run(cmd, cwd=REPO, env=env, capture_output=True, text=True)
        wall = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if res.returncode != 0:
            print(f"  {' '.join(args or [])}: exit {res.returncode}: {res.stderr[-300:]}")
        return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _median(args, records, repeats) -> tuple[float, float]:
    _once(args, records)  # warm-up: bytecode, file cache
    runs = [_once(args, records) for _ in range(repeats)]
    return statistics.median(r[0] for r in runs), statistics.median(r[1] for r in runs)


def _figure_choices(repeats: int) -> None:
    """One layout pass vs matplotlib's tight (two draws), PNG level 1 vs 6, in this process."""
    import numpy as np

    from srbdesign.report.figures import DPI, PAD_INCHES, _layout_renderer, subplots

    s = np.linspace(0, 6 * np.pi, 2437)

    def draw():
        fig, (a1, a2) = subplots(1, 2, figsize=(12, 4.4))
        for k in range(38):
            a1.plot(np.sin(s) * (1 + k / 40), np.cos(s + k / 10), lw=0.8, label=f"alpha = {k / 40:.3g}")
            a2.plot(np.cos(s) * (1 + k / 40), np.cos(s + k / 10), lw=0.8, label=f"alpha = {k / 40:.3g}")
        a2.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.02, 0.5), ncol=2)
        a1.set_xlabel("relative displacement x_u [m]")
        fig.suptitle("38 loops")
        return fig

    def timed(how: str, level: int) -> float:
        cpu = []
        for _ in range(repeats):
            fig = draw()
            t0 = time.process_time()
            bbox = "tight" if how == "tight" else fig.get_tightbbox(_layout_renderer(fig)).padded(PAD_INCHES)
            fig.savefig(io.BytesIO(), format="png", dpi=DPI, bbox_inches=bbox, pil_kwargs={"compress_level": level})
            cpu.append(time.process_time() - t0)
            fig.clear()
        return statistics.median(cpu)

    timed("one pass", 1)  # warm-up: fonts, imports
    tight6, one6, one1 = timed("tight", 6), timed("one pass", 6), timed("one pass", 1)
    print(f"a 38-curve loop figure, saving: bbox_inches='tight' {1e3 * tight6:.0f} ms CPU, one layout "
          f"pass {1e3 * one6:.0f} ms ({tight6 / one6:.2f}x), and PNG level 1 {1e3 * one1:.0f} ms "
          f"({one6 / one1:.2f}x over level 6)")
    _text_cache(draw, repeats)


def _text_cache(draw, repeats: int) -> None:
    """The same figure drawn whole (``canvas.draw()``) by matplotlib's FigureCanvasAgg and by
    srbdesign's canvas with the text caches (srbdesign.report.agg_text), warm as in a batch."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from srbdesign.report import agg_text

    def timed(canvas_class) -> float:
        cpu = []
        for _ in range(repeats):
            fig = draw()
            canvas = canvas_class(fig)
            t0 = time.process_time()
            canvas.draw()
            cpu.append(time.process_time() - t0)
            fig.clear()
        return statistics.median(cpu)

    timed(agg_text.Canvas)  # warm the caches, as the figures before it in a batch do
    plain, cached = timed(FigureCanvasAgg), timed(agg_text.Canvas)
    print(f"the same figure drawn: matplotlib's Agg canvas {1e3 * plain:.0f} ms CPU, with the text caches "
          f"{1e3 * cached:.0f} ms ({plain / cached:.2f}x)")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--records-dir", default=str(REPO.parent / "shared" / "records" / "peer"))
    ap.add_argument("--paper", action="store_true", help="also the eight paper configs (minutes)")
    ap.add_argument("--cli", action="store_true", help="only the command-line cases (no batch, no figures)")
    args = ap.parse_args()
    example = ["run", "configs/paper-design-example.yaml", "--records-dir", "{records}", "--out", "{out}"]
    cases = [
        ("python -c pass", None),
        ("srbdesign --version", ["--version"]),
        ("srbdesign -h", ["-h"]),
        ("analyze harmonic --amplitude 0.3 --period 1", ["analyze", "harmonic", "--amplitude", "0.3", "--period", "1"]),
        ("analyze harmonic ... --json", ["analyze", "harmonic", "--amplitude", "0.3", "--period", "1", "--json"]),
        ("size --pga 0.4 --target 0.1 --no-out", ["size", "--pga", "0.4", "--target", "0.1", "--no-out"]),
        ("size ... --no-out --json", ["size", "--pga", "0.4", "--target", "0.1", "--no-out", "--json"]),
        ("size ... (writes its design file)", ["size", "--pga", "0.4", "--target", "0.1", "--out", "{out}/design.yaml"]),
        ("run paper-design-example (no --jobs)", example),
        ("run paper-design-example --jobs 1", [*example, "--jobs", "1"]),
        ("run paper-design-example --jobs 2 (a pool)", [*example, "--jobs", "2"]),
    ]
    if args.cli:
        cases = [case for case in cases if case[1] is None or case[1][0] != "run"]
    if args.paper and not args.cli:
        configs = sorted(str(p.relative_to(REPO)) for p in (REPO / "configs").glob("paper-*.yaml"))
        paper = ["run", *configs, "--records-dir", "{records}", "--out", "{out}"]
        cases += [("run the 8 paper configs (no --jobs)", paper),
                  ("run the 8 paper configs --jobs 1", [*paper, "--jobs", "1"])]
    print(f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; medians of {args.repeats}")
    base = None
    for label, cmd in cases:
        wall, cpu = _median(cmd, args.records_dir, args.repeats if "paper configs" not in label else 1)
        base = base or wall
        print(f"{label:46s} wall {wall:6.3f} s  cpu {cpu:6.3f} s  {wall / base:6.1f}x python start-up")
    if not args.cli:
        _figure_choices(args.repeats)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
