"""Validation of batch configs: the collector of every problem (key path, value, what was
expected; lines added at the end), value checks and the dry bearing build."""

from __future__ import annotations

from typing import Any

from srbdesign.errors import closest_key
from srbdesign.options import BadValue
from srbdesign.study import sweep as sw


def hint(key: str, allowed) -> str:
    if "-" in key and key.replace("-", "_") in allowed:
        return f" (option names use underscores: did you mean '{key.replace('-', '_')}'?)"
    close = closest_key(key, allowed)
    return f" (did you mean '{close}'?)" if close else ""


class Collector:
    """Every problem of a config, with its key path; :meth:`located` adds the lines."""

    def __init__(self):
        self.problems: list[str] = []
        self.paths: list[str] = []

    def add(self, path: str, message: str) -> None:
        self.problems.append(f"{path}: {message}")
        self.paths.append(path)

    def located(self, lines: dict[str, int]) -> list[str]:
        """``line N: key.path: message``, in file order."""
        from srbdesign.io.yamlio import line_of

        rows = [(line_of(lines, path), i, msg) for i, (path, msg) in enumerate(zip(self.paths, self.problems))]
        rows.sort(key=lambda r: (r[0] is None, r[0] or 0, r[1]))
        return [f"line {ln}: {msg}" if ln else msg for ln, _, msg in rows]

    def bad(self, path: str, value: Any, expected: str) -> None:
        self.add(path, f"got {value!r}, expected {expected}")

    def unknown(self, path: str, key: str, allowed) -> None:
        self.add(f"{path}.{key}" if path else str(key),
                 f"unknown key{hint(str(key), allowed)}; expected one of: {', '.join(sorted(allowed))}")


def check_value(col: Collector, path: str, checker, value):
    try:
        return True, checker(value)
    except BadValue as bad:
        col.bad(path, value, str(bad))
        return False, None


def dry_bearing(col: Collector, jpath: str, opts: dict, label: str = "") -> None:
    from srbdesign.errors import ParameterError

    try:
        sw.bearing_from_options(opts)
    except ParameterError as err:
        col.add(jpath + label, str(err))
