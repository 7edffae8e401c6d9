"""Ground-motion records: PEER AT2 and YAML readers, the paper's 66-record catalog, look-up.

Everything read here is converted once: inside srbdesign a record is a time step ``dt`` [s] and an
acceleration history in [g] (``Record.accel_g``; ``Record.accel_mps2`` gives [m/s^2] with
``srbdesign.units.G``). Readers never print: anything a user should know (extra values dropped, a
PGA that differs from the paper's table) is returned in ``Record.warnings`` / ``RecordSet.warnings``
and the CLI prints it. Bad input raises :class:`~srbdesign.errors.RecordFormatError` naming the file
and line, what was found and what was expected; it is never turned into a silently wrong number.

PEER AT2 layout (both the NGA generation and the older Pacific Engineering one)::

    1  PEER NGA STRONG MOTION DATABASE RECORD
    2  event, date, station, component
    3  ACCELERATION TIME SERIES IN UNITS OF G
    4  NPTS=   5372, DT=   .0100 SEC,     (variants: no comma after NPTS, filter notes after SEC)
    5+ values in [g], normally five a line, the last line possibly short

YAML record schema (see ``docs/records.md``)::

    name: pulse                 # optional, default: the file stem
    dt: 0.01                    # [s], > 0
    units: g                    # g | m/s2 | cm/s2 | gal
    acceleration: [0.0, ...]    # one value per step, in `units`
    metadata:                   # optional
      earthquake: ...
      station: ...
      component: ...
      source: ...
"""

from __future__ import annotations

import functools
import glob as _glob
import math
import os
import re
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Iterable

import numpy as np
import yaml

from srbdesign.errors import (
    ConfigError,
    InputError,
    ParameterError,
    RecordFormatError,
    RecordNotFoundError,
)
from srbdesign.io.yamlio import parse_yaml
from srbdesign.units import G

PEER_SOURCE = "PEER NGA-West2 (https://ngawest2.berkeley.edu, free registration)"
SETS = ("far-field", "near-fault")
SET_SPECS = ("far-field", "near-fault", "all")
#: Relative PGA difference [-] above which a catalog record gets a warning.
PGA_TOLERANCE = 0.03
_TABLE_OF_SET = {"far-field": 2, "near-fault": 3}

_ID_RE = re.compile(r"^(FF|NF)-(\d+)", re.IGNORECASE)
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
_UNIT_FACTORS_TO_G = {
    "g": 1.0,
    "m/s2": 1.0 / G,
    "m/s^2": 1.0 / G,
    "cm/s2": 0.01 / G,
    "cm/s^2": 0.01 / G,
    "gal": 0.01 / G,
}
_YAML_KEYS = ("name", "dt", "units", "acceleration", "metadata")
_RECORD_SUFFIXES = (".at2", ".yaml", ".yml")


def _show(text: str, limit: int = 60) -> str:
    """A found value for an error message: stripped, shortened, quoted."""
    text = text.strip()
    if len(text) > limit:
        text = text[: limit - 3] + "..."
    return repr(text)


