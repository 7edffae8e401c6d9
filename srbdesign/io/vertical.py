"""Vertical ground motion beside one or two horizontals (docs/vertical.md).

- ``X-up`` files: a record ID ``X`` (or a pair ``X+Y``) takes ``X-up_*.AT2`` (``X+Y-up_*.AT2``
  for the station's pair, ``X-up.AT2`` / ``X-up.yaml``) from the records directory, else from
  the ``vertical`` folder beside it (the layout of ``shared/records``: ``peer/``, ``pairs/``,
  ``vertical/``);
- explicit: ``H^V`` or ``A+B^V``: the horizontal(s) ``H`` / ``A+B`` with the vertical ``V``, a
  file or an ``X-up`` name;
- orientation: up positive. A component labelled ``DWN`` (line 2 of a PEER file, or its name:
  positive down, as PEER distributes FF-2 and NF-1) is turned to up positive, with a note;
- samples: the vertical shares the horizontal's time step (else an error naming both files);
  components of different length are padded with zeros to the longest (the ground at rest
  after its record ends), with a note.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from srbdesign.errors import InputError, RecordNotFoundError
from srbdesign.io.catalog import normalise_id
from srbdesign.io.lookup import read_record_file
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record

VERTICAL_SUFFIX = "-up"
#: separates the horizontal(s) from the vertical in a record spec: ``FF-7^FF-7-up.AT2``
VERTICAL_SEP = "^"
#: the folder of vertical files beside the records directory (``shared/records/vertical``)
VERTICAL_DIR = "vertical"
#: labels of a component recorded positive down (PEER's ``DWN``)
DOWN_LABELS = ("DWN", "DOWN")


def vertical_dirs(directory: Path) -> list[Path]:
    """Where ``X-up`` files are looked up: the records directory, then ``../vertical`` beside it."""
    out = [directory, directory.parent / VERTICAL_DIR]
    return [d for i, d in enumerate(out) if d not in out[:i]]


def _names(directory: Path) -> list[str]:
    try:
        return sorted(p.name for p in directory.iterdir() if p.is_file())
    except OSError:
        return []


def find_vertical_file(ident: str, directory: Path) -> Path | None:
    """``<ID>-up_*.AT2`` (or ``<ID>+<other>-up_*``, ``<other>+<ID>-up_*``: one file for the two
    horizontals of a station), ``<ID>-up.AT2``, ``<ID>-up.yaml`` in the directories of
    :func:`vertical_dirs`; None if none. Several in one directory are an error."""
    ident = ident.lower()
    for d in vertical_dirs(directory):
        hits = []
        for n in _names(d):
            low = n.lower()
            stem, sep, _ = low.partition(VERTICAL_SUFFIX + "_")
            if sep and low.endswith(".at2") and ident in stem.split("+"):
                hits.append(n)
            elif low in (f"{ident}{VERTICAL_SUFFIX}.at2", f"{ident}{VERTICAL_SUFFIX}.yaml",
                         f"{ident}{VERTICAL_SUFFIX}.yml"):
                hits.append(n)
        if len(hits) > 1:
            raise RecordNotFoundError(f"{d}: several files match {ident.upper()}{VERTICAL_SUFFIX} "
                                      f"({', '.join(hits)}); keep one")
        if hits:
            return d / hits[0]
    return None


def _where(directory: Path) -> str:
    return " or ".join(f"{d}" + ("" if d.is_dir() else " (does not exist)") for d in vertical_dirs(directory))


def read_vertical(spec: str | Path, directory: Path, name: str | None = None) -> tuple[Record, list[str]]:
    """The vertical named ``spec`` (a file, or ``X-up`` looked up by :func:`find_vertical_file`),
    up positive: ``(record, notes)``."""
    key = str(spec).strip()
    path = None
    if key.lower().endswith(VERTICAL_SUFFIX) and normalise_id(key[: -len(VERTICAL_SUFFIX)]):
        ident = normalise_id(key[: -len(VERTICAL_SUFFIX)]) or key
        path = find_vertical_file(ident, directory)
        if path is None:
            raise RecordNotFoundError(f"{key}: no vertical file {ident}{VERTICAL_SUFFIX}_*.AT2 (or "
                                      f"{ident}{VERTICAL_SUFFIX}.yaml) in {_where(directory)}")
        name = name or f"{ident}{VERTICAL_SUFFIX}"
    else:
        for candidate in (Path(key), directory / key, *(d / key for d in vertical_dirs(directory))):
            if candidate.is_file():
                path = candidate
                break
        if path is None:
            raise RecordNotFoundError(f"{key}: no vertical record file (a path, or X-up looked up in "
                                      f"{_where(directory)})")
    return up_positive(read_record_file(path), name)


def up_positive(record: Record, name: str | None = None) -> tuple[Record, list[str]]:
    """``record`` as a vertical, up positive (a ``DWN`` component negated, with a note)."""
    comp = str(record.metadata.get("component", "")).strip().upper()
    stem = Path(record.path).stem.upper() if record.path else record.name.upper()
    name = name or record.name
    notes = []
    meta = {**record.metadata, "vertical_label": comp or None}
    accel = record.acceleration_g
    if comp in DOWN_LABELS or (not comp and stem.endswith(DOWN_LABELS)):
        accel = -accel
        meta["turned_up_positive"] = True
        notes.append(f"{name}: the vertical is labelled {comp or 'DWN'} (positive down, as PEER "
                     f"distributes it; {record.path or record.name}): turned to up positive")
    return replace(record, name=name, acceleration_g=accel, metadata=meta, warnings=()), notes


def _padded(record: Record, n: int) -> Record:
    if record.npts >= n:
        return record
    return replace(record, acceleration_g=np.concatenate([record.acceleration_g, np.zeros(n - record.npts)]),
                   vertical=None if record.vertical is None else _padded(record.vertical, n))


def _check_dt(horizontal: Record, vertical: Record) -> None:
    if horizontal.dt_s != vertical.dt_s:
        raise InputError(
            f"{vertical.path or vertical.name}: dt = {vertical.dt_s:g} s; expected the time step of the "
            f"horizontal {horizontal.name} ({horizontal.path or 'given'}), dt = {horizontal.dt_s:g} s: a "
            "vertical component is sampled with its horizontals (resample one of them)")


def _pad_notes(owner: str, parts: list[Record]) -> list[str]:
    n = max(r.npts for r in parts)
    return [f"{owner}: {r.name} has {r.npts} samples, the longest component {n}: {r.name} padded with "
            f"{n - r.npts} zeros to {n} samples (the ground at rest after its record ends)"
            for r in parts if r.npts < n]


def _scaled_as(vertical: Record, horizontal: Record, scale: float | None) -> Record:
    """The vertical with the horizontal's scale factor so far, or its own ``scale`` (fixed)."""
    if scale is not None:
        out = vertical.scaled_by(scale)
        return replace(out, metadata={**out.metadata, "scale_fixed": True})
    factor = float(horizontal.metadata.get("scale_factor", 1.0))
    return vertical if factor == 1.0 else vertical.scaled_by(factor)


