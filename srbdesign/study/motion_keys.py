"""Ground-motion keys of verify jobs in batch configs (ASCE 7-16 11.4.6, 16.2.3): target-spectrum scaling
(``target_spectrum`` or ``design_spectrum``, ``scale_band``, ``scaling``, ``max_scale``,
``max_scale_error``) and column text records (``dt``, ``time_column``, ``column``, ``units``,
``skip_rows``), for one-component and pair jobs, as the ``verify`` options of the same names;
and the ``floor:`` block (:mod:`srbdesign.study.floor_block`).

Values are checked with the key table (:data:`MOTION_KEYS`); :func:`prepare_job_records` then
checks how they go together, reads the target, scales the job's records (pairs: one factor per
pair on RotD100) and turns them into floor motions, in the order of
:func:`srbdesign.design.motions.prepare_records`; every problem goes to the config's collector
with its key path.
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from srbdesign.options import OPTIONS

SCALING_KEYS = ("target_spectrum", "design_spectrum", "scale_band", "scaling", "max_scale", "max_scale_error")
TEXT_KEYS = ("dt", "time_column", "column", "units", "skip_rows")
#: keys that only mean something with a target (given without one: a problem, not ignored)
TARGET_ONLY_KEYS = ("scaling", "max_scale", "max_scale_error")


MOTION_KEYS: dict[str, Callable] = {
    **{k: OPTIONS[k].check for k in ("target_spectrum", "design_spectrum", "scale_band", "scaling",
                                     "max_scale", "max_scale_error", *TEXT_KEYS)},
}


def text_options_of(opts: dict):
    """The :class:`~srbdesign.io.text_record.TextOptions` of a job's text-record keys, or None
    (no key given: text files need ``dt`` or ``time_column``, as on the command line)."""
    from srbdesign.io.text_record import TextOptions

    given = {k: opts[k] for k in TEXT_KEYS if k in opts}
    return TextOptions(**given) if given else None


def _own(where: dict, key: str) -> bool:
    """Whether the job itself (not the defaults) gives ``key``."""
    return key in where and not where[key].startswith("defaults")


def check_text_keys(col, job, where: dict) -> None:
    """Text-record keys the job gives itself while none of its records is a column text file."""
    from srbdesign.io.pairs import RecordPair
    from srbdesign.io.text_record import TEXT_SUFFIXES

    records = [r for item in job.records
               for r in ((item.first, item.second) if isinstance(item, RecordPair) else (item,))]
    if not records or any(Path(r.path or "").suffix.lower() in TEXT_SUFFIXES for r in records):
        return
    for key in TEXT_KEYS:
        if _own(where, key) and key not in job.invalid:
            col.bad(where[key], job.options.get(key), "only with column text records (.csv, .tsv, "
                    ".txt, .dat) among the job's records")


def prepare_job_records(col, job, where: dict, base: Path, check_value: Callable) -> None:
    """A verify job's records as engineers prepare them: the text keys checked, the records
    scaled to the job's target (:func:`scale_job`), then the ``floor:`` modes applied
    (``check_value``: the config's value check)."""
    from srbdesign.io.pairs import RecordPair
    from srbdesign.study.floor_block import floor_modes

    check_text_keys(col, job, where)
    scale_job(col, job, where, base)
    if "floor" in job.options:
        modes = floor_modes(col, where["floor"], job.options["floor"], check_value)
        if modes is not None and job.records:
            from srbdesign.design.floor_records import floor_records
            from srbdesign.design.motions import floor_pairs
            from srbdesign.errors import InputError

            pairs = isinstance(job.records[0], RecordPair)
            try:
                job.records = (floor_pairs if pairs else floor_records)(job.records, modes)
            except InputError as err:  # a floor motion beyond 20 g: this job's problem, listed
                col.add(where["floor"], str(err))


def scale_job(col, job, where: dict, base: Path) -> None:
    """Scale a verify job's records (or pairs) to its target over its band: ``job.records``
    replaced, ``job.scaling`` set, the warnings added to the job's record warnings. Problems
    (a target without a band, both targets, scale_pga as well, an unreadable target file, a
    factor above max_scale with max_scale_error) go to ``col`` with their key paths."""
    from srbdesign.design.motions import PreparedPairs, prepare_pairs, prepare_records
    from srbdesign.design.spectrum_scaling import design_target, points_target
    from srbdesign.errors import InputError
    from srbdesign.io.pairs import RecordPair
    from srbdesign.io.target_spectrum import read_target_spectrum

    o = job.options
    targets = [k for k in ("target_spectrum", "design_spectrum") if k in where]
    if len(targets) == 2:
        col.add(where["design_spectrum"], "one target: give target_spectrum or design_spectrum, "
                f"not both (also {where['target_spectrum']})")
        return
    if not targets:
        for key in ("scale_band", *TARGET_ONLY_KEYS):
            if _own(where, key) and key not in job.invalid:
                col.bad(where[key], o.get(key), "only with a target spectrum (target_spectrum or "
                        "design_spectrum, and scale_band)")
        return
    key = targets[0]
    if "scale_band" not in where:
        col.add(where[key], "needs scale_band too, the period band T1:T2 [s] the scaled suite mean must match")
        return
    if "scale_pga" in where:
        col.bad(where["scale_pga"], o.get("scale_pga"), f"no scale_pga with target-spectrum scaling "
                f"({where[key]}): choose one")
        return
    if any(k in job.invalid for k in (*SCALING_KEYS, "records")) or not job.records:
        return
    try:
        if key == "design_spectrum":
            target = design_target(*o[key])
        else:
            path = Path(o[key])
            target = points_target(read_target_spectrum(path if path.is_absolute() else base / path))
    except InputError as err:
        col.add(where[key], str(err))
        return
    pairs = isinstance(job.records[0], RecordPair)
    try:
        prepared = (prepare_pairs if pairs else prepare_records)(
            job.records, target=target, band=o["scale_band"],
            method=o.get("scaling", OPTIONS["scaling"].default),
            max_scale=o.get("max_scale", OPTIONS["max_scale"].default),
            max_scale_error=bool(o.get("max_scale_error", False)))
    except InputError as err:
        col.add(where.get("max_scale_error", where[key]), str(err))
        return
    job.records = list(prepared.pairs if isinstance(prepared, PreparedPairs) else prepared.records)
    job.scaling = prepared.scaling
    job.record_warnings = list(job.record_warnings) + list(prepared.warnings)