# --------------------------------------------------------------------------------------------
# Record
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Record:
    """One ground-motion acceleration history.

    Attributes
    ----------
    name : the catalog ID (``FF-7``) or the file stem
    dt : time step [s]
    accel_g : ground acceleration [g], a read-only float array
    path : the file it was read from, or None
    metadata : earthquake, station, component, year, set, source, table_pga_g, table_pgv_mps, ...
        where known
    warnings : messages for the user (never printed here)

    ``eq=False``: records compare by identity (an array field has no single truth value).
    """

    name: str
    dt: float
    accel_g: np.ndarray
    path: str | None = None
    metadata: dict = field(default_factory=dict)
    warnings: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        accel = np.array(self.accel_g, dtype=float).reshape(-1)
        accel.setflags(write=False)
        object.__setattr__(self, "accel_g", accel)
        object.__setattr__(self, "warnings", tuple(self.warnings))
        object.__setattr__(self, "metadata", dict(self.metadata))
        dt = self.dt
        if isinstance(dt, bool) or not isinstance(dt, (int, float)) or not math.isfinite(dt) or dt <= 0:
            raise ParameterError("dt", dt, "a positive time step in s")
        object.__setattr__(self, "dt", float(dt))
        if accel.size == 0:
            raise ParameterError("accel_g", "[]", "at least one acceleration value")
        if not np.all(np.isfinite(accel)):
            raise ParameterError("accel_g", "non-finite values", "finite accelerations in g")

    @property
    def npts(self) -> int:
        """Number of samples."""
        return int(self.accel_g.size)

    @property
    def duration(self) -> float:
        """Time of the last sample [s]: ``(npts - 1) * dt``."""
        return (self.npts - 1) * self.dt

    @property
    def time(self) -> np.ndarray:
        """Sample times [s], starting at 0."""
        return np.arange(self.npts) * self.dt

    @property
    def accel_mps2(self) -> np.ndarray:
        """Ground acceleration [m/s^2] (``accel_g * G``, G = 9.81)."""
        return self.accel_g * G

    @property
    def pga_g(self) -> float:
        """Peak ground acceleration, max |a| [g]."""
        return float(np.max(np.abs(self.accel_g)))

    @property
    def velocity_mps(self) -> np.ndarray:
        """Ground velocity [m/s]: trapezoid integration of ``accel_mps2`` from rest."""
        a = self.accel_mps2
        v = np.zeros_like(a)
        v[1:] = np.cumsum(0.5 * (a[1:] + a[:-1]) * self.dt)
        return v

    @property
    def pgv_mps(self) -> float:
        """Peak ground velocity [m/s] of the trapezoid-integrated (unfiltered) velocity."""
        return float(np.max(np.abs(self.velocity_mps)))

    def scaled_to_pga(self, pga_g: float) -> "Record":
        """A copy scaled so that its PGA is ``pga_g`` [g]; metadata gains ``scale_factor``."""
        if isinstance(pga_g, bool) or not isinstance(pga_g, (int, float)) or not (
            math.isfinite(pga_g) and pga_g > 0
        ):
            raise ParameterError("scale_pga", pga_g, "a positive PGA in g")
        current = self.pga_g
        if current <= 0:
            raise ParameterError(f"{self.name}: PGA", current, "a record that is not all zeros")
        factor = float(pga_g) / current
        meta = dict(self.metadata)
        meta["scale_factor"] = factor * float(meta.get("scale_factor", 1.0))
        return replace(self, accel_g=self.accel_g * factor, metadata=meta)


@dataclass
class RecordSet:
    """The records a list of specs resolved to.

    records : in the order given (a set in catalog order), without duplicates
    missing : catalog IDs of a named set that have no file in the records directory
    warnings : every warning, including each record's own ``Record.warnings``
    """

    records: list[Record] = field(default_factory=list)
    missing: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


# --------------------------------------------------------------------------------------------
# PEER AT2
# --------------------------------------------------------------------------------------------


def _read_text(path: Path) -> str:
    """File -> text; missing, empty and binary files are errors."""
    if not path.exists():
        raise RecordNotFoundError(f"{path}: file not found")
    if path.is_dir():
        raise RecordFormatError(path, "is a directory, expected a record file")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise RecordFormatError(path, f"cannot be read ({exc.strerror or exc})") from None
    if not data.strip():
        raise RecordFormatError(path, "empty file, expected a ground-motion record")
    bad = re.search(rb"[\x00-\x08\x0e-\x1f\x7f]", data)
    if bad is not None:
        line = data.count(b"\n", 0, bad.start()) + 1
        raise RecordFormatError(
            path,
            f"binary content (byte 0x{data[bad.start()]:02x} at offset {bad.start()}), "
            "expected a text file",
            line,
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _split_lines(text: str) -> list[str]:
    """Lines without their ends (LF, CRLF or CR), a final empty piece dropped."""
    lines = re.split(r"\r\n|\r|\n", text)
    if lines and lines[-1] == "":
        lines.pop()
    return lines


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
                f"this is a {kind.lower()} time series ({_show(line)}, a PEER .{ext} file); "
                "expected 'ACCELERATION TIME SERIES IN UNITS OF G' (a .AT2 file)",
                3,
            )
    if "ACCELERATION" not in upper:
        raise RecordFormatError(
            path,
            f"expected 'ACCELERATION TIME SERIES IN UNITS OF G', found {_show(line)}",
            3,
        )
    units = re.search(r"UNITS\s+OF\s+([A-Z0-9/*^]+)", upper)
    if units is None or units.group(1) != "G":
        found = units.group(1) if units else "no units"
        raise RecordFormatError(
            path,
            f"expected acceleration in units of G, found {found!r} in {_show(line)}",
            3,
        )


