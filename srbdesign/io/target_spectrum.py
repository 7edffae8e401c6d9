"""Target spectra as points, from CSV or YAML: period [s], pseudo-acceleration Sa [g], damping.

CSV (comma, tab or whitespace separated; ``#`` lines are comments)::

    # damping: 0.05            optional, default 0.05 (5 % of critical)
    period_s, sa_g             optional header: any names, the first column is T, the second Sa;
                               a first name with "freq" or "hz" (frequency_hz, f [Hz]) makes the
                               first column a frequency [Hz] (increasing), read as T = 1 / f
    0.1, 0.85
    ...

YAML::

    name: site target          # optional
    damping: 0.05              # optional, default 0.05
    periods_s: [0.1, 0.2, ...] # increasing, > 0
    sa_g: [0.85, 1.0, ...]     # > 0, one per period

Returns a :class:`TargetPoints`. Errors are :class:`~srbdesign.errors.RecordFormatError` naming
the file, the line, the value and what was expected.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from srbdesign.errors import RecordFormatError
from srbdesign.io.record import read_text, split_lines
from srbdesign.io.yamlio import parse_yaml

#: damping ratio [-] of a target that does not state one
DEFAULT_DAMPING = 0.05
YAML_KEYS = ("name", "damping", "periods_s", "sa_g")
_DAMPING_COMMENT = re.compile(r"^\s*#\s*damping\s*[:=]\s*(\S+)\s*$", re.IGNORECASE)


@dataclass(frozen=True)
class TargetPoints:
    """A target spectrum given as points: periods [s] (increasing), Sa [g], damping [-]."""

    name: str
    periods_s: tuple[float, ...]
    sa_g: tuple[float, ...]
    damping: float
    source: str


def _damping(path: Path, value: Any, line: int | None) -> float:
    if isinstance(value, str):
        try:
            value = float(value)
        except ValueError:
            pass
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= value < 1.0:
        raise RecordFormatError(path, f"damping: {value!r}, expected a damping ratio in [0, 1) (0.05 = 5 %)", line)
    return float(value)


def _check_points(path: Path, points: list[tuple[int | None, float, float]]) -> None:
    if len(points) < 2:
        raise RecordFormatError(path, f"{len(points)} point(s): expected at least 2 (period [s], Sa [g])")
    for (_, t0, _), (line, t1, _) in zip(points, points[1:]):
        if not t1 > t0:
            raise RecordFormatError(path, f"period {t1:g} s after {t0:g} s: expected increasing periods", line)
    for line, t, s in points:
        if not (t > 0 and math.isfinite(t)):
            raise RecordFormatError(path, f"period {t!r}: expected a positive period [s]", line)
        if not (s > 0 and math.isfinite(s)):
            raise RecordFormatError(path, f"Sa {s!r} at T = {t:g} s: expected a positive acceleration [g]", line)


def _read_csv(path: Path, text: str) -> TargetPoints:
    damping = DEFAULT_DAMPING
    points: list[tuple[int | None, float, float]] = []
    header_seen = frequency = False
    for n, line in enumerate(split_lines(text), start=1):
        m = _DAMPING_COMMENT.match(line)
        if m:
            damping = _damping(path, m.group(1), n)
            continue
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        fields = [f.strip() for f in re.split(r"[,\t]|\s+", line.strip()) if f.strip()]
        try:
            values = [float(f) for f in fields]
        except ValueError:
            if not points and not header_seen:
                header_seen = True
                frequency = bool(fields) and re.search(r"freq|hz", fields[0], re.IGNORECASE) is not None
                continue
            raise RecordFormatError(path, f"{line.strip()!r}: expected two numbers, period [s] and Sa [g]", n) from None
        if len(values) != 2:
            raise RecordFormatError(path, f"{len(values)} fields, expected two: period [s] and Sa [g]", n)
        points.append((n, values[0], values[1]))
    if frequency:
        for (_, f0, _), (n1, f1, _) in zip(points, points[1:]):
            if not f1 > f0:
                raise RecordFormatError(path, f"frequency {f1:g} Hz after {f0:g} Hz: expected increasing frequencies", n1)
        bad = [(n1, f) for n1, f, _ in points if not (f > 0 and math.isfinite(f))]
        if bad:
            raise RecordFormatError(path, f"frequency {bad[0][1]!r}: expected a positive frequency [Hz]", bad[0][0])
        points = [(n1, 1.0 / f, sa) for n1, f, sa in reversed(points)]
    _check_points(path, points)
    return TargetPoints(name=path.stem, periods_s=tuple(p[1] for p in points),
                        sa_g=tuple(p[2] for p in points), damping=damping, source=str(path))


def _numbers(path: Path, data: dict, key: str, line: int | None) -> list[float]:
    values = data.get(key)
    if not isinstance(values, list):
        raise RecordFormatError(path, f"{key}: expected a list of numbers, found {values!r:.40}", line)
    for i, v in enumerate(values):
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            hint = " (PyYAML reads 1e-2 as text: write 1.0e-2)" if isinstance(v, str) else ""
            raise RecordFormatError(path, f"{key}[{i}]: {v!r} is not a number{hint}", line)
    return [float(v) for v in values]


def _read_yaml(path: Path, text: str) -> TargetPoints:
    data, node = parse_yaml(text, lambda message, line: RecordFormatError(path, message, line))
    if not isinstance(data, dict):
        raise RecordFormatError(path, f"expected a mapping with keys {', '.join(YAML_KEYS)}", 1)
    lines = {k.value: v.start_mark.line + 1 for k, v in node.value if isinstance(k, yaml.ScalarNode)}
    for key in data:
        if key not in YAML_KEYS:
            raise RecordFormatError(path, f"unknown key {key!r}: expected one of {', '.join(YAML_KEYS)}",
                                    lines.get(str(key)))
    periods = _numbers(path, data, "periods_s", lines.get("periods_s"))
    sa = _numbers(path, data, "sa_g", lines.get("sa_g"))
    if len(periods) != len(sa):
        raise RecordFormatError(path, f"{len(periods)} periods_s but {len(sa)} sa_g: expected one Sa per period",
                                lines.get("sa_g"))
    _check_points(path, [(lines.get("periods_s"), t, s) for t, s in zip(periods, sa)])
    damping = _damping(path, data["damping"], lines.get("damping")) if "damping" in data else DEFAULT_DAMPING
    return TargetPoints(name=str(data.get("name", path.stem)), periods_s=tuple(periods), sa_g=tuple(sa),
                        damping=damping, source=str(path))


def read_target_spectrum(path: str | Path) -> TargetPoints:
    """A target spectrum from a CSV (``.csv``, ``.tsv``, ``.txt``, ``.dat``) or YAML file."""
    path = Path(path)
    text = read_text(path)
    if path.suffix.lower() in (".yaml", ".yml"):
        return _read_yaml(path, text)
    return _read_csv(path, text)
