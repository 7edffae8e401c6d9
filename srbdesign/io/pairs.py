"""Horizontal record pairs: ``A+B`` specs and ``X-pair`` files.

- ``A+B``: two IDs, paths or globs (each naming one record) joined by ``+``;
- a name ``X-pair`` (``X`` a catalog ID) is looked up as ``X-pair_*.AT2``, ``X-pair.AT2`` or
  ``X-pair.yaml`` in the records directory, like an ID;
- ``bidirectional``: every plain spec (ID, set, path, glob) is paired with the file of its ID's
  ``X-pair`` in the records directory (the layout of ``shared/records/pairs``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Iterable

import numpy as np

from srbdesign.errors import ParameterError, RecordNotFoundError
from srbdesign.io.catalog import normalise_id
from srbdesign.io.lookup import read_record as read_one
from srbdesign.io.lookup import records_dir, resolve_record, resolve_records
from srbdesign.io.record import Record, check_scale_pga, vertical_times
from srbdesign.io.text_record import TextOptions

PAIR_SUFFIX = "-pair"


@dataclass(frozen=True, eq=False)
class RecordPair:
    """Two horizontal components of one station and event: ``first`` along x at angle 0;
    ``vertical``: the station's vertical component on the same samples (up positive), or None."""

    first: Record
    second: Record
    vertical: Record | None = None

    @property
    def id(self) -> str:
        """``A+B``."""
        return f"{self.first.name}+{self.second.name}"

    @property
    def components(self) -> tuple[str, str]:
        return self.first.name, self.second.name


@dataclass
class PairSet:
    """The pairs a list of specs resolved to (in order, without duplicates), and warnings."""

    pairs: list[RecordPair] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def _pair_file(ident: str, directory: Path) -> Path | None:
    """``<ID>-pair_*.AT2``, ``<ID>-pair.AT2`` or ``<ID>-pair.yaml`` in ``directory``."""
    stem = f"{ident}{PAIR_SUFFIX}".lower()
    try:
        names = sorted(p.name for p in directory.iterdir() if p.is_file())
    except OSError:
        return None
    hits = [n for n in names if n.lower().startswith(stem + "_") and n.lower().endswith(".at2")]
    hits += [n for n in names if n.lower() in (stem + ".at2", stem + ".yaml", stem + ".yml")]
    if len(hits) > 1:
        raise RecordNotFoundError(f"{directory}: several files match {ident}{PAIR_SUFFIX} "
                                  f"({', '.join(hits)}); keep one")
    return directory / hits[0] if hits else None


def _second_of(record: Record, directory: Path) -> Record:
    ident = normalise_id(record.name)
    path = _pair_file(ident, directory) if ident else None
    if path is None:
        raise RecordNotFoundError(
            f"{record.name}: --bidirectional found no second component "
            f"{record.name}{PAIR_SUFFIX}_*.AT2 (or {record.name}{PAIR_SUFFIX}.yaml) in {directory}; "
            f"name the pair as {record.name}+OTHER")
    return replace(read_one(path), name=f"{ident}{PAIR_SUFFIX}")


def _component(spec: str, directory: Path, text_options: TextOptions | None) -> Record:
    key = spec.strip()
    ident = normalise_id(key[: -len(PAIR_SUFFIX)]) if key.lower().endswith(PAIR_SUFFIX) else None
    if ident:
        path = _pair_file(ident, directory)
        if path is None:
            raise RecordNotFoundError(f"{key}: no file {ident}{PAIR_SUFFIX}_*.AT2 or "
                                      f"{ident}{PAIR_SUFFIX}.yaml in {directory}")
        return replace(read_one(path), name=f"{ident}{PAIR_SUFFIX}")
    return resolve_record(key, directory, text_options=text_options)


def _check_components(pair: RecordPair, warnings: list[str]) -> None:
    """Different time steps are an error naming both files; the same record twice is a note."""
    a, b = pair.first, pair.second
    files = f"files {a.path or a.name} and {b.path or b.name}"
    if a.dt_s != b.dt_s:
        raise ParameterError(f"{pair.id}: dt", (a.dt_s, b.dt_s), "the same time step for both components "
                             f"of a pair [s] ({a.name}: {a.dt_s:g} s, {b.name}: {b.dt_s:g} s; {files})")
    if a.acceleration_g.shape == b.acceleration_g.shape and np.array_equal(a.acceleration_g, b.acceleration_g):
        warnings.append(f"{pair.id}: both components are the same record ({files}): the pair is one "
                        "motion along 45 deg, sqrt(2) times the record, not two horizontal components")


def scale_pair(pair: RecordPair, scale_pga: float | None) -> RecordPair:
    """Both components by one factor: the larger component PGA becomes ``scale_pga`` [g]."""
    if scale_pga is None:
        return pair
    scale_pga = check_scale_pga(scale_pga)
    big = max(pair.first.pga_g, pair.second.pga_g)
    if not big > 0:
        raise ParameterError(f"{pair.id}: PGA", big, "a pair with a component that is not all zeros "
                             "(both components are at rest: there is no PGA to scale)")
    factor = scale_pga / big  # one factor for both: a component at rest stays at rest
    return RecordPair(pair.first.scaled_by(factor), pair.second.scaled_by(factor),
                      vertical_times(pair.vertical, factor))


def resolve_pairs(specs: Iterable[str], records_dir_: str | Path | None = None, *,
                  bidirectional: bool = False, scale_pga: float | None = None,
                  text_options: TextOptions | None = None) -> PairSet:
    """Record pairs from ``A+B`` specs and, with ``bidirectional``, from plain specs paired with
    their ``X-pair`` files. ``scale_pga`` [g] scales both components of a pair by one factor (the
    larger component PGA becomes it). Column text files (.csv, .tsv, .txt, .dat) as components
    are read with ``text_options`` (the same for both).

    Raises
    ------
    RecordNotFoundError : a component that names no record, or several; a plain spec without
        ``bidirectional``; a missing ``X-pair`` file.
    """
    directory = records_dir(records_dir_)
    out = PairSet()
    seen: set[str] = set()
    for spec in specs:
        spec = str(spec)
        if "+" in spec:
            parts = spec.split("+")
            if len(parts) != 2 or not all(p.strip() for p in parts):
                raise RecordNotFoundError(f"{spec}: a pair is two records joined by one '+' (FF-7+FF-7-pair)")
            found = [RecordPair(*(_component(p, directory, text_options) for p in parts))]
        elif bidirectional:
            rs = resolve_records([spec], directory, text_options=text_options)
            out.warnings.extend(rs.warnings)
            found = [RecordPair(r, _second_of(r, directory)) for r in rs.records]
        else:
            raise RecordNotFoundError(f"{spec}: not a pair; join two records with '+' "
                                      f"({spec}+{spec}{PAIR_SUFFIX}) or use --bidirectional")
        for pair in found:
            if pair.id in seen:
                continue
            seen.add(pair.id)
            _check_components(pair, out.warnings)
            pair = scale_pair(pair, scale_pga)
            out.pairs.append(pair)
            out.warnings.extend(pair.first.warnings + pair.second.warnings)
    return out