def _to_float(token: str) -> float:
    return float(token.replace("D", "E").replace("d", "e"))


def _parse_npts_dt(path: Path, line: str) -> tuple[int, float]:
    match = _NPTS_DT_RE.match(line) or _LEGACY_NPTS_DT_RE.match(line)
    if match is None:
        raise RecordFormatError(path, f"{_NPTS_DT_EXPECTED}, found {_show(line)}", 4)
    npts = int(match.group("npts"))
    dt = _to_float(match.group("dt"))
    if npts < 2:
        raise RecordFormatError(path, f"NPTS={npts}: expected at least 2 points (a time history)", 4)
    if not math.isfinite(dt) or dt <= 0:
        raise RecordFormatError(
            path, f"DT={match.group('dt')}: expected a positive time step in seconds", 4
        )
    return npts, dt


def _parse_values(path: Path, lines: list[str], first_line: int) -> tuple[list[float], int]:
    """Numbers from data lines; returns the values and, per value, nothing else.

    Tokens are separated by blanks; a Fortran field that runs into the next (``-.1E-02-.2E-02``)
    is split. Returns ``(values, last_line_with_values)``.
    """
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
                    path, f"non-numeric value {_show(token, 30)}, expected a number in g", lineno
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
    lines = _split_lines(_read_text(path))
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
            f"found {_show(line1)}",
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
        dt=dt,
        accel_g=np.asarray(values, dtype=float),
        path=str(path),
        metadata=meta,
        warnings=tuple(warnings),
    )


# --------------------------------------------------------------------------------------------
# YAML records
# --------------------------------------------------------------------------------------------


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _load_yaml(path: Path, text: str) -> tuple[Any, Any]:
    """YAML text -> (data, node) with duplicate keys rejected; errors name file and line."""
    return parse_yaml(text, lambda message, line: RecordFormatError(path, message, line))


def _node_lines(node: Any) -> dict[str, Any]:
    """Top-level key -> value node, to give line numbers in messages."""
    out: dict[str, Any] = {}
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            if isinstance(key_node, yaml.ScalarNode):
                out[key_node.value] = value_node
    return out


def _found(value: Any) -> str:
    """A YAML value for a message: strings quoted, everything shortened."""
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."


def _hint(value: Any) -> str:
    """PyYAML (YAML 1.1) reads 1.0e3 and 1e-2 as text: say so."""
    if isinstance(value, str) and re.fullmatch(r"\s*[+-]?(\d+\.?\d*|\.\d+)[eE]\d+\s*|\s*[+-]?\d+[eE][+-]?\d+\s*", value):
        return " (PyYAML reads numbers like 1.0e3 or 1e-2 as text: write 1.0e+3, 1.0e-2)"
    return ""


