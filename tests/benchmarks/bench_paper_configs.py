"""Benchmark: all paper configs together (the target: under 2 minutes on the reference machine).

Run from the repository root (not collected by pytest)::

    python tests/benchmarks/bench_paper_configs.py [--jobs N ...] [--records-dir DIR]

Prints the wall time of ``srbdesign run configs/paper-*.yaml`` for each worker count (default:
1 and all cores) and checks that the JSON results are identical across worker counts.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
LIMIT_S = 120.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--jobs", type=int, nargs="*", default=[1, os.cpu_count() or 1])
    ap.add_argument("--records-dir", default=None)
    args = ap.parse_args()
    configs = sorted(str(p) for p in (REPO / "configs").glob("paper-*.yaml"))
    outputs, ok = {}, True
    with tempfile.TemporaryDirectory() as tmp:
        for n in dict.fromkeys(args.jobs):
            out = Path(tmp) / f"jobs{n}"
            cmd = [sys.executable, "-m", "srbdesign", "run", *configs, "--out", str(out), "--jobs", str(n), "--json"]
            if args.records_dir:
                cmd += ["--records-dir", args.records_dir]
            t0 = time.perf_counter()
            res = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True)
            dt = time.perf_counter() - t0
            print(f"--jobs {n}: {len(configs)} paper configs in {dt:.1f} s (exit {res.returncode})"
                  + ("" if dt < LIMIT_S else f"  SLOWER than {LIMIT_S:g} s"))
            ok &= res.returncode == 0 and dt < LIMIT_S
            if res.returncode != 0:
                print(res.stderr[-2000:])
            outputs[n] = {str(p.relative_to(out)): p.read_bytes() for p in sorted(out.rglob("*.json"))}
        first = next(iter(outputs.values()))
        same = all(o == first for o in outputs.values())
        print(f"JSON identical across worker counts: {same} ({len(first)} files)")
        ok &= same
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
