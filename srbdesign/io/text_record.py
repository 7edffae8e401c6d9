"""Column text records (CSV, TSV, whitespace): one acceleration column, a time step or a time column.

Returns pvlib-style ``(acceleration_g, dt_s, metadata)``. Errors are
:class:`~srbdesign.errors.RecordFormatError` naming file, line, column, value and what was expected.

The time step of a time column is its first step rounded to the decimals the times are written
to (``10.00, 10.02, ...`` -> 0.02 s exactly, as the AT2 of the same record says, not the
binary difference 0.019999999999999574). Uneven time steps are an error at the first row whose
step differs from that step by more than 1e-6 of it: times written as decimals (multiples of dt printed in full) parse to within
~1e-16 t of the exact value, many orders below 1e-6 dt, while a dropped, repeated or jittered
sample moves the piecewise-linear record by a visible fraction of a step. (Times must therefore
carry at least 7 significant digits of dt.)
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from pathlib import Path
from typing import Any

import numpy as np

from srbdesign.errors import ParameterError, RecordFormatError
from srbdesign.io.record import Record
from srbdesign.options import TEXT_DT_EXPECTED, TEXT_DT_RANGE_S, check_option
from srbdesign.units import G

#: factor from each accepted unit to g
UNITS_TO_G = {"g": 1.0, "m/s2": 1.0 / G, "cm/s2": 0.01 / G, "gal": 0.01 / G}
#: largest relative deviation of a time step from the first one (see the module docstring)
DT_TOLERANCE = 1e-6


def _split(line: str) -> list[str]:
    if "," in line:
        return [f.strip() for f in line.split(",")]
    if "\t" in line:
        return [f.strip() for f in line.split("\t")]
    return line.split()


def _number(field: str) -> float | None:
    try:
        v = float(field)
    except ValueError:
        return None
    return v


def _column_index(path: Path, spec: int | str, header: list[str] | None, line: int | None, what: str) -> int:
    if isinstance(spec, int) and not isinstance(spec, bool):
        if spec < 1:
            raise ParameterError(what, spec, "a column number counted from 1, or a header name")
        return spec - 1
    if header is None:
        raise RecordFormatError(path, f"{what} {spec!r}: the file has no header line to name columns", line)
    if spec not in header:
        raise RecordFormatError(path, f"{what} {spec!r} not in the header {header}", line)
    return header.index(spec)


def _value(path: Path, n: int, fields: list[str], k: int, what: str) -> float:
    if k >= len(fields):
        raise RecordFormatError(path, f"{len(fields)} fields, expected column {k + 1} ({what})", n)
    v = _number(fields[k])
    if v is None or not math.isfinite(v):
        raise RecordFormatError(path, f"column {k + 1}: {fields[k]!r} is not a finite number ({what})", n)
    return v


def _resolution(fields: list[str]) -> int | None:
    """The decimals the times of a file are written to (``10.02`` -> 2, ``2.5e-3`` -> 4): the
    finest of ``fields``; None for a form without one (``inf``, ``nan``)."""
    places = None
    for f in fields:
        try:
            exponent = Decimal(f.strip()).as_tuple().exponent
        except InvalidOperation:
            return None
        if not isinstance(exponent, int):
            return None
        places = -exponent if places is None else max(places, -exponent)
    return places


def _step(first_step: float, fields: list[str]) -> float:
    """The time step [s] of a time column: its first step to the file's own resolution. Times
    that do not start at 0 (``10.00, 10.02``) differ by ``0.019999999999999574`` in binary; the
    file says 0.02 s, as the AT2 of the same record does."""
    places = _resolution(fields)
    return float(first_step) if places is None else round(float(first_step), places)


def _dt_in_range(dt: float) -> bool:
    return math.isfinite(dt) and TEXT_DT_RANGE_S[0] <= dt <= TEXT_DT_RANGE_S[1]


def read_text_record(
    path: str | Path,
    *,
    column: int | str = 1,
    dt: float | None = None,
    time_column: int | str | None = None,
    units: str = "g",
    skip_rows: int = 0,
) -> tuple[np.ndarray, float, dict[str, Any]]:
    """Read one acceleration column of a text file.

    column : the acceleration column, counted from 1, or its header name
    dt : time step [s], or time_column : the column of times [s] (exactly one of the two)
    units : g | m/s2 | cm/s2 | gal; skip_rows : lines skipped before the header or the data
    A first (non-skipped) line that is not all numbers is the header; blank lines and lines
    starting with ``#`` are ignored. Returns acceleration [g], dt [s] and metadata.
    """
    path = Path(path)
    if (dt is None) == (time_column is None):
        raise ParameterError("dt/time_column", (dt, time_column), "exactly one of a time step and a time column")
    if dt is not None and not (isinstance(dt, (int, float)) and _dt_in_range(dt)):
        raise ParameterError("dt", dt, TEXT_DT_EXPECTED)
    if units not in UNITS_TO_G:
        raise ParameterError("units", units, " | ".join(UNITS_TO_G))
    if not (isinstance(skip_rows, int) and skip_rows >= 0):
        raise ParameterError("skip_rows", skip_rows, "a number of lines >= 0")
    try:
        text = path.read_bytes().decode("utf-8-sig")
    except FileNotFoundError:
        raise RecordFormatError(path, "file not found") from None
    except (OSError, UnicodeDecodeError) as err:
        raise RecordFormatError(path, f"cannot read as UTF-8 text ({err})") from None
    rows = [(n, line) for n, line in enumerate(re.split(r"\r\n|\r|\n", text), start=1)
            if n > skip_rows and line.strip() and not line.lstrip().startswith("#")]
    header = None
    if rows and any(_number(f) is None for f in _split(rows[0][1])):
        header = _split(rows[0][1])
        rows = rows[1:]
    if not rows:
        raise RecordFormatError(path, "no data rows: expected lines of numbers after the header")
    if len(rows) < 2:
        raise RecordFormatError(path, "one data row: a record needs at least 2 samples", rows[0][0])
    head_line = rows[0][0] - 1 if header is not None else None
    k_acc = _column_index(path, column, header, head_line, "column")
    acc = np.array([_value(path, n, _split(line), k_acc, f"acceleration in {units}") for n, line in rows])
    meta: dict[str, Any] = {"source": str(path), "format": "text", "units": units,
                            "column": column, "skip_rows": skip_rows, "npts": int(acc.size)}
    if header is not None:
        meta["header"] = header
    if time_column is not None:
        k_t = _column_index(path, time_column, header, head_line, "time_column")
        if k_t == k_acc:
            raise RecordFormatError(path, f"the time column {time_column!r} is also the acceleration "
                                    f"column (column {column!r}): name the acceleration column "
                                    "(--column / column:, e.g. 2), or give dt instead of a time column")
        fields = [_split(line) for _, line in rows]
        t = np.array([_value(path, n, f, k_t, "time in s") for (n, _), f in zip(rows, fields)])
        dt = _step(t[1] - t[0], [f[k_t] for f in fields])
        if not dt > 0:
            raise RecordFormatError(path, f"time {t[1]:.10g} after {t[0]:.10g}: expected increasing times", rows[1][0])
        if not _dt_in_range(dt):
            raise RecordFormatError(path, f"time step {dt:.10g} s (from the time column): expected "
                                    f"{TEXT_DT_EXPECTED}", rows[1][0])
        bad = np.flatnonzero(np.abs(np.diff(t) - dt) > DT_TOLERANCE * dt)
        if bad.size:
            i = int(bad[0]) + 1
            raise RecordFormatError(
                path, f"uneven time step: {t[i] - t[i - 1]:.10g} s from time {t[i - 1]:.10g} to "
                f"{t[i]:.10g}, expected dt = {dt:.10g} s (the first step) to a relative {DT_TOLERANCE:g}", rows[i][0])
        meta.update(time_column=time_column, t0_s=float(t[0]))
    assert dt is not None  # exactly one of dt and time_column (refused above otherwise)
    meta["dt_s"] = float(dt)
    return acc * UNITS_TO_G[units], float(dt), meta


#: file suffixes read as column text records
TEXT_SUFFIXES = (".csv", ".tsv", ".txt", ".dat")


@dataclass(frozen=True)
class TextOptions:
    """How to read column text records (the arguments of :func:`read_text_record`)."""

    column: int | str = 1
    dt: float | None = None
    time_column: int | str | None = None
    units: str = "g"
    skip_rows: int = 0

    def __post_init__(self) -> None:
        # each field by its option (dt, time_column, column, units, skip_rows), as everywhere
        for name in ("column", "dt", "time_column", "units", "skip_rows"):
            value = getattr(self, name)
            if value is None and name in ("units", "skip_rows"):
                value = {"units": "g", "skip_rows": 0}[name]
            object.__setattr__(self, name, check_option(name, value))
        if self.column is None:
            raise ParameterError("column", None, "the acceleration column, a number from 1 or a header name",
                                 option="column")


def read_text_as_record(path: str | Path, options: TextOptions | None) -> Record:
    """A column text file as a :class:`~srbdesign.io.record.Record` named by the file stem."""
    path = Path(path)
    options = options or TextOptions()
    acc, dt, meta = read_text_record(path, column=options.column, dt=options.dt,
                                     time_column=options.time_column, units=options.units,
                                     skip_rows=options.skip_rows)
    meta["header"] = ", ".join(meta["header"]) if "header" in meta else None
    return Record(name=path.stem, dt_s=dt, acceleration_g=acc, path=str(path),
                  metadata={k: v for k, v in meta.items() if v is not None})