def read_yaml_record(path: str | Path) -> Record:
    """Read a YAML record (schema in the module docstring); acceleration converted to [g].

    Every problem is collected and raised once as a RecordFormatError naming the lines.
    """
    path = Path(path)
    text = _read_text(path)
    data, node = _load_yaml(path, text)
    if not isinstance(data, dict):
        raise RecordFormatError(
            path,
            f"expected a mapping with keys {', '.join(_YAML_KEYS)}, found {type(data).__name__}",
            1,
        )
    nodes = _node_lines(node)

    def line_of(key: str, index: int | None = None) -> int | None:
        n = nodes.get(key)
        if n is None:
            return None
        if index is not None and isinstance(n, yaml.SequenceNode) and index < len(n.value):
            n = n.value[index]
        return n.start_mark.line + 1

    problems: list[tuple[int | None, str]] = []
    for key in data:
        if key not in _YAML_KEYS:
            problems.append(
                (line_of(str(key)), f"unknown key {key!r}: expected one of {', '.join(_YAML_KEYS)}")
            )

    name = data.get("name", path.stem)
    if not isinstance(name, (str, int)) or isinstance(name, bool) or str(name).strip() == "":
        problems.append((line_of("name"), f"name: {_found(name)} is not a name, expected a string"))
        name = path.stem
    name = str(name)

    dt = data.get("dt")
    if "dt" not in data:
        problems.append((None, "dt: missing, expected the time step in s (e.g. dt: 0.01)"))
    elif not _is_number(dt):
        problems.append(
            (line_of("dt"), f"dt: {_found(dt)} is not a number, expected a time step in s{_hint(dt)}")
        )
    elif not (math.isfinite(dt) and dt > 0):
        problems.append((line_of("dt"), f"dt: {_found(dt)}, expected a positive time step in s"))

    units = data.get("units")
    factor = None
    if "units" not in data:
        problems.append((None, "units: missing, expected one of g, m/s2, cm/s2, gal"))
    else:
        factor = None if isinstance(units, bool) else _UNIT_FACTORS_TO_G.get(
            str(units).strip().lower().replace(" ", "")
        )
        if factor is None:
            problems.append(
                (line_of("units"), f"units: {_found(units)}, expected one of g, m/s2, cm/s2, gal")
            )

    accel = data.get("acceleration")
    values: list[float] = []
    if "acceleration" not in data:
        problems.append((None, "acceleration: missing, expected a list of numbers"))
    elif not isinstance(accel, list) or len(accel) < 2:
        problems.append(
            (
                line_of("acceleration"),
                f"acceleration: expected a list of at least 2 numbers, found {_found(accel)}",
            )
        )
    else:
        bad = 0
        for i, v in enumerate(accel):
            if _is_number(v) and math.isfinite(v):
                values.append(float(v))
                continue
            bad += 1
            if bad <= 5:
                what = "is not finite" if _is_number(v) else f"is not a number{_hint(v)}"
                problems.append(
                    (line_of("acceleration", i), f"acceleration[{i}]: {_found(v)} {what}")
                )
        if bad > 5:
            problems.append((None, f"acceleration: {bad - 5} more value(s) that are not numbers"))

    metadata = data.get("metadata", {})
    if metadata is None:
        metadata = {}
    if not isinstance(metadata, dict):
        problems.append(
            (line_of("metadata"), f"metadata: expected a mapping, found {_found(metadata)}")
        )
        metadata = {}
    else:
        for k, v in metadata.items():
            if isinstance(v, (dict, list)):
                problems.append(
                    (line_of("metadata"), f"metadata.{k}: expected a single value, found {_found(v)}")
                )

    if len(problems) == 1:
        line, message = problems[0]
        raise RecordFormatError(path, message, line)
    if problems:
        listed = "\n".join(
            f"  - {'' if line is None else f'line {line}: '}{message}" for line, message in problems
        )
        raise RecordFormatError(path, f"{len(problems)} problems:\n{listed}")
    meta = {str(k): v for k, v in metadata.items()}
    meta["format"] = "YAML"
    meta["units_in_file"] = str(units)
    return Record(
        name=name,
        dt=float(dt),
        accel_g=np.asarray(values, dtype=float) * factor,
        path=str(path),
        metadata=meta,
    )


def write_yaml_record(record: Record, path: str | Path, units: str = "g") -> None:
    """Write ``record`` as a YAML record (``units`` one of g, m/s2, cm/s2, gal)."""
    factor = _UNIT_FACTORS_TO_G.get(units)
    if factor is None:
        raise ParameterError("units", units, "one of g, m/s2, cm/s2, gal")
    meta = {k: v for k, v in record.metadata.items() if isinstance(v, (str, int, float))}
    doc = {
        "name": record.name,
        "dt": record.dt,
        "units": units,
        "acceleration": [float(v) for v in record.accel_g / factor],
    }
    if meta:
        doc["metadata"] = meta
    Path(path).write_text(yaml.safe_dump(doc, sort_keys=False, default_flow_style=None))


