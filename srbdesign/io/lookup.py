"""Finding records: any record file by its format, catalog IDs in a records directory, sets
(``far-field``, ``near-fault``, ``all``), paths and globs.

Messages about missing files name each record's own source (:mod:`srbdesign.io.catalog`).

The readers (and numpy) are imported where a record is read, not with this module: finding
files (``records list``) needs neither (docs/performance.md).
"""

from __future__ import annotations

import glob
import os
import re
from pathlib import Path
from typing import TYPE_CHECKING, Iterable

from srbdesign.errors import InputError, RecordFormatError, RecordNotFoundError
from srbdesign.io.catalog import (
    CatalogEntry,
    attach_catalog,
    catalog_by_id,
    catalog_id_of,
    ids_summary,
    load_catalog,
    normalise_id,
)
from srbdesign.options import MAX_ACCEL_G

if TYPE_CHECKING:
    from srbdesign.io.record import Record, RecordSet
    from srbdesign.io.text_record import TextOptions

SET_SPECS = ("far-field", "near-fault", "all")
#: the suffixes of the text reader (:data:`srbdesign.io.text_record.TEXT_SUFFIXES`), repeated so
#: that finding files loads no reader; tests/cli/test_startup.py holds the two equal
TEXT_SUFFIXES = (".csv", ".tsv", ".txt", ".dat")
RECORD_SUFFIXES = (".at2", ".yaml", ".yml", *TEXT_SUFFIXES)


def read_record_file(path: Path, text_options: TextOptions | None = None) -> Record:
    """An AT2, YAML or column text record (.csv, .tsv, .txt, .dat, read with ``text_options``),
    by suffix, then by content (no catalog look-up); a text-suffixed PEER file is read as AT2.
    Every reader's record is held to the accelerations the core accepts (at most 20 g), so that
    ``records convert`` writes no file that every consumer then refuses."""
    return checked_accelerations(_read_record_file(path, text_options), path)


def checked_accelerations(record: Record, path: Path) -> Record:
    """``record`` if its accelerations are at most :data:`~srbdesign.options.MAX_ACCEL_G`, else a
    RecordFormatError naming the file, the sample and its time."""
    import numpy as np

    a = np.abs(record.acceleration_g)
    i = int(np.argmax(a))
    if a[i] > MAX_ACCEL_G:
        raise RecordFormatError(path, f"sample {i} (t = {i * record.dt_s:g} s) is {record.acceleration_g[i]:.6g} g: "
                                f"expected accelerations of at most {MAX_ACCEL_G:g} g, beyond any recorded "
                                "ground motion (check the units of the file: --units / units:)")
    return record


def _read_record_file(path: Path, text_options: TextOptions | None = None) -> Record:
    from srbdesign.io.at2 import read_at2
    from srbdesign.io.record import read_text, show_found, split_lines
    from srbdesign.io.text_record import read_text_as_record
    from srbdesign.io.yaml_record import YAML_KEYS, read_yaml_record

    suffix = path.suffix.lower()
    if suffix in TEXT_SUFFIXES and text_options is not None and (
            text_options.dt is not None or text_options.time_column is not None):
        first = next((ln for ln in split_lines(read_text(path)) if ln.strip()), "")
        return read_at2(path) if "PEER" in first.upper() else read_text_as_record(path, text_options)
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
    text = read_text(path)
    first = next((ln for ln in split_lines(text) if ln.strip()), "")
    if "PEER" in first.upper():
        return read_at2(path)
    if re.match(rf"^\s*({'|'.join(YAML_KEYS)})\s*:", text, re.MULTILINE):
        return read_yaml_record(path)
    raise RecordFormatError(
        path,
        f"unknown record format: expected a PEER .AT2 file or a YAML record (.yaml), "
        f"found {show_found(first)}"
        + ("; a column text record needs --dt [s] or --time-column N" if suffix in TEXT_SUFFIXES else ""),
        1,
    )


