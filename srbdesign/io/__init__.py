"""File readers: every file format and unit conversion lives here (records, configs)."""

from srbdesign.io.records import (
    CatalogEntry,
    Record,
    RecordSet,
    catalog_by_id,
    load_catalog,
    read_at2,
    read_record,
    read_yaml_record,
    records_dir,
    resolve_record,
    resolve_records,
)

__all__ = [
    "CatalogEntry",
    "Record",
    "RecordSet",
    "catalog_by_id",
    "load_catalog",
    "read_at2",
    "read_record",
    "read_yaml_record",
    "records_dir",
    "resolve_record",
    "resolve_records",
]
