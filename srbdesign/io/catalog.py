"""The paper's 66-record catalog (Tables 2 and 3), shipped as package data
(``srbdesign/data/catalog.yaml``, read with :mod:`importlib.resources`).

Each entry names its ``source``: most records are PEER NGA-West2's; the Meinong 2016 and
Hualien 2018 records (NF-26 to NF-41) come from Taiwan's Central Weather Administration
strong-motion network (TSMIP). The ``sources`` block of the file says where each source's files
are downloaded and under which name they go into a records directory.
"""

from __future__ import annotations

import functools
import math
import re
from dataclasses import dataclass, replace
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING, Any

from srbdesign.errors import ConfigError
from srbdesign.io.yamlio import parse_yaml

if TYPE_CHECKING:  # for annotations only: the catalog is read without the record reader (numpy)
    from srbdesign.io.record import Record

SETS = ("far-field", "near-fault")
#: The source of most catalog records (the name of its entry under ``sources``).
PEER_SOURCE = "PEER NGA-West2"
#: Relative PGA difference [-] above which a catalog record gets a warning.
PGA_TOLERANCE = 0.03
TABLE_OF_SET = {"far-field": 2, "near-fault": 3}
#: A catalog ID at the start of a text: ``FF-7``, ``nf-34`` (the one ID pattern of srbdesign).
ID_PATTERN = re.compile(r"^(FF|NF)-(\d+)", re.IGNORECASE)
CATALOG_RESOURCE = "data/catalog.yaml"


@dataclass(frozen=True)
class Source:
    """Where records of one source are downloaded, and the file name they take in a records
    directory (``save_as``, with ``<ID>`` for the catalog ID)."""

    name: str
    url: str
    access: str
    save_as: str
    title: str = ""

    def where(self) -> str:
        """``PEER NGA-West2 (https://ngawest2.berkeley.edu, free registration)``."""
        return f"{self.title or self.name} ({self.url}, {self.access})"


@dataclass(frozen=True)
class CatalogEntry:
    """One record of the paper's Tables 2 and 3.

    pga_g [g] and pgv_mps [m/s] are the table's values; peer_file is PEER's file name or None;
    source is the :class:`Source` the record's file comes from.
    """

    id: str
    set: str
    earthquake: str
    year: int
    station: str
    component: str
    pga_g: float
    pgv_mps: float
    source: Source
    peer_file: str | None = None

    @property
    def table(self) -> int:
        """The paper's table number (2 far-field, 3 near-fault)."""
        return TABLE_OF_SET[self.set]

    def expected_files(self) -> list[str]:
        """File names looked for in a records directory, in order."""
        names = [f"{self.id}_*.AT2", f"{self.id}.AT2", f"{self.id}.yaml"]
        if self.peer_file:
            names.append(self.peer_file)
        return names

    def save_as(self) -> str:
        """The file name this record takes in a records directory."""
        if self.peer_file:
            return f"{self.id}_{self.peer_file}"
        return self.source.save_as.replace("<ID>", self.id)

    def download_hint(self, directory: Path | str) -> str:
        """Where to download this record and under which name to place it in ``directory``."""
        return f"download from {self.source.where()} and place it in {directory} as {self.save_as()}"


def normalise_id(spec: str) -> str | None:
    """``"ff-07 "`` -> ``"FF-7"``; None when ``spec`` is not a catalog-style ID."""
    match = ID_PATTERN.fullmatch(str(spec).strip())
    if match is None:
        return None
    return f"{match.group(1).upper()}-{int(match.group(2))}"


def _read_catalog_text() -> tuple[str, str]:
    """(text, where) of the packaged catalog."""
    resource = resources.files("srbdesign").joinpath(CATALOG_RESOURCE)
    where = f"srbdesign/{CATALOG_RESOURCE}"
    try:
        return resource.read_text(encoding="utf-8"), where
    except (FileNotFoundError, OSError):
        raise ConfigError(f"record catalog {where} is missing from the installed package; "
                          "reinstall srbdesign") from None


def _parse_sources(data: Any, problems: list[str]) -> dict[str, Source]:
    rows = data.get("sources") if isinstance(data, dict) else None
    if not isinstance(rows, dict):
        problems.append("expected a top-level 'sources:' mapping")
        return {}
    out: dict[str, Source] = {}
    for name, row in rows.items():
        try:
            out[str(name)] = Source(name=str(name), url=str(row["url"]), access=str(row["access"]),
                                    save_as=str(row["save_as"]), title=str(row.get("title", "")))
        except (KeyError, TypeError) as exc:
            problems.append(f"sources.{name}: expected url, access and save_as ({exc})")
    return out


