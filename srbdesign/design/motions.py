"""Records as engineers prepare them before a verification: the ground records
scaled to a target spectrum over a band, then, for equipment on a floor, turned into floor
motions. One function for the library, the CLI and batch configs.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any, Sequence

from srbdesign.core.floor import Mode
from srbdesign.design.floor_records import floor_records, parse_modes
from srbdesign.design.spectrum_scaling import MAX_SCALE, SuiteScaling, TargetSpectrum, scale_pairs, scale_records
from srbdesign.errors import InputError, ParameterError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.options import OPTIONS, check_option


@dataclass(frozen=True)
class PreparedRecords:
    """The records to verify, the scaling applied (None: not scaled to a target), warnings."""

    records: tuple[Record, ...]
    scaling: SuiteScaling | None
    warnings: tuple[str, ...]


def prepare_records(records: Sequence[Record], *, target: TargetSpectrum | None = None,
                    band: tuple[float, float] | None = None,
                    method: str = OPTIONS["scaling"].default, max_scale: float = MAX_SCALE,
                    max_scale_error: bool = False, modes: Sequence[Mode] | None = None) -> PreparedRecords:
    """Scale ``records`` to ``target`` over ``band`` [s] (both or neither), then apply the
    building ``modes`` (floor motions). Scaling is of the ground records: the target is a
    ground (design) spectrum; the floor records keep their ground record's factor."""
    records = records_given(records)
    target, band, method, max_scale, max_scale_error = _scaling_checked(target, band, method, max_scale,
                                                                        max_scale_error)
    modes = modes_given(modes)
    no_vertical_floor(modes, records)
    scaling = None
    out = list(records)
    if target is not None:
        scaling = scale_records(out, target, band, method=method, max_scale=max_scale,
                                max_scale_error=max_scale_error)
        out = scaling.apply(out)
    if modes:
        out = floor_records(out, modes)
    return PreparedRecords(tuple(out), scaling, () if scaling is None else scaling.warnings)


@dataclass(frozen=True)
class PreparedPairs:
    """The record pairs to verify, the scaling applied (None: not scaled to a target), warnings."""

    pairs: tuple[RecordPair, ...]
    scaling: SuiteScaling | None
    warnings: tuple[str, ...]


def prepare_pairs(pairs: Sequence[RecordPair], *, target: TargetSpectrum | None = None,
                  band: tuple[float, float] | None = None,
                  method: str = OPTIONS["scaling"].default, max_scale: float = MAX_SCALE,
                  max_scale_error: bool = False, modes: Sequence[Mode] | None = None) -> PreparedPairs:
    """Scale horizontal ``pairs`` to ``target`` over ``band`` [s] (both or neither): one factor
    per pair on its RotD100 spectrum, both components times it; then apply the building
    ``modes`` to both components (floor motions, each component through the same modes)."""
    pairs = records_given(pairs, RecordPair, "pairs", "record pairs (srbdesign.resolve_pairs)")
    target, band, method, max_scale, max_scale_error = _scaling_checked(target, band, method, max_scale,
                                                                        max_scale_error)
    modes = modes_given(modes)
    no_vertical_floor(modes, pairs)
    scaling = None
    out = list(pairs)
    if target is not None:
        scaling = scale_pairs({p.id: (p.first, p.second) for p in pairs}, target, band, method=method,
                              max_scale=max_scale, max_scale_error=max_scale_error)
        out = scaling.apply_pairs(out)
    if modes:
        out = floor_pairs(out, modes)
    return PreparedPairs(tuple(out), scaling, () if scaling is None else scaling.warnings)


def no_vertical_floor(modes: Sequence[Mode], motions: Sequence) -> None:
    """Floor motions of a record with a vertical component are refused: srbdesign has no vertical
    floor mode (the building's vertical response would change ``g_eff`` at the floor)."""
    if modes and any(m.vertical is not None for m in motions):
        raise InputError("--modes: floor motions with a vertical component are out of scope (srbdesign "
                         "has no vertical floor mode: the building's vertical response to z_g'' is not "
                         "modelled); verify the floor motions without --vertical, or the ground motions "
                         "with it")


def floor_pairs(pairs: Sequence[RecordPair], modes: Sequence[Mode]) -> list[RecordPair]:
    """Both components of each pair as floor motions of the building ``modes``."""
    return [RecordPair(*floor_records([p.first, p.second], modes)) for p in pairs]


def _both_or_neither(target: TargetSpectrum | None, band: tuple[float, float] | None) -> None:
    if (target is None) != (band is None):
        raise InputError("target-spectrum scaling needs both a target (--target-spectrum or "
                         "--design-spectrum) and a period band (--scale-band T1:T2)")