# --------------------------------------------------------------------------------------------
# Any record file
# --------------------------------------------------------------------------------------------


def _read_file(path: Path) -> Record:
    """Dispatch on suffix, then on content."""
    suffix = path.suffix.lower()
    if suffix == ".at2":
        return read_at2(path)
    if suffix in (".yaml", ".yml"):
        return read_yaml_record(path)
    if suffix in (".vt2", ".dt2"):
        kind = "velocity" if suffix == ".vt2" else "displacement"
        raise RecordFormatError(
            path,
            f"a PEER {suffix[1:].upper()} file holds a {kind} time series; "
            "expected an acceleration record (.AT2)",
        )
    text = _read_text(path)
    first = next((ln for ln in _split_lines(text) if ln.strip()), "")
    if "PEER" in first.upper():
        return read_at2(path)
    if re.match(r"^\s*(name|dt|units|acceleration|metadata)\s*:", text, re.MULTILINE):
        return read_yaml_record(path)
    raise RecordFormatError(
        path,
        f"unknown record format: expected a PEER .AT2 file or a YAML record (.yaml), "
        f"found {_show(first)}",
        1,
    )


def _catalog_id_of(record: Record, path: Path | None) -> str | None:
    """The catalog ID a record stands for: its name, or the file-name prefix ``FF-7_``."""
    candidates = [record.name]
    if path is not None:
        candidates.append(path.stem)
    for text in candidates:
        match = _ID_RE.match(text)
        if match is None:
            continue
        rest = text[match.end():]
        if rest and rest[0] not in "_.":
            continue
        ident = f"{match.group(1).upper()}-{int(match.group(2))}"
        if ident in catalog_by_id():
            return ident
    return None


def _attach_catalog(record: Record, entry: "CatalogEntry") -> Record:
    """Catalog metadata and the PGA check (> 3 % from the paper's table -> warning)."""
    meta = dict(record.metadata)
    for key in ("earthquake", "station", "component"):
        if key in meta and meta[key] != getattr(entry, key):
            meta[f"file_{key}"] = meta[key]
    meta.update(
        earthquake=entry.earthquake,
        year=entry.year,
        station=entry.station,
        component=entry.component,
        set=entry.set,
        table=f"Table {_TABLE_OF_SET[entry.set]}",
        table_pga_g=entry.pga_g,
        table_pgv_mps=entry.pgv_mps,
    )
    if entry.peer_file:
        meta["peer_file"] = entry.peer_file
    meta.setdefault("source", "PEER NGA-West2")
    warnings = list(record.warnings)
    pga = record.pga_g
    if entry.pga_g:
        diff = abs(pga - entry.pga_g) / entry.pga_g
        meta["pga_diff_pct"] = 100.0 * diff
        if diff > PGA_TOLERANCE:
            warnings.append(
                f"{entry.id}: computed PGA {pga:.3f} g differs from the paper's "
                f"Table {_TABLE_OF_SET[entry.set]} value {entry.pga_g:.3f} g by {100 * diff:.1f} %: "
                "this file is likely a different processing of the same record; "
                "results use the file's values"
            )
    return replace(record, name=entry.id, metadata=meta, warnings=tuple(warnings))


def read_record(path: str | Path) -> Record:
    """Read an AT2 or YAML record (by suffix, else by content).

    A file that stands for a catalog record (named ``FF-7_....AT2`` or with ``name: FF-7``) is
    named by its ID, gets the catalog's metadata and the PGA check against the paper's table.
    """
    path = Path(path)
    record = _read_file(path)
    ident = _catalog_id_of(record, path)
    if ident is not None:
        record = _attach_catalog(record, catalog_by_id()[ident])
    return record


