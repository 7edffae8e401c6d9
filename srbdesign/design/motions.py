"""Records as engineers prepare them before a verification (issue 13): the ground records
scaled to a target spectrum over a band, then, for equipment on a floor, turned into floor
motions. One function for the library, the CLI and batch configs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from srbdesign.core.floor import Mode
from srbdesign.design.floor import floor_records
from srbdesign.design.scaling import MAX_SCALE, SuiteScaling, TargetSpectrum, scale_pairs, scale_records
from srbdesign.errors import InputError
from srbdesign.io.pairs import RecordPair
from srbdesign.io.record import Record
from srbdesign.options import OPTIONS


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
    _both_or_neither(target, band)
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
    _both_or_neither(target, band)
    scaling = None
    out = list(pairs)
    if target is not None:
        scaling = scale_pairs({p.id: (p.first, p.second) for p in pairs}, target, band, method=method,
                              max_scale=max_scale, max_scale_error=max_scale_error)
        out = scaling.apply_pairs(out)
    if modes:
        out = floor_pairs(out, modes)
    return PreparedPairs(tuple(out), scaling, () if scaling is None else scaling.warnings)


def floor_pairs(pairs: Sequence[RecordPair], modes: Sequence[Mode]) -> list[RecordPair]:
    """Both components of each pair as floor motions of the building ``modes``."""
    return [RecordPair(*floor_records([p.first, p.second], modes)) for p in pairs]


def _both_or_neither(target: TargetSpectrum | None, band: tuple[float, float] | None) -> None:
    if (target is None) != (band is None):
        raise InputError("target-spectrum scaling needs both a target (--target-spectrum or "
                         "--design-spectrum) and a period band (--scale-band T1:T2)")
