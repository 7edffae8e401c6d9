"""YAML ground-motion records (schema in ``docs/records.md``)::

    name: pulse                 # optional, default: the file stem
    dt: 0.01                    # [s], > 0
    units: g                    # g | m/s2 | cm/s2 | gal
    acceleration: [0.0, ...]    # one value per step, in `units`
    metadata:                   # optional
      earthquake: ...
      station: ...
      component: ...
      source: ...

Every problem of a file is collected and raised once, each with its line.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any, Callable, TypeGuard

import numpy as np
import yaml

from srbdesign.errors import ParameterError, RecordFormatError
from srbdesign.io.files import atomic_write
from srbdesign.io.record import Record, read_text
from srbdesign.io.yamlio import parse_yaml
from srbdesign.units import G

#: Factor from each accepted unit to [g].
UNIT_FACTORS_TO_G = {
    "g": 1.0,
    "m/s2": 1.0 / G,
    "m/s^2": 1.0 / G,
    "cm/s2": 0.01 / G,
    "cm/s^2": 0.01 / G,
    "gal": 0.01 / G,
}
YAML_KEYS = ("name", "dt", "units", "acceleration", "metadata")

#: (line or None, message) of one problem
Problem = tuple[int | None, str]
LineOf = Callable[..., int | None]


def _is_number(value: Any) -> TypeGuard[int | float]:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def load_record_yaml(path: Path, text: str) -> tuple[Any, Any]:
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


def _check_name(data: dict, path: Path, line_of: LineOf, problems: list[Problem]) -> str:
    name = data.get("name", path.stem)
    if not isinstance(name, (str, int)) or isinstance(name, bool) or str(name).strip() == "":
        problems.append((line_of("name"), f"name: {_found(name)} is not a name, expected a string"))
        name = path.stem
    return str(name)


def _check_dt(data: dict, line_of: LineOf, problems: list[Problem]) -> None:
    dt = data.get("dt")
    if "dt" not in data:
        problems.append((None, "dt: missing, expected the time step in s (e.g. dt: 0.01)"))
    elif not _is_number(dt):
        problems.append(
            (line_of("dt"), f"dt: {_found(dt)} is not a number, expected a time step in s{_hint(dt)}")
        )
    elif not (math.isfinite(dt) and dt > 0):
        problems.append((line_of("dt"), f"dt: {_found(dt)}, expected a positive time step in s"))


def _check_units(data: dict, line_of: LineOf, problems: list[Problem]) -> float | None:
    """The factor from the file's units to [g], or None."""
    units = data.get("units")
    if "units" not in data:
        problems.append((None, "units: missing, expected one of g, m/s2, cm/s2, gal"))
        return None
    factor = None if isinstance(units, bool) else UNIT_FACTORS_TO_G.get(
        str(units).strip().lower().replace(" ", "")
    )
    if factor is None:
        problems.append(
            (line_of("units"), f"units: {_found(units)}, expected one of g, m/s2, cm/s2, gal")
        )
    return factor


def _check_acceleration(data: dict, line_of: LineOf, problems: list[Problem]) -> list[float]:
    accel = data.get("acceleration")
    values: list[float] = []
    if "acceleration" not in data:
        problems.append((None, "acceleration: missing, expected a list of numbers"))
        return values
    if not isinstance(accel, list) or len(accel) < 2:
        problems.append(
            (
                line_of("acceleration"),
                f"acceleration: expected a list of at least 2 numbers, found {_found(accel)}",
            )
        )
        return values
    bad = 0
    for i, v in enumerate(accel):
        if _is_number(v) and math.isfinite(v):
            values.append(float(v))
            continue
        bad += 1
        if bad <= 5:
            what = "is not finite" if _is_number(v) else f"is not a number{_hint(v)}"
            problems.append((line_of("acceleration", i), f"acceleration[{i}]: {_found(v)} {what}"))
    if bad > 5:
        problems.append((None, f"acceleration: {bad - 5} more value(s) that are not numbers"))
    return values


def _check_metadata(data: dict, line_of: LineOf, problems: list[Problem]) -> dict:
    metadata = data.get("metadata", {})
    if metadata is None:
        return {}
    if not isinstance(metadata, dict):
        problems.append(
            (line_of("metadata"), f"metadata: expected a mapping, found {_found(metadata)}")
        )
        return {}
    for k, v in metadata.items():
        if isinstance(v, (dict, list)):
            problems.append(
                (line_of("metadata"), f"metadata.{k}: expected a single value, found {_found(v)}")
            )
    return metadata


def _raise_problems(path: Path, problems: list[Problem]) -> None:
    if len(problems) == 1:
        line, message = problems[0]
        raise RecordFormatError(path, message, line)
    if problems:
        listed = "\n".join(
            f"  - {'' if line is None else f'line {line}: '}{message}" for line, message in problems
        )
        raise RecordFormatError(path, f"{len(problems)} problems:\n{listed}")


def read_yaml_record(path: str | Path) -> Record:
    """Read a YAML record (schema in the module docstring); acceleration converted to [g].

    Every problem is collected and raised once as a RecordFormatError naming the lines.
    """
    path = Path(path)
    data, node = load_record_yaml(path, read_text(path))
    if not isinstance(data, dict):
        raise RecordFormatError(
            path,
            f"expected a mapping with keys {', '.join(YAML_KEYS)}, found {type(data).__name__}",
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

    problems: list[Problem] = [
        (line_of(str(key)), f"unknown key {key!r}: expected one of {', '.join(YAML_KEYS)}")
        for key in data if key not in YAML_KEYS
    ]
    name = _check_name(data, path, line_of, problems)
    _check_dt(data, line_of, problems)
    factor = _check_units(data, line_of, problems)
    values = _check_acceleration(data, line_of, problems)
    metadata = _check_metadata(data, line_of, problems)
    _raise_problems(path, problems)
    meta = {str(k): v for k, v in metadata.items()}
    meta["format"] = "YAML"
    meta["units_in_file"] = str(data["units"])
    return Record(
        name=name,
        dt_s=float(data["dt"]),
        acceleration_g=np.asarray(values, dtype=float) * factor,
        path=str(path),
        metadata=meta,
    )


def write_yaml_record(record: Record, path: str | Path, units: str = "g", comment: str | None = None) -> None:
    """Write ``record`` as a YAML record (``units`` one of g, m/s2, cm/s2, gal), atomically;
    ``comment`` becomes a first ``# ...`` line (e.g. the srbdesign marker)."""
    factor = UNIT_FACTORS_TO_G.get(units)
    if factor is None:
        raise ParameterError("units", units, "one of g, m/s2, cm/s2, gal")
    meta = {k: v for k, v in record.metadata.items() if isinstance(v, (str, int, float))}
    body = {
        "name": record.name,
        "dt": record.dt_s,
        "units": units,
        "acceleration": [float(v) for v in record.acceleration_g / factor],
    }
    if meta:
        body["metadata"] = meta
    head = "" if comment is None else f"# {comment}\n"
    atomic_write(path, head + yaml.safe_dump(body, sort_keys=False, default_flow_style=None))
