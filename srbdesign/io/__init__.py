"""Files <-> typed objects: every file format and unit conversion lives here.

- :mod:`~srbdesign.io.record`: the :class:`Record` type (acceleration [g], dt [s]) and text helpers
- :mod:`~srbdesign.io.at2`: PEER ``.AT2`` files; :mod:`~srbdesign.io.yaml_record`: YAML records
- :mod:`~srbdesign.io.catalog`: the paper's 66-record catalog (package data) and record sources
- :mod:`~srbdesign.io.lookup`: records by ID, set, path or glob in a records directory
- :mod:`~srbdesign.io.yamlio`: the one YAML loader and writer (design files, the document of a
  design, are :mod:`srbdesign.design.design_file`)
- :mod:`~srbdesign.io.files`: output files (marker, no silent overwrite)
"""

from srbdesign.exports import lazy_exports

# Public name -> the module that defines it, loaded on first use (PEP 562): importing one
# reader (``srbdesign.io.jsonio``, ``srbdesign.io.files``) loads neither numpy nor YAML.
_EXPORTS = {
    "read_at2": "srbdesign.io.at2",
    "CatalogEntry": "srbdesign.io.catalog", "Source": "srbdesign.io.catalog",
    "catalog_by_id": "srbdesign.io.catalog", "load_catalog": "srbdesign.io.catalog",
    "read_record": "srbdesign.io.lookup", "records_dir": "srbdesign.io.lookup",
    "resolve_record": "srbdesign.io.lookup", "resolve_records": "srbdesign.io.lookup",
    "Record": "srbdesign.io.record", "RecordSet": "srbdesign.io.record",
    "read_yaml_record": "srbdesign.io.yaml_record", "write_yaml_record": "srbdesign.io.yaml_record",
}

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


__getattr__, __dir__ = lazy_exports(__name__, _EXPORTS, globals())