# --------------------------------------------------------------------------------------------
# Catalog
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CatalogEntry:
    """One record of the paper's Tables 2 and 3.

    pga_g [g] and pgv_mps [m/s] are the table's values; peer_file is PEER's file name or None.
    """

    id: str
    set: str
    earthquake: str
    year: int
    station: str
    component: str
    pga_g: float
    pgv_mps: float
    peer_file: str | None = None

    @property
    def table(self) -> int:
        """The paper's table number (2 far-field, 3 near-fault)."""
        return _TABLE_OF_SET[self.set]

    def expected_files(self) -> list[str]:
        """File names looked for in a records directory, in order."""
        names = [f"{self.id}_*.AT2", f"{self.id}.AT2", f"{self.id}.yaml"]
        if self.peer_file:
            names.append(self.peer_file)
        return names


def catalog_path() -> Path:
    """``records/catalog.yaml`` next to the package (editable install)."""
    return Path(__file__).resolve().parents[2] / "records" / "catalog.yaml"


@functools.lru_cache(maxsize=1)
def _load_catalog_cached() -> tuple[CatalogEntry, ...]:
    path = catalog_path()
    if not path.is_file():
        raise ConfigError(
            f"record catalog not found at {path}; install srbdesign from its repository "
            "(pip install -e .) so that records/catalog.yaml is next to the package"
        )
    data, _ = _load_yaml(path, path.read_text(encoding="utf-8"))
    rows = data.get("records") if isinstance(data, dict) else None
    if not isinstance(rows, list):
        raise ConfigError("expected a top-level 'records:' list", path)
    problems: list[str] = []
    entries: list[CatalogEntry] = []
    seen: set[str] = set()
    for i, row in enumerate(rows):
        where = f"records[{i}]"
        if not isinstance(row, dict):
            problems.append(f"{where}: expected a mapping")
            continue
        try:
            entry = CatalogEntry(
                id=str(row["id"]),
                set=str(row["set"]),
                earthquake=str(row["earthquake"]),
                year=int(row["year"]),
                station=str(row["station"]),
                component=str(row["component"]),
                pga_g=float(row["pga_g"]),
                pgv_mps=float(row["pgv_mps"]),
                peer_file=None if row.get("peer_file") is None else str(row["peer_file"]),
            )
        except KeyError as exc:
            problems.append(f"{where}: missing key {exc.args[0]!r}")
            continue
        except (TypeError, ValueError) as exc:
            problems.append(f"{where}: {exc}")
            continue
        if entry.set not in SETS:
            problems.append(f"{where}.set: {entry.set!r}, expected far-field or near-fault")
        if entry.id in seen:
            problems.append(f"{where}.id: duplicate {entry.id!r}")
        seen.add(entry.id)
        entries.append(entry)
    if problems:
        raise ConfigError(problems, path)
    return tuple(entries)


def load_catalog() -> list[CatalogEntry]:
    """The 66 records of the paper's Tables 2 and 3, in table order."""
    return list(_load_catalog_cached())


@functools.lru_cache(maxsize=1)
def _catalog_by_id_cached() -> dict[str, CatalogEntry]:
    return {e.id: e for e in _load_catalog_cached()}


def catalog_by_id() -> dict[str, CatalogEntry]:
    """Catalog ID (``FF-7``) -> CatalogEntry."""
    return dict(_catalog_by_id_cached())


# --------------------------------------------------------------------------------------------
# Records directory and look-up
# --------------------------------------------------------------------------------------------


def records_dir(explicit: str | Path | None = None) -> Path:
    """The records directory: ``explicit``, else env ``SRBDESIGN_RECORDS``, else ``./records``."""
    if explicit is not None and str(explicit) != "":
        return Path(explicit)
    env = os.environ.get("SRBDESIGN_RECORDS")
    if env:
        return Path(env)
    return Path("records")


def _listing(directory: Path) -> list[str]:
    try:
        return sorted(p.name for p in directory.iterdir() if p.is_file())
    except OSError:
        return []


