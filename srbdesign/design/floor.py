"""Floor motions as records (issue 13): equipment isolated on an upper floor sees the floor's
absolute acceleration ``a_g + sum_i G_i x_i''`` (:func:`srbdesign.core.floor.floor_motion`), not
the ground's. A floor record has the ground record's time step, acceleration in [g], and its
provenance in ``metadata`` (``derived_from`` keeps it from being taken for a catalog record).
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

from srbdesign.core.floor import Mode, floor_motion
from srbdesign.errors import ParameterError
from srbdesign.io.record import Record
from srbdesign.options import OPTIONS
from srbdesign.units import G

#: provenance keys copied from the ground record
_KEPT = ("earthquake", "year", "station", "component")


def mode_text(modes: Sequence[Mode]) -> str:
    """``"T:Z:G,..."`` [s, -, -], the ``--modes`` form."""
    return ",".join(f"{m.period:g}:{m.damping:g}:{m.participation:g}" for m in modes)


def parse_modes(text: str) -> tuple[Mode, ...]:
    """``"T1:Z1:G1,T2:Z2:G2"`` (period [s], damping [-], participation [-]) -> modes."""
    modes = []
    for k, part in enumerate(str(text).split(","), start=1):
        fields = part.strip().split(":")
        try:
            values = [float(f) for f in fields]
        except ValueError:
            values = []
        if len(values) != 3:
            raise ParameterError(f"--modes (mode {k})", part.strip(),
                                 "period:damping:participation such as 0.5:0.05:1.3")
        try:
            modes.append(Mode(*values))
        except ParameterError as err:
            raise ParameterError(f"--modes (mode {k}) {err.name}", err.value, err.expected) from None
    return tuple(modes)


def modes_from(period: float | None = None, damping: float | None = None,
               participation: float | None = None, modes: str | None = None) -> tuple[Mode, ...]:
    """The modes of ``records floor`` / a batch ``floor:`` block: ``modes`` text, or one mode of
    ``period`` [s], ``damping`` [-] (default 0.05) and ``participation`` [-] (default 1)."""
    if modes is not None:
        if period is not None or participation is not None:
            raise ParameterError("--modes", modes, "either --modes or --period (with --damping), not both")
        return parse_modes(modes)
    if period is None:
        raise ParameterError("--period", None, "a building period [s] (or --modes)")
    return (Mode(period, OPTIONS["floor_damping"].default if damping is None else damping,
                 OPTIONS["floor_participation"].default if participation is None else participation),)


def floor_record(record: Record, modes: Sequence[Mode]) -> Record:
    """The floor motion of ``record`` under the building ``modes``, as a Record [g] named
    ``<name>-floor`` with the same dt and the provenance in metadata."""
    motion = floor_motion(record.acceleration_mps2, record.dt_s, modes)
    meta: dict[str, Any] = {k: record.metadata[k] for k in _KEPT if k in record.metadata}
    meta.update({
        "derived_from": record.name,
        "derived_from_file": record.path or "",
        "transformation": "floor motion a_g + sum_i G_i x_i'' of linear building modes "
                          "(exact piecewise-linear SDOF, srbdesign.core.floor)",
        "modes": mode_text(modes),
        "ground_pga_g": record.pga_g,
    })
    if "scale_factor" in record.metadata:
        meta["scale_factor"] = record.metadata["scale_factor"]
    return Record(name=f"{record.name}-floor", dt_s=record.dt_s, acceleration_g=motion.accel_mps2 / G,
                  path=None, metadata=meta)


def floor_records(records: Sequence[Record], modes: Sequence[Mode]) -> list[Record]:
    """:func:`floor_record` of each record."""
    return [floor_record(r, modes) for r in records]


def modes_from_block(block: Mapping[str, Any]) -> tuple[Mode, ...]:
    """The modes of a batch ``floor:`` block (keys period, damping, participation, modes)."""
    return modes_from(block.get("period"), block.get("damping"), block.get("participation"),
                      block.get("modes"))