def records_given(records, kind: type | tuple[type, ...] = Record, name: str = "records",
                  expected: str = "Records (srbdesign.read_record)") -> list:
    """``records`` as a list of ``kind`` (one alone is a list of one: a record ID is never
    taken letter by letter); anything else refused, naming the keyword ``name``."""
    if isinstance(records, kind):
        return [records]
    if isinstance(records, (str, bytes, dict)) or not hasattr(records, "__iter__"):
        raise ParameterError(name, records, f"a list of {expected}")
    out = list(records)
    bad = [r for r in out if not isinstance(r, kind)]
    if bad:
        raise ParameterError(name, bad[0], f"a list of {expected}")
    return out


def _scaling_checked(target, band, method, max_scale, max_scale_error):
    """The target-spectrum scaling arguments, each checked by its option (``scale_band``,
    ``scaling``, ``max_scale``, ``max_scale_error``): both target and band, or neither."""
    if target is not None and not isinstance(target, TargetSpectrum):
        raise ParameterError("target", target, "a TargetSpectrum (srbdesign.design_target, "
                             "srbdesign.points_target) or None")
    band = check_option("scale_band", band)
    _both_or_neither(target, band)
    return (target, band, check_option("scaling", method), check_option("max_scale", max_scale),
            check_option("max_scale_error", max_scale_error))


def modes_given(modes) -> tuple[Mode, ...]:
    """Building ``modes`` as Modes: Modes, ``(period, damping[, participation])`` tuples or the
    ``--modes`` text ``"T1:Z1:G1,..."``, each value checked by its option (``floor_period``,
    ``floor_damping``, ``floor_participation``); None or empty: no modes."""
    if modes is None or isinstance(modes, Mode):
        return () if modes is None else (modes,)
    if isinstance(modes, str):
        return parse_modes(modes, "modes")
    if not hasattr(modes, "__iter__") or isinstance(modes, dict):
        raise ParameterError("modes", modes, MODES_EXPECTED)
    out = []
    for k, mode in enumerate(modes, start=1):
        if isinstance(mode, Mode):
            out.append(mode)
            continue
        if not isinstance(mode, (tuple, list)) or len(mode) not in (2, 3):
            raise ParameterError(f"modes (mode {k})", mode, MODES_EXPECTED)
        names = ("floor_period", "floor_damping", "floor_participation")
        values = [check_option(o, v, f"modes (mode {k}) {o.split('_')[1]}") for o, v in zip(names, mode)]
        out.append(Mode(*values))
    return tuple(out)


MODES_EXPECTED = ("building modes: Modes, (period [s], damping [-], participation [-]) tuples, "
                  "or the text T1:Z1:G1,T2:Z2:G2")


def record_specs(records: Any) -> list:
    """The ``records`` of :func:`verify` as a list (:func:`srbdesign.design.motions.records_given`):
    one ID, path, Record or RecordPair alone is a list of one (a text is never taken letter by
    letter); each item an ID, a path, ``A+B``, a Record or a RecordPair."""
    out = records_given(records, (str, Path, Record, RecordPair), "records",
                        "record IDs (FF-7), pairs (FF-7+FF-7-pair), sets, paths, globs, Records or "
                        "RecordPairs")
    if not out:
        raise ParameterError("records", out, "at least one record")
    return out


def resolve_motions(records, records_dir: str | Path | None = None, *, bidirectional: bool = False,
                    scale_pga: float | None = None, text_options=None,
                    text_flags: Sequence[str] = (), vertical: bool = False,
                    vertical_scale: float | None = None) -> tuple[list, list[str], list[str]]:
    """(motions, warnings, missing IDs) of record specs, Records and RecordPairs: specs with a
    ``+`` (or all of them, with ``bidirectional``) are pairs; ``scale_pga`` [g] scales each
    record (a pair by one factor: its larger component to it). A spec ``H^V`` (``A+B^V``) takes
    the vertical ``V``; ``vertical``: every other motion its ``X-up`` file
    (:mod:`srbdesign.io.vertical`), scaled as its horizontal or by ``vertical_scale`` [-]."""
    if isinstance(records, (str, Record, RecordPair)):
        records = [records]
    vertical = bool(vertical) if vertical is None else vertical
    if not isinstance(vertical, bool):  # verify's --vertical is a switch (analyze record's names a FILE)
        raise ParameterError("vertical", vertical, "true or false (each record X takes its X-up file); "
                             "name one record's vertical file as HORIZONTAL^FILE", option="vertical")
    vertical_scale = check_option("vertical_scale", vertical_scale)
    from srbdesign.io.vertical import VERTICAL_SEP

    explicit = any(VERTICAL_SEP in str(r) for r in records if not isinstance(r, (Record, RecordPair)))
    if not (vertical or explicit):
        if vertical_scale is not None:
            raise InputError("--vertical-scale: applies to a vertical component (--vertical, or a record "
                             "named HORIZONTAL^VERTICAL); none given")
        return _horizontal_motions(records, records_dir, bidirectional, scale_pga, text_options, text_flags)
    return _with_verticals(records, records_dir, bidirectional, scale_pga, text_options, text_flags,
                           vertical, vertical_scale)