def find_record_file(entry: CatalogEntry, directory: Path, listing: list[str] | None = None) -> Path | None:
    """The file for a catalog entry in ``directory``: ``<ID>_*.AT2``, ``<ID>.AT2``,
    ``<ID>.yaml`` (or ``.yml``) or the PEER file name; suffixes compared case-insensitively.

    Several ``<ID>_*.AT2`` files are an error (which one is meant is not clear).
    """
    names = _listing(directory) if listing is None else listing
    prefix = f"{entry.id}_".lower()
    matches = [n for n in names if n.lower().startswith(prefix) and n.lower().endswith(".at2")]
    if len(matches) > 1:
        raise InputError(
            f"{directory}: several files match {entry.id}_*.AT2 ({', '.join(matches)}); keep one"
        )
    if matches:
        return directory / matches[0]
    lower = {n.lower(): n for n in names}
    wanted = [f"{entry.id}.at2", f"{entry.id}.yaml", f"{entry.id}.yml"]
    if entry.peer_file:
        wanted.append(entry.peer_file.lower())
    for w in wanted:
        if w.lower() in lower:
            return directory / lower[w.lower()]
    return None


def catalog_availability(records_dir: str | Path | None = None) -> list[tuple[CatalogEntry, Path | None]]:
    """Each catalog entry with its file in the records directory (None where missing)."""
    directory = _records_dir_func(records_dir)
    listing = _listing(directory)
    return [(e, find_record_file(e, directory, listing)) for e in load_catalog()]


def _download_hint(entry: CatalogEntry, directory: Path) -> str:
    peer = entry.peer_file or "<PEER name>.AT2"
    name = f"{entry.id}_{peer}"
    return (
        f"download from PEER NGA-West2 (https://ngawest2.berkeley.edu, free registration) "
        f"and place it in {directory} as {name}"
    )


def _missing_message(entry: CatalogEntry, directory: Path) -> str:
    expected = " or ".join(entry.expected_files())
    where = directory if directory.is_dir() else f"{directory} (directory does not exist)"
    return (
        f"{entry.id} ({entry.earthquake} {entry.year}, {entry.station} {entry.component}): "
        f"no record file in {where}; expected {expected}; {_download_hint(entry, directory)}"
    )


def _normalise_id(spec: str) -> str | None:
    match = _ID_RE.fullmatch(spec.strip())
    if match is None:
        return None
    return f"{match.group(1).upper()}-{int(match.group(2))}"


def _ids_summary() -> str:
    cat = load_catalog()
    ff = [e.id for e in cat if e.set == "far-field"]
    nf = [e.id for e in cat if e.set == "near-fault"]
    return f"{ff[0]} ... {ff[-1]} and {nf[0]} ... {nf[-1]}"