def _parse_entry(row: Any, where: str, sources: dict[str, Source], problems: list[str]) -> CatalogEntry | None:
    if not isinstance(row, dict):
        problems.append(f"{where}: expected a mapping")
        return None
    try:
        source = sources.get(str(row["source"]))
        if source is None:
            problems.append(f"{where}.source: {row['source']!r}, expected one of {', '.join(sources)}")
            return None
        entry = CatalogEntry(
            id=str(row["id"]),
            set=str(row["set"]),
            earthquake=str(row["earthquake"]),
            year=int(row["year"]),
            station=str(row["station"]),
            component=str(row["component"]),
            pga_g=float(row["pga_g"]),
            pgv_mps=float(row["pgv_mps"]),
            source=source,
            peer_file=None if row.get("peer_file") is None else str(row["peer_file"]),
        )
    except KeyError as exc:
        problems.append(f"{where}: missing key {exc.args[0]!r}")
        return None
    except (TypeError, ValueError) as exc:
        problems.append(f"{where}: {exc}")
        return None
    if entry.set not in SETS:
        problems.append(f"{where}.set: {entry.set!r}, expected far-field or near-fault")
    return entry


@functools.lru_cache(maxsize=1)
def _load_catalog_cached() -> tuple[CatalogEntry, ...]:
    text, where = _read_catalog_text()
    data, _ = parse_yaml(text, lambda message, line: ConfigError(
        f"{where}{f':{line}' if line else ''}: {message}"), packaged=True)
    problems: list[str] = []
    sources = _parse_sources(data, problems)
    rows = data.get("records") if isinstance(data, dict) else None
    if not isinstance(rows, list):
        raise ConfigError(problems + ["expected a top-level 'records:' list"], where)
    entries: list[CatalogEntry] = []
    seen: set[str] = set()
    for i, row in enumerate(rows):
        entry = _parse_entry(row, f"records[{i}]", sources, problems)
        if entry is None:
            continue
        if entry.id in seen:
            problems.append(f"records[{i}].id: duplicate {entry.id!r}")
        seen.add(entry.id)
        entries.append(entry)
    if problems:
        raise ConfigError(problems, where)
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


def ids_summary() -> str:
    """``FF-1 ... FF-25 and NF-1 ... NF-41``: the catalog's ID ranges, for messages."""
    cat = load_catalog()
    ff = [e.id for e in cat if e.set == "far-field"]
    nf = [e.id for e in cat if e.set == "near-fault"]
    return f"{ff[0]} ... {ff[-1]} and {nf[0]} ... {nf[-1]}"


def catalog_id_of(record: Record, path: Path | None) -> str | None:
    """The catalog ID a record stands for: its name, or the file-name prefix ``FF-7_``; none
    for a record derived from another (metadata ``derived_from``, e.g. a floor motion)."""
    if record.metadata.get("derived_from"):
        return None
    candidates = [record.name]
    if path is not None:
        candidates.append(path.stem)
    for text in candidates:
        match = ID_PATTERN.match(text)
        if match is None:
            continue
        rest = text[match.end():]
        if rest and rest[0] not in "_.":
            continue
        ident = f"{match.group(1).upper()}-{int(match.group(2))}"
        if ident in _catalog_by_id_cached():
            return ident
    return None


def attach_catalog(record: Record, entry: CatalogEntry) -> Record:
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
        table=f"Table {entry.table}",
        table_pga_g=entry.pga_g,
        table_pgv_mps=entry.pgv_mps,
    )
    if entry.peer_file:
        meta["peer_file"] = entry.peer_file
    meta.setdefault("source", entry.source.name)
    warnings = list(record.warnings)
    pga = record.pga_g
    if entry.pga_g:
        diff = abs(pga - entry.pga_g) / entry.pga_g
        meta["pga_diff_pct"] = 100.0 * diff
        if diff > PGA_TOLERANCE:
            warnings.append(
                f"{entry.id}: computed PGA {pga:.3f} g differs from the paper's "
                f"Table {entry.table} value {entry.pga_g:.3f} g by {100 * diff:.1f} %: "
                "this file is likely a different processing of the same record; "
                "results use the file's values"
            )
    return replace(record, name=entry.id, metadata=meta, warnings=tuple(warnings))


def record_number(record_id: str) -> tuple:
    """Sort key of a record by its number in Tables 2 and 3 (FF before NF, then No.)."""
    head, _, tail = record_id.partition("-")
    try:
        return (head, int(tail))
    except ValueError:
        return (head, math.inf)