def _with_verticals(records, records_dir, bidirectional, scale_pga, text_options, text_flags, vertical,
                    vertical_scale) -> tuple[list, list[str], list[str]]:
    """:func:`resolve_motions` with vertical components: each ``H^V`` spec resolved alone (one
    record or pair) and given its ``V``; with ``vertical`` every other motion its ``X-up``."""
    from srbdesign.errors import RecordNotFoundError
    from srbdesign.io.lookup import SET_SPECS
    from srbdesign.io.lookup import records_dir as directory_of
    from srbdesign.io.vertical import own_vertical, read_vertical, split_spec, with_vertical

    directory = directory_of(records_dir)
    motions: list[Any] = []
    notes: list[str] = []
    missing: list[str] = []
    batch: list[Any] = []  # specs and Record/RecordPair objects
    skipped: list[Any] = []

    def flush(mark=None) -> None:
        if batch:
            found = _horizontal_motions(list(batch), records_dir, bidirectional, scale_pga, text_options, ())
            motions.extend((m, mark) for m in found[0])
            notes.extend(found[1])
            missing.extend(found[2])
            batch.clear()

    for spec in records:
        if isinstance(spec, (Record, RecordPair)):
            batch.append(spec)
            continue
        h, v = split_spec(str(spec))
        if v is None and vertical and h.strip().lower() in SET_SPECS:
            flush()  # a set runs the records that have a vertical, as it runs those that are there
            batch.append(spec)
            flush(_FROM_SET)
            continue
        if v is None:
            batch.append(spec)
            continue
        flush()
        found, more, _ = _horizontal_motions([h], records_dir, bidirectional, scale_pga, text_options, ())
        if len(found) != 1:
            raise InputError(f"{spec}: {h} names {len(found)} motions; a vertical ({v}) goes with one record "
                             "or one pair")
        motions.append((found[0], v))
        notes.extend(more)
    flush()
    out = []
    for motion, v in motions:
        if v is None and not vertical:
            out.append(motion)
            continue
        has = motion.vertical is not None
        if has and v is None:
            out.append(motion)  # a Record / RecordPair given with its vertical keeps it
            continue
        try:
            up, up_notes = read_vertical(v, directory) if isinstance(v, str) else own_vertical(motion, directory)
        except RecordNotFoundError:
            if v is not _FROM_SET:
                raise
            skipped.append(motion.id if isinstance(motion, RecordPair) else motion.name)
            continue
        motion, pad_notes = with_vertical(motion, up, vertical_scale)
        out.append(motion)
        notes.extend(up_notes + pad_notes)
    if skipped:
        notes.append(f"--vertical: {len(skipped)} record(s) of a set have no vertical component (X-up_*.AT2) in "
                     f"{directory} or {directory.parent / 'vertical'}: left out of the suite, listed as missing: "
                     + ", ".join(skipped))
        missing.extend(skipped)
    components = [c for m in out for c in ((m.first, m.second) if isinstance(m, RecordPair) else (m,))]
    if text_flags and not any(c.metadata.get("format") == "text" for c in components):
        raise InputError(f"{', '.join(text_flags)}: {'applies' if len(text_flags) == 1 else 'apply'} to "
                         "column text records only (.csv, .tsv, .txt, .dat); none given")
    return out, notes, missing


#: the mark of motions from a set (``far-field``, ...): one without a vertical is left out, not an error
_FROM_SET = object()


def _horizontal_motions(records, records_dir, bidirectional, scale_pga, text_options,
                        text_flags) -> tuple[list, list[str], list[str]]:
    from srbdesign.io.lookup import resolve_records
    from srbdesign.io.pairs import resolve_pairs, scale_pair

    specs = [str(r) for r in records if not isinstance(r, (Record, RecordPair))]
    given = [r for r in records if isinstance(r, (Record, RecordPair))]
    if scale_pga is not None:
        given = [scale_pair(r, scale_pga) if isinstance(r, RecordPair) else r.scaled_to_pga(scale_pga)
                 for r in given]
    motions, notes, missing = list(given), [], []
    if specs and (bidirectional or any("+" in s for s in specs)):
        pairs = resolve_pairs(specs, records_dir, bidirectional=bidirectional, scale_pga=scale_pga,
                              text_options=text_options)
        motions += pairs.pairs
        notes += pairs.warnings
    elif specs:
        found = resolve_records(specs, records_dir, scale_pga=scale_pga, text_options=text_options)
        motions += found.records
        notes += found.warnings
        missing = list(found.missing)
    components = [c for m in motions for c in ((m.first, m.second) if isinstance(m, RecordPair) else (m,))]
    if text_flags and not any(c.metadata.get("format") == "text" for c in components):
        raise InputError(f"{', '.join(text_flags)}: {'applies' if len(text_flags) == 1 else 'apply'} to "
                         "column text records only (.csv, .tsv, .txt, .dat); none given")
    return motions, notes, missing