def read_record(path: str | Path, text_options: TextOptions | None = None) -> Record:
    """Read an AT2, YAML or column text record (by suffix, else by content; text files with
    ``text_options``).

    A file that stands for a catalog record (named ``FF-7_....AT2`` or with ``name: FF-7``) is
    named by its ID, gets the catalog's metadata and the PGA check against the paper's table.
    Returns a :class:`~srbdesign.io.record.Record`: ``acceleration_g`` [g], ``dt_s`` [s].
    """
    path = Path(path)
    record = read_record_file(path, text_options)
    ident = catalog_id_of(record, path)
    if ident is not None:
        record = attach_catalog(record, catalog_by_id()[ident])
    return record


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


def catalog_availability(directory: str | Path | None = None) -> list[tuple[CatalogEntry, Path | None]]:
    """Each catalog entry with its file in the records directory (None where missing)."""
    found_in = records_dir(directory)
    listing = _listing(found_in)
    return [(e, find_record_file(e, found_in, listing)) for e in load_catalog()]


def _where(directory: Path) -> str:
    return str(directory) if directory.is_dir() else f"{directory} (directory does not exist)"


def _missing_message(entry: CatalogEntry, directory: Path) -> str:
    expected = " or ".join(entry.expected_files())
    return (
        f"{entry.id} ({entry.earthquake} {entry.year}, {entry.station} {entry.component}): "
        f"no record file in {_where(directory)}; expected {expected}; {entry.download_hint(directory)}"
    )


def _by_source(entries: list[CatalogEntry]) -> list[list[CatalogEntry]]:
    groups: dict[str, list[CatalogEntry]] = {}
    for e in entries:
        groups.setdefault(e.source.name, []).append(e)
    return list(groups.values())


def download_advice(entries: list[CatalogEntry], directory: Path | str) -> str:
    """``download them from <source> and place them in <dir> as <name>``, one clause per source
    of ``entries`` (naming the IDs when there are several sources)."""
    groups = _by_source(entries)
    clauses = []
    for group in groups:
        src = group[0].source
        what = "them" if len(groups) == 1 else ", ".join(e.id for e in group)
        clauses.append(f"download {what} from {src.where()} and place them in {directory} as {src.save_as}")
    return "; ".join(clauses)


def _missing_by_source(missing: list[CatalogEntry], directory: Path) -> str:
    """``NF-2, NF-3 (download them from PEER NGA-West2, <url>, <access>, and place them in <dir>
    as <name>) and NF-26, ... (download them from ...; 'srbdesign records list' shows the names)``."""
    pieces = []
    for group in _by_source(missing):
        src = group[0].source
        pieces.append(f"{', '.join(e.id for e in group)} (download them from {src.title or src.name}, "
                      f"{src.url}, {src.access}, and place them in {directory} as {src.save_as}")
    return ") and ".join(pieces) + "; 'srbdesign records list' shows the names)"


def _resolve_set(name: str, directory: Path, listing: list[str]) -> tuple[list[Record], list[str], list[str]]:
    entries = [e for e in load_catalog() if name == "all" or e.set == name]
    found: list[Record] = []
    missing: list[CatalogEntry] = []
    for entry in entries:
        path = find_record_file(entry, directory, listing)
        if path is None:
            missing.append(entry)
            continue
        found.append(attach_catalog(read_record_file(path), entry))
    if not found:
        raise RecordNotFoundError(
            f"{name}: none of the {len(entries)} records is available in {_where(directory)}; "
            f"expected files such as {entries[0].save_as()}; {download_advice(entries, directory)} "
            "(see 'srbdesign records list' for the names)"
        )
    warnings = []
    if missing:
        warnings.append(
            f"{name}: {len(found)} of {len(entries)} records available in {directory}; "
            f"missing {_missing_by_source(missing, directory)}"
        )
    return found, [e.id for e in missing], warnings


