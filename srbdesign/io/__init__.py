"""Files <-> typed objects: every file format and unit conversion lives here.

- :mod:`~srbdesign.io.record`: the :class:`Record` type (acceleration [g], dt [s]) and text helpers
- :mod:`~srbdesign.io.at2`: PEER ``.AT2`` files; :mod:`~srbdesign.io.yaml_record`: YAML records
- :mod:`~srbdesign.io.catalog`: the paper's 66-record catalog (package data) and record sources
- :mod:`~srbdesign.io.lookup`: records by ID, set, path or glob in a records directory
- :mod:`~srbdesign.io.yamlio`: the one YAML loader; :mod:`~srbdesign.io.design`: design files
- :mod:`~srbdesign.io.files`: output files (marker, no silent overwrite)
"""

from srbdesign.io.at2 import read_at2
from srbdesign.io.catalog import CatalogEntry, Source, catalog_by_id, load_catalog
from srbdesign.io.lookup import read_record, records_dir, resolve_record, resolve_records
from srbdesign.io.record import Record, RecordSet
from srbdesign.io.yaml_record import read_yaml_record, write_yaml_record

__all__ = [
    "CatalogEntry",
    "Record",
    "RecordSet",
    "Source",
    "catalog_by_id",
    "load_catalog",
    "read_at2",
    "read_record",
    "read_yaml_record",
    "records_dir",
    "resolve_record",
    "resolve_records",
    "write_yaml_record",
]
