"""Helpers for the record tests: data folders, the shared PEER files and their MANIFEST.

The 42 PEER files are third-party data and are never copied into this repository; they are read
from ``../shared/records/peer`` beside the clone (``SRBDESIGN_SHARED`` overrides ``../shared``).
"""

from __future__ import annotations

import atexit
import csv
import os
import re
import shutil
import tempfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
DATA = REPO / "tests" / "data"


def _materialise(src: Path) -> Path:
    """The synthetic test files under their real names, in a temporary folder.

    They are stored as ``*.AT2.txt`` / ``*.VT2.txt`` so that no file in the repository looks
    like a (third-party) PEER record; every one of them is hand-made for these tests.
    """
    root = Path(tempfile.mkdtemp(prefix="srbdesign-testdata-"))
    atexit.register(shutil.rmtree, root, ignore_errors=True)
    for sub in ("good", "bad"):
        (root / sub).mkdir()
        for f in (src / sub).iterdir():
            name = f.name
            if name.lower().endswith((".at2.txt", ".vt2.txt", ".dt2.txt")):
                name = name[: -len(".txt")]
            shutil.copyfile(f, root / sub / name)
    return root


_TESTDATA = _materialise(DATA)
GOOD = _TESTDATA / "good"
BAD = _TESTDATA / "bad"
EXAMPLES = REPO / "records" / "examples"
SHARED = Path(os.environ.get("SRBDESIGN_SHARED", REPO.parent / "shared")).resolve()
PEER_DIR = SHARED / "records" / "peer"
PAPER_TABLES = SHARED / "records" / "paper-tables.tsv"

#: the 12 values [g] every synthetic "good" AT2 file holds
V12 = [0.01, -0.02, 0.03, -0.04, 0.05, -0.06, 0.07, -0.08, 0.09, -0.1, 0.11, -0.12]


def manifest_rows() -> list[dict]:
    """MANIFEST.tsv rows (empty where the shared folder is absent), with the note's PGV [m/s]."""
    path = PEER_DIR / "MANIFEST.tsv"
    if not path.is_file():
        return []
    rows = list(csv.DictReader(path.open(encoding="utf-8"), delimiter="\t"))
    for row in rows:
        m = re.search(r"PGV \(raw trapezoid integration\) ([0-9.]+) m/s", row["note"])
        row["pgv_mps_note"] = float(m.group(1)) if m else None
    return rows


def manifest_params() -> list:
    """pytest params, one per MANIFEST row (id = record ID); one skipping param if absent."""
    rows = manifest_rows()
    if not rows:
        return [pytest.param(None, id="no-shared", marks=pytest.mark.skip(
            reason=f"PEER records not found at {PEER_DIR}"))]
    return [pytest.param(row, id=row["id"]) for row in rows]


def require_peer_dir() -> Path:
    """The shared PEER folder, or skip naming the path."""
    if not (PEER_DIR / "MANIFEST.tsv").is_file():
        pytest.skip(f"PEER records not found at {PEER_DIR} (expected ../shared beside the clone)")
    return PEER_DIR


def at2_text(values, npts=None, dt=".0100", header2="Synthetic Quake, 1/2/2000, Test Station, 90"):
    """A small synthetic NGA-style AT2 text, five values a line."""
    npts = len(values) if npts is None else npts
    lines = [
        "PEER NGA STRONG MOTION DATABASE RECORD",
        header2,
        "ACCELERATION TIME SERIES IN UNITS OF G",
        f"NPTS= {npts:6d}, DT=   {dt} SEC,",
    ]
    for i in range(0, len(values), 5):
        lines.append("".join(f"{v:15.7E}" for v in values[i:i + 5]))
    return "\n".join(lines) + "\n"


def synthetic_motion(seed: int, n: int) -> list[float]:
    """A synthetic ground motion [g] of ``n`` samples at 0.01 s: a sine of random frequency
    (0.3-1.5 Hz, by ``seed``) under a Gaussian envelope, PGA 0.4 g (pair and batch tests)."""
    import numpy as np

    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.01
    a = np.sin(2 * np.pi * rng.uniform(0.3, 1.5) * t) * np.exp(-((t - 4) / 2) ** 2)
    return list(0.4 * a / np.abs(a).max())
