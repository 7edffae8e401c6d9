"""Design files (``design.yaml``): written by ``srbdesign size``, read by ``verify`` and batch configs.

The first line marks the file as srbdesign's own (:data:`srbdesign.io.files.MARKER`), so a later
``size`` may replace it; any other file is never overwritten without ``--force``.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import yaml

from srbdesign import __version__
from srbdesign.errors import ConfigError
from srbdesign.io.files import MARKER, guard_output
from srbdesign.io.yamlio import line_of, load_yaml_with_lines
from srbdesign.units import G

FORMAT_KEY = "srbdesign_design"
FORMAT_VERSION = 1

#: keys of the ``bearing`` block and what each must be
BEARING_KEYS: dict[str, str] = {
    "mass_kg": "a positive mass [kg]",
    "srbs": "a whole number of friction bearings >= 1",
    "theta_u_deg": "an angle in [0, 15] deg",
    "theta_l_deg": "an angle in [0, 15] deg",
    "F_D_N": "a friction force per bearing >= 0 [N]",
    "F_D_total_N": "a total friction force >= 0 [N]",
    "mu_star": "a friction ratio >= 0",
    "arc_radius_m": "a positive radius [m]",
    "arc_range_m": "a positive arc range [m]",
    "roller_mass_ratio": "a roller mass ratio >= 0",
    "beta": "an inertance ratio >= 0",
}


def write_design(doc: dict, path: str | Path, force: bool = False, command: str = "srbdesign size") -> str | None:
    """Write ``doc`` as YAML; return the note of :func:`guard_output` (replaced file) or None."""
    p = Path(path)
    note = guard_output(p, force=force)
    body = {FORMAT_KEY: FORMAT_VERSION, "srbdesign_version": __version__, **doc}
    text = (f"# {MARKER} ({command}); `srbdesign verify --design {p.name}` reads it back.\n"
            "# Units: g, deg, N, kg, m, s. Edit with care: `verify` re-checks every value.\n")
    text += yaml.safe_dump(_plain(body), sort_keys=False, default_flow_style=False, width=100)
    p.parent.mkdir(parents=True, exist_ok=True)
    p.write_text(text, encoding="utf-8")
    return note


def _plain(obj: Any) -> Any:
    """numpy scalars and tuples -> plain Python for safe_dump."""
    if isinstance(obj, dict):
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):
        return obj.item()
    return obj


def read_design(path: str | Path) -> dict:
    """Read and check a design file; every problem is listed (key path, value, expectation)."""
    p = Path(path)
    doc, lines = load_yaml_with_lines(p)
    if not isinstance(doc, dict):
        raise ConfigError("expected a mapping with a 'bearing' block (a file written by "
                          "`srbdesign size`)", p)
    problems: list[str] = []
    b = doc.get("bearing")
    if not isinstance(b, dict):
        problems.append("bearing: missing (expected the block `srbdesign size` writes)")
    else:
        for key, expected in BEARING_KEYS.items():
            if key not in b:
                if key in ("F_D_N", "F_D_total_N", "mu_star", "srbs"):
                    continue  # derived below
                problems.append(f"bearing.{key}: missing (expected {expected})")
                continue
            val = b[key]
            if isinstance(val, bool) or not isinstance(val, (int, float)) or not math.isfinite(val):
                problems.append(f"bearing.{key}: {val!r} is not a number (expected {expected})")
                continue
            if key in ("mass_kg", "arc_radius_m", "arc_range_m") and val <= 0:
                problems.append(f"bearing.{key}: {val!r} (expected {expected})")
            elif key == "srbs" and (not isinstance(val, int) or val < 1):
                problems.append(f"bearing.{key}: {val!r} (expected {expected})")
            elif key.startswith("theta") and not 0 <= val <= 15:
                problems.append(f"bearing.{key}: {val!r} (expected {expected})")
            elif val < 0:
                problems.append(f"bearing.{key}: {val!r} is negative (expected {expected})")
        if not problems:
            srbs = int(b.get("srbs", 1))
            b["srbs"] = srbs
            if "F_D_total_N" not in b:
                if "F_D_N" in b:
                    b["F_D_total_N"] = b["F_D_N"] * srbs
                elif "mu_star" in b:
                    b["F_D_total_N"] = b["mu_star"] * b["mass_kg"] * G
                else:
                    problems.append("bearing: no friction (expected F_D_total_N, F_D_N or mu_star)")
    for key in ("pga_g", "target_g"):
        if key not in doc:
            problems.append(f"{key}: missing (expected the design's {'PGA demand' if key == 'pga_g' else 'acceleration target'} [g])")
        elif isinstance(doc[key], bool) or not isinstance(doc[key], (int, float)) or \
                not (math.isfinite(doc[key]) and doc[key] > 0):
            problems.append(f"{key}: {doc[key]!r} (expected a positive acceleration [g])")
    if problems:
        located = []
        for msg in problems:
            line = line_of(lines, msg.split(":", 1)[0].strip())
            located.append(f"line {line}: {msg}" if line else msg)
        raise ConfigError(located, p)
    return doc
