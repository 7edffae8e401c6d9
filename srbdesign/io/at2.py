"""PEER ``.AT2`` acceleration files (the NGA generation and the older Pacific Engineering one).

Layout::

    1  PEER NGA STRONG MOTION DATABASE RECORD
    2  event, date, station, component
    3  ACCELERATION TIME SERIES IN UNITS OF G
    4  NPTS=   5372, DT=   .0100 SEC,     (variants: no comma after NPTS, filter notes after SEC)
    5+ values in [g], normally five a line, the last line possibly short
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import numpy as np

from srbdesign.errors import RecordFormatError
from srbdesign.io.record import Record, read_text, show_found, split_lines

_NUM = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[EeDd][+-]?\d+)?"
_NUM_RE = re.compile(_NUM)
# a token is one number, or Fortran fields run together where a sign starts the next value
_NUM_FULL_RE = re.compile(rf"{_NUM}(?:(?=[+-]){_NUM})*")
_NONFINITE_RE = re.compile(r"[+-]?(?:nan|inf|infinity)", re.IGNORECASE)
# line 4: "NPTS=   5372, DT=   .0100 SEC," and its variants
_NPTS_DT_RE = re.compile(
    rf"^\s*NPTS\s*=\s*(?P<npts>[+-]?\d{{1,12}})\s*,?\s*DT\s*=\s*(?P<dt>{_NUM})(?:\s*SEC\b|\s*S\b|(?![\w.+\-]))",
    re.IGNORECASE,
)
# older tools' line 4: "   2000   .0100   NPTS, DT"
_LEGACY_NPTS_DT_RE = re.compile(
    rf"^\s*(?P<npts>[+-]?\d{{1,12}})\s+(?P<dt>{_NUM})\s+NPTS\s*,\s*DT\b", re.IGNORECASE
)
_NPTS_DT_EXPECTED = "expected 'NPTS= n, DT= dt SEC'"


def _parse_header_line2(line: str) -> dict[str, str]:
    """Line 2: 'event, date, station, component' (NGA) or 'EVENT date, station, comp' (old)."""
    parts = [p.strip() for p in line.split(",")]
    meta: dict[str, str] = {"header": line.strip()}
    if len(parts) >= 4:
        meta["earthquake"] = parts[0]
        meta["date"] = parts[1]
        meta["station"] = ", ".join(parts[2:-1])
        meta["component"] = parts[-1]
    elif len(parts) == 3:
        meta["earthquake"] = parts[0]
        meta["station"] = parts[1]
        meta["component"] = parts[2]
    return meta


def _check_units_line(path: Path, line: str) -> None:
    upper = line.upper()
    for kind, ext in (("VELOCITY", "VT2"), ("DISPLACEMENT", "DT2")):
        if kind in upper:
            raise RecordFormatError(
                path,
                f"this is a {kind.lower()} time series ({show_found(line)}, a PEER .{ext} file); "
                "expected 'ACCELERATION TIME SERIES IN UNITS OF G' (a .AT2 file)",
                3,
            )
    if "ACCELERATION" not in upper:
        raise RecordFormatError(
            path,
            f"expected 'ACCELERATION TIME SERIES IN UNITS OF G', found {show_found(line)}",
            3,
        )
    units = re.search(r"UNITS\s+OF\s+([A-Z0-9/*^]+)", upper)
    if units is None or units.group(1) != "G":
        found = units.group(1) if units else "no units"
        raise RecordFormatError(
            path,
            f"expected acceleration in units of G, found {found!r} in {show_found(line)}",
            3,
        )


def _to_float(token: str) -> float:
    return float(token.replace("D", "E").replace("d", "e"))


def _parse_npts_dt(path: Path, line: str) -> tuple[int, float]:
    match = _NPTS_DT_RE.match(line) or _LEGACY_NPTS_DT_RE.match(line)
    if match is None:
        raise RecordFormatError(path, f"{_NPTS_DT_EXPECTED}, found {show_found(line)}", 4)
    npts = int(match.group("npts"))
    dt = _to_float(match.group("dt"))
    if npts < 2:
        raise RecordFormatError(path, f"NPTS={npts}: expected at least 2 points (a time history)", 4)
    if not math.isfinite(dt) or dt <= 0:
        raise RecordFormatError(
            path, f"DT={match.group('dt')}: expected a positive time step in seconds", 4
        )
    return npts, dt


# characters of data lines that hold only plain numbers (no 'D' exponent, nothing float() reads
# that _NUM does not: no letters but e, no '_')
_PLAIN = str.maketrans("", "", "0123456789.+-eE \t\r\n\f\v")


def _plain_values(lines: list[str], first_line: int) -> tuple[list[float], int] | None:
    """:func:`_parse_values` of a file whose tokens are all plain finite numbers (every PEER
    file): ``float`` of each blank-separated token, in one pass. None when a token is anything
    else (fused Fortran fields, 'D' exponents, text, a non-finite value): the token-by-token
    reading then gives the values or the error. The same values either way: a token of these
    characters that ``float`` accepts is one that ``_NUM`` matches in full (Python's float
    syntax without '_'), read by the same ``float``."""
    text = "\n".join(lines)
    if text.translate(_PLAIN):  # a character left over
        return None
    try:
        values = list(map(float, text.split()))
    except ValueError:
        return None
    if not all(map(math.isfinite, values)):
        return None
    last = first_line - 1
    for offset in range(len(lines) - 1, -1, -1):
        if lines[offset].split():
            last = first_line + offset
            break
    return values, last


def _parse_values(path: Path, lines: list[str], first_line: int) -> tuple[list[float], int]:
    """Numbers from data lines; returns the values and, per value, nothing else.

    Tokens are separated by blanks; a Fortran field that runs into the next (``-.1E-02-.2E-02``)
    is split. Returns ``(values, last_line_with_values)``.
    """
    plain = _plain_values(lines, first_line)
    if plain is not None:
        return plain
    values: list[float] = []
    last = first_line - 1
    for offset, line in enumerate(lines):
        lineno = first_line + offset
        tokens = line.split()
        if not tokens:
            continue
        last = lineno
        for token in tokens:
            if _NUM_FULL_RE.fullmatch(token) is None:
                if _NONFINITE_RE.fullmatch(token):
                    raise RecordFormatError(
                        path, f"non-finite value {token!r}, expected a finite number in g", lineno
                    )
                raise RecordFormatError(
                    path, f"non-numeric value {show_found(token, 30)}, expected a number in g", lineno
                )
            pieces = _NUM_RE.findall(token)
            for piece in pieces:
                value = _to_float(piece)
                if not math.isfinite(value):
                    raise RecordFormatError(
                        path, f"non-finite value {piece!r}, expected a finite number in g", lineno
                    )
                values.append(value)
    return values, last


def read_at2(path: str | Path) -> Record:
    """Read a PEER ``.AT2`` acceleration file (NGA or the older PEER generation).

    NPTS is trusted: fewer values is an error, more is a warning (the extra are dropped).
    Returns a :class:`Record` named after the file stem, acceleration in [g], dt in [s].
    """
    path = Path(path)
    lines = split_lines(read_text(path))
    if len(lines) < 4:
        raise RecordFormatError(
            path,
            f"only {len(lines)} line(s); expected 4 header lines (PEER header, event, units, "
            "'NPTS= n, DT= dt SEC') followed by the values",
            len(lines) or None,
        )
    line1 = lines[0]
    if "PEER" not in line1.upper():
        raise RecordFormatError(
            path,
            "expected a PEER header ('PEER NGA STRONG MOTION DATABASE RECORD'), "
            f"found {show_found(line1)}",
            1,
        )
    _check_units_line(path, lines[2])
    npts, dt = _parse_npts_dt(path, lines[3])
    values, last = _parse_values(path, lines[4:], 5)
    warnings: list[str] = []
    if len(values) < npts:
        raise RecordFormatError(
            path,
            f"NPTS={npts} but {len(values)} values read (the file ends at line {len(lines)}); "
            "the file looks truncated",
        )
    if len(values) > npts:
        extra = len(values) - npts
        warnings.append(
            f"{path}: NPTS={npts} but {len(values)} values read; the {extra} extra value(s) "
            f"(up to line {last}) were dropped"
        )
        values = values[:npts]
    meta: dict[str, Any] = _parse_header_line2(lines[1])
    meta["format"] = "PEER AT2" + (" (NGA)" if "NGA" in line1.upper() else " (pre-NGA)")
    return Record(
        name=path.stem,
        dt_s=dt,
        acceleration_g=np.asarray(values, dtype=float),
        path=str(path),
        metadata=meta,
        warnings=tuple(warnings),
    )
