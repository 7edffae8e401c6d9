"""Real three-component motions for the vertical tests: the shared PEER verticals
(``../shared/records/vertical``, VERTICALS.tsv) beside their paper horizontal (``../peer``).

Third-party data, read in place (never copied). A ``DWN`` component (positive down, as PEER
distributes FF-2 and NF-1) is turned up-positive; components of different length are cut to the
shorter (the README's "trim to the shortest").
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from records_fixtures import PEER_DIR, SHARED
from srbdesign.units import G

VERTICAL_DIR = SHARED / "records" / "vertical"


def vertical_rows() -> list[dict]:
    """VERTICALS.tsv rows (empty where the folder is absent)."""
    path = VERTICAL_DIR / "VERTICALS.tsv"
    if not path.is_file():
        return []
    return list(csv.DictReader(path.open(encoding="utf-8"), delimiter="\t"))


def three_component(row: dict) -> tuple[float, np.ndarray, np.ndarray]:
    """``(dt [s], x_g'' [m/s^2], z_g'' [m/s^2] up positive)`` of one VERTICALS.tsv row (the paper
    horizontal of its first ID)."""
    from srbdesign.io import read_at2

    first = row["id"].split("+")[0]
    manifest = {r["id"]: r["file"] for r in csv.DictReader((PEER_DIR / "MANIFEST.tsv").open(encoding="utf-8"),
                                                           delimiter="\t")}
    h = read_at2(PEER_DIR / manifest[first])
    v = read_at2(Path(VERTICAL_DIR) / row["file_up"])
    assert h.dt_s == v.dt_s
    n = min(len(h.acceleration_g), len(v.acceleration_g))
    sign = -1.0 if "DWN" in row["file_up"] else 1.0
    return (h.dt_s, np.asarray(h.acceleration_g[:n], float) * G,
            sign * np.asarray(v.acceleration_g[:n], float) * G)
