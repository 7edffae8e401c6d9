"""Records of batch-config jobs: each (directory, spec) resolved once; relative records
directories against the config's folder; ``on_missing: skip`` for catalog IDs without a file."""

from __future__ import annotations

from pathlib import Path

from srbdesign.io.catalog import normalise_id
from srbdesign.study.motion_keys import text_options_of

#: Keys of verify jobs that need record pairs.
PAIR_ONLY_KEYS = ("angle", "angles", "y")


def is_pair_job(opts: dict) -> bool:
    """A verify job on record pairs: ``bidirectional: true`` or a record ``A+B``."""
    return bool(opts.get("bidirectional")) or any("+" in str(spec) for spec in opts.get("records", ()))


def check_pair_keys(col, where: dict, opts: dict, pairs: bool) -> None:
    """Report keys that need pairs (``pairs`` False), and both ``angle`` and ``angles`` (pairs)."""
    if not pairs:
        for key in PAIR_ONLY_KEYS:
            if key in opts:
                col.bad(where[key], opts[key], "only with record pairs (records: [A+B] or bidirectional: true)")
        return
    if "angle" in opts and "angles" in opts:
        col.bad(where["angles"], opts["angles"], "either angle or angles, not both")


class RecordResolver:
    """Resolve record specs once per (directory, spec); relative directories against the config's folder."""

    def __init__(self, base: Path, override: str | Path | None):
        self.base = base
        self.override = override
        self._cache: dict = {}

    def directory(self, opts: dict) -> Path:
        from srbdesign.io.lookup import records_dir

        if self.override is not None:
            return Path(self.override)
        rd = opts.get("records_dir")
        if rd is not None:
            rp = Path(rd)
            return rp if rp.is_absolute() else self.base / rp
        return records_dir(None)

    def resolve(self, col, path: str, specs: list[str], opts: dict, on_missing: str):
        """(records, missing IDs, warnings), or None after adding problems."""
        from srbdesign.errors import InputError
        from srbdesign.io.catalog import catalog_by_id
        from srbdesign.io.lookup import resolve_records

        directory = self.directory(opts)
        texts = text_options_of(opts)
        records, missing, warnings, ok = [], [], [], True
        seen = set()
        for spec in specs:
            key = (str(directory), spec, texts)
            if key not in self._cache:
                try:
                    self._cache[key] = resolve_records([spec], directory, text_options=texts)
                except InputError as err:
                    self._cache[key] = err
            res = self._cache[key]
            if isinstance(res, Exception):
                ident = normalise_id(spec)
                if on_missing == "skip" and ident is not None and ident in catalog_by_id():
                    missing.append(ident)
                    continue
                col.add(path, str(res))
                ok = False
                continue
            for m in res.missing:
                if m not in missing:
                    missing.append(m)
            warnings.extend(res.warnings)
            for rec in res.records:
                k = rec.path or rec.name
                if k not in seen:
                    seen.add(k)
                    records.append(rec)
        if not ok:
            return None
        scale = opts.get("scale_pga")
        if scale is not None:
            try:
                records = [r.scaled_to_pga(scale) for r in records]
            except InputError as err:  # an all-zero record: named, with the key path
                col.add(path, str(err))
                return None
        present = {r.name for r in records}
        return records, [m for m in missing if m not in present], warnings

    def resolve_pairs(self, col, path: str, specs: list[str], opts: dict, on_missing: str = "error"):
        """(record pairs, missing specs, warnings) of ``A+B`` specs (and, with ``bidirectional``,
        plain specs paired with their ``X-pair`` files), or None after adding the problem. With
        ``on_missing: skip`` a pair one of whose files is missing is listed, not an error."""
        from srbdesign.errors import InputError, RecordNotFoundError
        from srbdesign.io.pairs import RecordPair, resolve_pairs

        def found_of(some):
            return resolve_pairs(some, self.directory(opts), bidirectional=bool(opts.get("bidirectional")),
                                 scale_pga=opts.get("scale_pga"), text_options=text_options_of(opts))

        pairs: list[RecordPair] = []
        missing: list[str] = []
        warnings: list[str] = []
        for group in ([s] for s in specs) if on_missing == "skip" else [specs]:
            try:
                found = found_of(group)
            except RecordNotFoundError as err:
                if on_missing != "skip":
                    col.add(path, str(err))
                    return None
                missing.append(str(group[0]))
                warnings.append(f"skipped (on_missing: skip): {err}")
                continue
            except InputError as err:
                col.add(path, str(err))
                return None
            pairs += [p for p in found.pairs if p.id not in {q.id for q in pairs}]
            warnings += found.warnings
        return pairs, missing, warnings