def _resolve_one_spec(
    spec: str, directory: Path, listing: list[str]
) -> tuple[list[Record], list[str], list[str]]:
    """One spec -> (records, missing IDs, set-level warnings)."""
    key = spec.strip()
    low = key.lower()
    if low in SET_SPECS:
        entries = [e for e in load_catalog() if low == "all" or e.set == low]
        found: list[Record] = []
        missing: list[str] = []
        for entry in entries:
            path = find_record_file(entry, directory, listing)
            if path is None:
                missing.append(entry.id)
                continue
            found.append(_read_for_entry(path, entry))
        if not found:
            where = directory if directory.is_dir() else f"{directory} (directory does not exist)"
            raise RecordNotFoundError(
                f"{low}: none of the {len(entries)} records is available in {where}; "
                f"expected files such as {entries[0].id}_{entries[0].peer_file or '<PEER name>.AT2'}; "
                "download them from PEER NGA-West2 (https://ngawest2.berkeley.edu, free "
                f"registration) and place them in {directory} as <ID>_<PEER name>.AT2 "
                "(see 'srbdesign records list' for the names)"
            )
        warnings = []
        if missing:
            warnings.append(
                f"{low}: {len(found)} of {len(entries)} records available in {directory}; "
                f"missing {', '.join(missing)} (download them from PEER NGA-West2, "
                "https://ngawest2.berkeley.edu, free registration, and place them in "
                f"{directory} as <ID>_<PEER name>.AT2; 'srbdesign records list' shows the names)"
            )
        return found, missing, warnings

    ident = _normalise_id(key)
    if ident is not None:
        entry = catalog_by_id().get(ident)
        if entry is None:
            raise RecordNotFoundError(
                f"{key}: unknown record ID; the catalog has {_ids_summary()} "
                "(see 'srbdesign records list')"
            )
        path = find_record_file(entry, directory, listing)
        if path is None:
            raise RecordNotFoundError(_missing_message(entry, directory))
        return [_read_for_entry(path, entry)], [], []

    as_path = Path(key)
    for candidate in (as_path, directory / as_path):
        if candidate.is_file():
            return [read_record(candidate)], [], []
        if candidate.is_dir():
            raise RecordNotFoundError(
                f"{candidate}: is a directory; name a record file, an ID or a glob "
                f"such as '{candidate}/*.AT2'"
            )

    if any(ch in key for ch in "*?["):
        matches = sorted(_glob.glob(key))
        if not matches and not as_path.is_absolute():
            matches = sorted(_glob.glob(str(directory / key)))
        files = [m for m in matches if Path(m).is_file() and Path(m).suffix.lower() in _RECORD_SUFFIXES]
        if not files:
            raise RecordNotFoundError(
                f"{key}: no record file (.AT2, .yaml) matches, in the working directory or in "
                f"{directory}"
            )
        return [read_record(Path(m)) for m in files], [], []

    raise RecordNotFoundError(
        f"{key}: not a record ID ({_ids_summary()}), a set (far-field, near-fault, all), "
        f"an existing file, or a glob matching a file (records directory: {directory})"
    )


def _read_for_entry(path: Path, entry: CatalogEntry) -> Record:
    record = _read_file(path)
    return _attach_catalog(record, entry)


def resolve_records(
    specs: Iterable[str],
    records_dir: str | Path | None = None,
    scale_pga: float | None = None,
) -> RecordSet:
    """Resolve record specs (IDs, sets ``far-field``/``near-fault``/``all``, paths, globs).

    IDs are looked up in the records directory (see :func:`records_dir`). A named ID that is
    missing, an unknown spec, or a set with nothing available raises RecordNotFoundError; a set
    runs what is available and lists the rest in ``missing``. An unreadable file raises.
    ``scale_pga`` [g] scales every record to that PGA.
    """
    directory = _records_dir_func(records_dir)
    listing = _listing(directory)
    result = RecordSet()
    seen: set[str] = set()
    specs = list(specs)
    if not specs:
        raise RecordNotFoundError("no record given: name an ID, a set, a file or a glob")
    if scale_pga is not None and (
        isinstance(scale_pga, bool)
        or not isinstance(scale_pga, (int, float))
        or not (math.isfinite(scale_pga) and scale_pga > 0)
    ):
        raise ParameterError("--scale-pga", scale_pga, "a positive PGA in g")
    for spec in specs:
        records, missing, warnings = _resolve_one_spec(str(spec), directory, listing)
        result.warnings.extend(warnings)
        for m in missing:
            if m not in result.missing:
                result.missing.append(m)
        for record in records:
            key = str(Path(record.path).resolve()) if record.path else f"name:{record.name}"
            if key in seen:
                continue
            seen.add(key)
            if scale_pga is not None:
                record = record.scaled_to_pga(float(scale_pga))
            result.records.append(record)
            result.warnings.extend(record.warnings)
    # an ID found later is no longer missing
    present = {r.name for r in result.records}
    result.missing = [m for m in result.missing if m not in present]
    return result


_records_dir_func = records_dir


def resolve_record(spec: str, records_dir: str | Path | None = None, scale_pga: float | None = None) -> Record:
    """Exactly one record from an ID, a path or a glob matching one file."""
    result = resolve_records([spec], records_dir=records_dir, scale_pga=scale_pga)
    if len(result.records) != 1 or result.missing:
        raise RecordNotFoundError(
            f"{spec}: names {len(result.records) + len(result.missing)} records; "
            "name one record (an ID, a file or a glob matching one file)"
        )
    return result.records[0]