def with_vertical(motion: Record | RecordPair, vertical: Record, scale: float | None = None
                  ) -> tuple[Record | RecordPair, list[str]]:
    """``motion`` (a record or a pair) with ``vertical`` (up positive) on its samples: the same
    time step (else InputError naming the files), the shorter components padded with zeros (a
    note each); the vertical scaled by the horizontal's factor so far, or by ``scale`` [-]
    (``--vertical-scale``: its own factor, kept when the horizontal is scaled again)."""
    first = motion.first if isinstance(motion, RecordPair) else motion
    _check_dt(first, vertical)
    vertical = _scaled_as(vertical, first, scale)
    if isinstance(motion, RecordPair):
        _check_dt(motion.second, vertical)
        parts = [motion.first, motion.second, vertical]
        notes = _pad_notes(motion.id, parts)
        n = max(r.npts for r in parts)
        return RecordPair(_padded(motion.first, n), _padded(motion.second, n), _padded(vertical, n)), notes
    parts = [motion, vertical]
    notes = _pad_notes(motion.name, parts)
    n = max(r.npts for r in parts)
    return replace(_padded(motion, n), vertical=_padded(vertical, n)), notes


def own_vertical(motion: Record | RecordPair, directory: Path) -> tuple[Record, list[str]]:
    """The ``X-up`` vertical of a record ``X`` or a pair whose first component is ``X``."""
    first = motion.first if isinstance(motion, RecordPair) else motion
    ident = normalise_id(first.name)
    path = None if ident is None else find_vertical_file(ident, directory)
    if path is None:
        raise RecordNotFoundError(
            f"{first.name}: --vertical found no vertical component {first.name}{VERTICAL_SUFFIX}_*.AT2 "
            f"(or {first.name}{VERTICAL_SUFFIX}.yaml) in {_where(directory)}; name it explicitly as "
            f"{motion.id if isinstance(motion, RecordPair) else first.name}{VERTICAL_SEP}FILE, or verify "
            "this record without --vertical")
    return up_positive(read_record_file(path), f"{ident}{VERTICAL_SUFFIX}")


def split_spec(spec: str) -> tuple[str, str | None]:
    """``H^V`` -> ``("H", "V")``; a spec without ``^`` -> ``(spec, None)``."""
    h, sep, v = str(spec).partition(VERTICAL_SEP)
    if not sep:
        return str(spec), None
    if not h.strip() or not v.strip() or VERTICAL_SEP in v:
        raise RecordNotFoundError(f"{spec}: a vertical is named as HORIZONTAL{VERTICAL_SEP}VERTICAL "
                                  f"(FF-7{VERTICAL_SEP}FF-7-up, or FF-7+FF-7-pair{VERTICAL_SEP}file.AT2)")
    return h.strip(), v.strip()


def attach_own_verticals(motions, directory: Path, scale: float | None = None) -> tuple[list, list[str]]:
    """Every motion (records or pairs) with its own ``X-up`` vertical (:func:`own_vertical`),
    scaled as its horizontal or by ``scale`` [-]: ``(motions, notes)`` (batch ``vertical: true``)."""
    out, notes = [], []
    for motion in motions:
        up, more = own_vertical(motion, directory)
        motion, pad = with_vertical(motion, up, scale)
        out.append(motion)
        notes += more + pad
    return out, notes