def _resolve_path_or_glob(key: str, directory: Path, text_options: TextOptions | None) -> list[Record]:
    as_path = Path(key)
    for candidate in (as_path, directory / as_path):
        if candidate.is_file():
            return [read_record(candidate, text_options)]
        if candidate.is_dir():
            raise RecordNotFoundError(
                f"{candidate}: is a directory; name a record file, an ID or a glob "
                f"such as '{candidate}/*.AT2'"
            )
    if any(ch in key for ch in "*?["):
        matches = sorted(glob.glob(key))
        if not matches and not as_path.is_absolute():
            matches = sorted(glob.glob(str(directory / key)))
        files = [m for m in matches if Path(m).is_file() and Path(m).suffix.lower() in RECORD_SUFFIXES]
        if not files:
            raise RecordNotFoundError(
                f"{key}: no record file (.AT2, .yaml) matches, in the working directory or in "
                f"{directory}"
            )
        return [read_record(Path(m), text_options) for m in files]
    raise RecordNotFoundError(
        f"{key}: not a record ID ({ids_summary()}), a set (far-field, near-fault, all), "
        f"an existing file, or a glob matching a file (records directory: {directory})"
    )


def _resolve_one_spec(
    spec: str, directory: Path, listing: list[str], text_options: TextOptions | None = None
) -> tuple[list[Record], list[str], list[str]]:
    """One spec -> (records, missing IDs, set-level warnings)."""
    key = spec.strip()
    if key.lower() in SET_SPECS:
        return _resolve_set(key.lower(), directory, listing)
    ident = normalise_id(key)
    if ident is not None:
        entry = catalog_by_id().get(ident)
        if entry is None:
            raise RecordNotFoundError(
                f"{key}: unknown record ID; the catalog has {ids_summary()} "
                "(see 'srbdesign records list')"
            )
        path = find_record_file(entry, directory, listing)
        if path is None:
            raise RecordNotFoundError(_missing_message(entry, directory))
        return [attach_catalog(read_record_file(path), entry)], [], []
    return _resolve_path_or_glob(key, directory, text_options), [], []


def resolve_records(
    specs: Iterable[str],
    records_dir: str | Path | None = None,
    scale_pga: float | None = None,
    text_options: TextOptions | None = None,
) -> RecordSet:
    """Resolve record specs (IDs, sets ``far-field``/``near-fault``/``all``, paths, globs).

    IDs are looked up in the records directory (see :func:`records_dir`). A named ID that is
    missing, an unknown spec, or a set with nothing available raises RecordNotFoundError; a set
    runs what is available and lists the rest in ``missing``. An unreadable file raises.
    ``scale_pga`` [g] scales every record to that PGA; ``text_options`` say how column text
    files (.csv, .tsv, .txt, .dat) are read.
    """
    from srbdesign.io.record import RecordSet, check_scale_pga

    directory = _records_dir(records_dir)
    listing = _listing(directory)
    result = RecordSet()
    seen: set[str] = set()
    specs = list(specs)
    if not specs:
        raise RecordNotFoundError("no record given: name an ID, a set, a file or a glob")
    if scale_pga is not None:
        check_scale_pga(scale_pga)
    for spec in specs:
        records, missing, warnings = _resolve_one_spec(str(spec), directory, listing, text_options)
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


_records_dir = records_dir


def resolve_record(spec: str, records_dir: str | Path | None = None, scale_pga: float | None = None,
                   text_options: TextOptions | None = None) -> Record:
    """Exactly one record from an ID, a path or a glob matching one file."""
    result = resolve_records([spec], records_dir=records_dir, scale_pga=scale_pga,
                             text_options=text_options)
    if len(result.records) != 1 or result.missing:
        raise RecordNotFoundError(
            f"{spec}: names {len(result.records) + len(result.missing)} records; "
            "name one record (an ID, a file or a glob matching one file)"
        )
    return result.records[0]
